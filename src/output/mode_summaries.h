// The modes of a vehicle or a bridge as JSON: what `vehicle-modes --json` and
// `bridge-modes --json` print and the Python module returns (field names are
// read by other tools: keep them).
#pragma once

#include "bridge/modal_bridge.h"
#include "bridge/viaduct_modes.h"
#include "vehicle/vehicle_modes.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tb {

// {"vehicle", "modes": [{"frequency_hz", "damped_frequency_hz", "damping_ratio", "description"}]}
nlohmann::json describeVehicleModes(const std::string& vehicle, const std::vector<VehicleMode>& modes);

// A bridge with nothing to solve (closed form, modal file or table):
// {"bridge", "modes": [{"frequency_hz", "damping_ratio", "description"}]}
nlohmann::json describeModalBridge(const ModalBridge& bridge);

// A solved FE model, with the proof of the solve (the largest relative
// residual |K phi - w^2 M phi| / |K phi| and M-orthonormality error):
// {"bridge", "dofs", "span_mass_t" (with spans), "sturm_count", "windows",
// "max_relative_residual", "max_orthonormality_error", "modes", and
// "paper_table1" (several spans) or "paper_table4" (one span)};
// reportBridgeModes adds the "wall_time_s" of the solve and its checks.
nlohmann::json summariseViaductModes(const ViaductModes& m, double damping_ratio);

// What bridge-modes reports on a bridge file of any kind: read (a modal file
// or table, a closed form) or solved (a viaduct or a type = "fe" model, whose
// modes get kDefaultDampingRatio).
struct BridgeModesReport {
    nlohmann::json summary;              // describeModalBridge or summariseViaductModes
    std::optional<ViaductModes> solved;  // the FE model, its matrices and modes, when solved
    std::optional<ModalBridge> modal;    // what a solver reads; none for a type = "fe" model (no rail lines)
};
BridgeModesReport reportBridgeModes(const std::string& path, const ModeRequest& request);

}  // namespace tb
