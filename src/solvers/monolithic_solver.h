// The monolithic solver: the train and the bridge's modal coordinates in one
// Simbody system (coupling/train_on_bridge.h), advanced by one Simbody
// integrator with error control over all states; no iteration between
// subsystems.
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/results.h"
#include "solvers/run_settings.h"
#include "vehicle/consist.h"

#include <functional>

namespace tb {

// progress(t, t_end) is called about once a second of wall time.
Results runMonolithic(const Train& train, const ModalBridge& bridge, const RunSettings& settings,
                      const std::function<void(double, double)>& progress = {});

}  // namespace tb
