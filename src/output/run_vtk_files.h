// What `run --vtk DIR` writes for ParaView: DIR/run.pvd, a series over time
// of DIR/run_NNNNN.vtu at about `rate_hz`. Each holds the bridge's rail
// lines (polylines at rail level) and the train's wheels (vertices where
// they touch the rails), with the point data `displacement` (0, lateral,
// vertical, in m) that the modal coordinates give there: Warp By Vector in
// ParaView scales it. The rails are what a solver knows of the bridge (its
// modes at the rail nodes), so they are what is drawn; the FE mesh and its
// modes are bridge-modes --vtk's.
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/coupling_settings.h"
#include "coupling/train_wheels.h"
#include "output/vtk_files.h"
#include "solvers/results.h"

#include <string>

namespace tb {

// The frame at sample k.
VtkGrid makeRunFrame(const Results& r, const ModalBridge& b, const TrainLayout& layout, const TrainPlacement& p,
                     int k);

// The files whole or not at all; DIR must exist. rate_hz above 0, at most
// the results' output rate (every sample).
void writeRunVtkFiles(const Results& r, const ModalBridge& b, const TrainLayout& layout, const TrainPlacement& p,
                      double rate_hz, const std::string& dir);

}  // namespace tb
