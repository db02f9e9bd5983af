#include "solvers/run_solver.h"

#include "solvers/monolithic_solver.h"
#include "solvers/moving_load_solver.h"
#include "solvers/staggered_solver.h"

#include <cmath>
#include <sstream>

namespace tb {
namespace {

// Every solver's histories, checked once: a value that is not finite is the
// run's divergence (the moving-load model's exact step on a mode of absurd
// frequency, a solver's blow-up that its own checks missed), not an output.
void checkFinite(const Results& r) {
    const std::pair<const char*, const Eigen::MatrixXd*> histories[] = {
        {"a modal coordinate", &r.q}, {"a modal acceleration", &r.qddot},
        {"a car body's vertical acceleration", &r.carbody_vertical_mps2},
        {"a car body's lateral acceleration", &r.carbody_lateral_mps2},
        {"a floor's vertical acceleration", &r.floor_vertical_mps2},
        {"a floor's lateral acceleration", &r.floor_lateral_mps2},
        {"a wheel's normal load", &r.wheel_normal_N}, {"a wheel's lateral load", &r.wheel_lateral_N}};
    for (const auto& [what, h] : histories) {
        if (h->allFinite()) continue;
        for (Eigen::Index k = 0; k < h->rows(); ++k)
            for (Eigen::Index c = 0; c < h->cols(); ++c)
                if (!std::isfinite((*h)(k, c))) {
                    std::ostringstream m;
                    m << "the " << getSolverName(r.solver) << " solver's run diverged: " << what << " (column "
                      << c + 1 << ") is " << (*h)(k, c) << " at t = " << r.time_s[k] << " s";
                    throw SimulationDiverged(m.str());
                }
    }
}

}  // namespace

Results runSolver(SolverKind solver, const Train& train, const ModalBridge& bridge,
                  const RunSettings& settings, const std::function<void(double, double)>& progress) {
    if (!train.hasVehicles() && solver != SolverKind::MovingLoad)
        throw UnusableSettings(train.name + " is a train of axle loads, without vehicles: only the moving-load "
                               "solver runs it (solver = \"moving-load\")");
    Results r = solver == SolverKind::Monolithic  ? runMonolithic(train, bridge, settings, progress)
                : solver == SolverKind::Staggered ? runStaggered(train, bridge, settings, progress)
                                                  : runMovingLoad(train, bridge, settings);
    checkFinite(r);
    return r;
}

}  // namespace tb
