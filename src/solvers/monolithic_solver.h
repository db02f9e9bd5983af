// The monolithic solver: the train and the bridge's modal coordinates in one
// Simbody system (coupling/train_on_bridge.h), advanced by one Simbody
// integrator with error control over all states; no iteration between
// subsystems.
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/train_on_bridge.h"
#include "solvers/results.h"
#include "vehicle/consist.h"

#include <functional>
#include <stdexcept>
#include <string>

namespace tb {

struct IntegratorSettings {
    std::string method = "rk-merson";  // "rk-merson", "rk3", "rk-feldberg", "verlet"
    double accuracy = 1e-4;
    double max_step_s = 2e-3;
    double fixed_step_s = 0;           // > 0: no error control, this step
};

struct RunSettings {
    TrainPlacement placement;
    ContactSettings contact;
    IntegratorSettings integrator;
    double free_vibration_s = 2.0;     // after the last axle leaves the bridge
    double output_rate_hz = 500;
};

// A run that blew up: when, and which state first went bad.
class SimulationDiverged : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The time the run ends: the last axle off the bridge plus the free vibration.
double calcEndTime(const RunSettings& s, double last_axle_offset_m, double bridge_length_m);

// progress(t, t_end) is called about once a second of wall time.
Results runMonolithic(const Train& train, const ModalBridge& bridge, const RunSettings& settings,
                      const std::function<void(double, double)>& progress = {});

}  // namespace tb
