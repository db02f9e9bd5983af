#include "solvers/run_solver.h"

#include "solvers/monolithic_solver.h"
#include "solvers/moving_load_solver.h"
#include "solvers/staggered_solver.h"

#include <stdexcept>

namespace tb {

const std::vector<std::string>& getSolverNames() {
    static const std::vector<std::string> names = {"monolithic", "staggered", "moving-load"};
    return names;
}

Results runSolver(const std::string& name, const Train& train, const ModalBridge& bridge,
                  const RunSettings& settings, const std::function<void(double, double)>& progress) {
    if (name == "monolithic") return runMonolithic(train, bridge, settings, progress);
    if (name == "staggered") return runStaggered(train, bridge, settings, progress);
    if (name == "moving-load") return runMovingLoad(train, bridge, settings);
    throw std::invalid_argument("unknown solver '" + name + "'");
}

}  // namespace tb
