// Linearisation of the Simbody vehicle about its reference (the static
// equilibrium) with the wheelsets held: M from Simbody's mass matrix, K and
// C from central differences of the accelerations. Simbody has no built-in
// linearizer; this is what vehicle-modes analyses.
#pragma once

#include "vehicle/linear_model.h"
#include "vehicle/multibody_vehicle.h"
#include "vehicle/vehicle_modes.h"

#include <Eigen/Core>

#include <vector>

namespace tb {

struct LinearizedSystem {
    Eigen::MatrixXd M, C, K;  // over the coordinates passed in, in that order
};

// `coordinates` are indices into model.dofs, none of them a wheelset's.
LinearizedSystem linearizeHeldVehicle(const MultibodyVehicle& vehicle,
                                      const LinearVehicleModel& model,
                                      const std::vector<int>& coordinates);

// What `vehicle-modes` lists (the study's Table 6): the modes of the Simbody
// model linearised about static equilibrium, wheelsets held, over its free
// coordinates.
std::vector<VehicleMode> calcHeldVehicleModes(const VehicleSpec& spec);

}  // namespace tb
