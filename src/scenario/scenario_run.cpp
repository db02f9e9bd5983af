#include "scenario/scenario_run.h"

#include "io/input_error.h"
#include "solvers/run_solver.h"

#include <stdexcept>

namespace tb {

Scenario makeSolverScenario(const Scenario& s, SolverKind solver) {
    Scenario out = s;
    if (solver == SolverKind::MovingLoad) out.run.irregularity = nullptr;
    return out;
}

Results runScenario(const Scenario& s, SolverKind solver, const Train& train, const ModalBridge& bridge,
                    const std::function<void(double, double)>& progress) {
    if (solver == SolverKind::MovingLoad && s.run.irregularity)
        throw InputError(s.file, s.findLine("irregularity"),
                         "moving-load: the model has no vehicles, so no track irregularity can act on it "
                         "(run it without [irregularity], or use the monolithic or staggered solver)");
    try {
        return runSolver(solver, train, bridge, s.run, progress);
    } catch (const UnusableSettings& e) {
        throw InputError(s.file, s.findLine("solver"), getSolverName(solver) + ": " + e.what());
    }
}

}  // namespace tb
