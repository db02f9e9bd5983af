// The moving-load model (the study's Section 5, eq. 15): the train as its
// static wheel loads, constant, travelling at the speed over the modal
// bridge. No vehicle dynamics, so no car-body response. Each mode is
// integrated exactly for loads that vary linearly between steps (the modal
// load of a wheel between rail nodes is linear in time already; at a node it
// has a kink that the step resolves); the fast reference.
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/results.h"
#include "solvers/run_settings.h"
#include "vehicle/consist.h"

#include <vector>

namespace tb {

struct MovingLoad {
    int rail_line = 0;
    double x_ref_m = 0;  // travelling frame: the leading load at 0, behind it < 0
    double load_N = 0;   // downward
};

// Loads on the bridge from t = 0, the leading one at front_x0 + v t; samples
// at the output rate until the end time. Results carry q and qddot only (no
// wheels, no vehicles).
Results calcMovingLoadResponse(const ModalBridge& bridge, const std::vector<MovingLoad>& loads,
                       const RunSettings& settings, double t_end);

struct TrainLayout;
// The layout's wheels (coupling/train_wheels.h) as their static loads.
std::vector<MovingLoad> findMovingLoads(const TrainLayout& layout);

// The train's static wheel loads as moving loads.
// UnusableSettings with an irregularity: there are no vehicles to feel it.
Results runMovingLoad(const Train& train, const ModalBridge& bridge, const RunSettings& settings);

}  // namespace tb
