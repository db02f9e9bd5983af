// What `compare` writes: DIR/compare.json with each solver's summary (as
// `run` writes it, wall time included), the relative differences of every
// peak between each pair of solvers, and the spectral difference of the
// filtered accelerations at one point (the study's Fig. 23), whose spectra
// are also in DIR/spectrum_<point>.csv; each solver's own run outputs in
// DIR/<solver>/. Field names are read by other tools: keep them.
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/results.h"
#include "solvers/scenario.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tb {

nlohmann::json compareRuns(const std::vector<Results>& runs, const ModalBridge& bridge, const Scenario& s);

// Every file is written whole or not at all.
void writeCompareOutputs(const std::vector<Results>& runs, const ModalBridge& bridge, const Scenario& s,
                         const std::string& dir);

}  // namespace tb
