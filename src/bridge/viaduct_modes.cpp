#include "bridge/viaduct_modes.h"

#include "bridge/viaduct_modal_bridge.h"
#include "io/input_error.h"

#include <string>

namespace tb {

ViaductModes solveViaductModes(ViaductModel model, const ModeRequest& request) {
    ViaductModes m;
    m.model = std::move(model);
    // Thirty times the finest shipped model: beyond it a slip in a mesh key.
    constexpr int kMaxDofs = 1000000;
    if (m.model.fe.getDofCount() > kMaxDofs)
        throw InputError(m.model.fe.source, 0, "the model has " + std::to_string(m.model.fe.getDofCount()) +
                                                   " dofs, more than the " + std::to_string(kMaxDofs) +
                                                   " a model may have (its mesh keys: elements_per_span, "
                                                   "max_shell_width_m, or its nodes)");
    m.system = assembleFeSystem(m.model.fe);
    m.solution = solveModes(m.system.K, m.system.M, request, m.model.fe.source);
    m.shapes.resize(m.solution.omega2.size());
    if (m.model.spans > 0)
        for (size_t i = 0; i < m.shapes.size(); ++i)
            m.shapes[i] = classifyViaductMode(m.model, m.system, m.solution.shapes.col(i));
    return m;
}

ModalBridge makeModalBridge(const ViaductModes& m, double damping_ratio) {
    std::vector<std::string> descriptions;
    for (const ViaductModeShape& s : m.shapes) descriptions.push_back(s.description);
    return makeViaductModalBridge(m.model, m.system, m.solution, descriptions, damping_ratio);
}

}  // namespace tb
