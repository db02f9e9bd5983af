// Perfect contact, the study's assumption: "the displacement of wheel set i
// ... is taken equal to that of the same position on the structural member".
// A rigid wheelset cannot follow two rails that move apart, so its
// coordinates are the least-squares fit to the rail motion under its wheels,
// and the force the rails exert to impose them is shared between its wheels
// least-norm: both through the pseudo-inverse of the contact Jacobian.
// Used by the staggered solver and by the monolithic one with law = "rigid".
#pragma once

#include "vehicle/linear_model.h"
#include "vehicle/vehicle_spec.h"

#include <Eigen/Core>

#include <vector>

namespace tb {

// A vehicle's held coordinates (model.held, in order) per unit motion of the
// rail under each wheel: two rows per wheel (z up, then y left). wheelsets[j]
// and contact_y_m[j] are the body and the lateral contact position of wheel j
// (track frame; the contact at rail level below the wheelset's centre).
// InputError, naming the file and the wheelset, when the rail cannot hold a
// coordinate (x, ry, rz) or the coordinates are not independent at the rails.
Eigen::MatrixXd calcRailFit(const VehicleSpec& spec, const LinearVehicleModel& model,
                            const std::vector<int>& wheelsets, const std::vector<double>& contact_y_m);

}  // namespace tb
