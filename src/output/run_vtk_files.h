// What `run --vtk DIR` writes for ParaView: DIR/run.pvd, a series over time
// of DIR/run_NNNNN.vtu at about `rate_hz`. Each holds the bridge's rail
// lines (polylines at rail level), the train's wheels (vertices where they
// touch the rails) and its vehicles' other bodies (vertices at their centres
// of mass), told apart by the cell data `part` (an index into the field
// data `parts`). The point data `displacement` (0, lateral, vertical, in m)
// is what the modal coordinates give at the rails and wheels; Warp By Vector
// in ParaView scales it. The bodies ride at their static height (their
// accelerations are vehicles.csv's). The rails are what a solver knows of
// the bridge (its modes at the rail nodes), so they are what is drawn; the
// FE mesh and its modes are bridge-modes --vtk's.
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/coupling_settings.h"
#include "coupling/train_wheels.h"
#include "output/vtk_files.h"
#include "solvers/results.h"

#include <string>

namespace tb {

// The frame at sample k.
VtkGrid makeRunFrame(const Results& r, const ModalBridge& b, const Train& train, const TrainLayout& layout,
                     const TrainPlacement& p, int k);

// The files whole or not at all; DIR must exist. rate_hz above 0, at most
// the results' output rate (every sample).
void writeRunVtkFiles(const Results& r, const ModalBridge& b, const Train& train, const TrainLayout& layout,
                      const TrainPlacement& p, double rate_hz, const std::string& dir);

}  // namespace tb
