// What `sweep` writes: DIR/sweep.json, the peak values of every output at
// each speed (the study's Fig. 21), the speed where the first point's
// displacement peaks, and the critical speeds v = l0 f / i of the bridge's
// modes within the range (solvers/critical_speed.h); DIR/sweep.csv, one row
// per speed. Field names are read by other tools: keep them.
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/critical_speed.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tb {

// summaries: summary.json of each run (output/run_outputs.h), by ascending
// speed; the resonance is read at resonance_point (one of their points).
nlohmann::json summariseSweep(const std::vector<nlohmann::json>& summaries, const std::string& resonance_point,
                              const ModalBridge& bridge, double regular_spacing_m,
                              const std::vector<CriticalSpeed>& critical);

// Both files whole or not at all.
void writeSweepOutputs(const nlohmann::json& sweep, const std::string& dir);

}  // namespace tb
