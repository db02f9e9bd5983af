#include "bridge/viaduct_modes.h"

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

}  // namespace tb
