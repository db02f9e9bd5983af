#include "solvers/run_solver.h"

#include "solvers/monolithic_solver.h"
#include "solvers/moving_load_solver.h"
#include "solvers/staggered_solver.h"

namespace tb {

Results runSolver(SolverKind solver, const Train& train, const ModalBridge& bridge,
                  const RunSettings& settings, const std::function<void(double, double)>& progress) {
    if (!train.hasVehicles() && solver != SolverKind::MovingLoad)
        throw UnusableSettings(train.name + " is a train of axle loads, without vehicles: only the moving-load "
                               "solver runs it (solver = \"moving-load\")");
    if (solver == SolverKind::Monolithic) return runMonolithic(train, bridge, settings, progress);
    if (solver == SolverKind::Staggered) return runStaggered(train, bridge, settings, progress);
    return runMovingLoad(train, bridge, settings);
}

}  // namespace tb
