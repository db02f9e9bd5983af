// A viaduct model's modes, end to end: build the FE model, solve, label
// each mode from its shape. What bridge-modes prints and the modal bridge
// is made from.
#pragma once

#include "bridge/fe_assembly.h"
#include "bridge/modal_bridge.h"
#include "bridge/modal_solver.h"
#include "bridge/viaduct_mode_shapes.h"
#include "bridge/viaduct_model.h"

#include <string>
#include <vector>

namespace tb {

struct ViaductModes {
    ViaductModel model;
    FeSystem system;
    ModalSolution solution;
    std::vector<ViaductModeShape> shapes;  // empty labels for models without spans
};

ViaductModes solveViaductModes(ViaductModel model, const ModeRequest& request);

// The ModalBridge a solver reads (bridge/viaduct_modal_bridge.h), each mode
// labelled by its shape and given `damping_ratio`.
ModalBridge makeModalBridge(const ViaductModes& m, double damping_ratio);

}  // namespace tb
