// The solvers by the names a scenario gives them, one Results type for all:
// "monolithic" (solvers/monolithic_solver.h), "staggered"
// (solvers/staggered_solver.h), "moving-load" (solvers/moving_load_solver.h).
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/results.h"
#include "solvers/run_settings.h"
#include "vehicle/consist.h"

#include <functional>
#include <string>
#include <vector>

namespace tb {

const std::vector<std::string>& getSolverNames();

// std::invalid_argument for an unknown name or settings the solver cannot use;
// SimulationDiverged when the run blows up.
Results runSolver(const std::string& name, const Train& train, const ModalBridge& bridge,
                  const RunSettings& settings,
                  const std::function<void(double, double)>& progress = {});

}  // namespace tb
