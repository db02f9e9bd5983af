// What a run writes: DIR/summary.json (peak values; field names are read by
// other tools, keep them) and the time histories as CSV, each column named
// with its unit: bridge.csv (sensor displacements, raw and low-passed
// accelerations, strains, stud forces), vehicles.csv (car-body
// accelerations), wheel_rail.csv (contact forces), records.csv (the raw
// accelerations under their sensor names, for `oma`).
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/results.h"
#include "solvers/scenario.h"

#include <string>

namespace tb {

// Every file is written whole or not at all.
void writeRunOutputs(const Results& r, const ModalBridge& bridge, const Scenario& s,
                     const std::string& dir);

}  // namespace tb
