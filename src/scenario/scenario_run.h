// One solver on a scenario's train and bridge.
#pragma once

#include "bridge/modal_bridge.h"
#include "scenario/scenario.h"
#include "solvers/results.h"
#include "vehicle/consist.h"

#include <functional>

namespace tb {

// Settings the solver cannot use (UnusableSettings) are an InputError naming
// the scenario's solver line; SimulationDiverged when the run blows up.
// The scenario as `compare` gives it to `solver`: the moving-load model has
// no vehicles to feel an irregular track, and runs on smooth rails.
Scenario makeSolverScenario(const Scenario& s, SolverKind solver);

Results runScenario(const Scenario& s, SolverKind solver, const Train& train, const ModalBridge& bridge,
                    const std::function<void(double, double)>& progress = {});

}  // namespace tb
