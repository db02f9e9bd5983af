// The eight-node solid (the study's solid45 role): isotropic, linear
// elastic, trilinear in the three translations, with Wilson's nine
// incompatible modes 1 - xi^2, 1 - eta^2, 1 - zeta^2 in each displacement
// (condensed statically; exact in pure bending of a rectangular block, so a
// single element through the depth of a beam or plate does not lock), their
// derivatives taken with Taylor's correction so that constant strain is
// exact on distorted meshes; 2 x 2 x 2 Gauss points; consistent mass.
//
// Node order: nodes 0-3 go around one face, turning right-handed about the
// direction to the opposite face; nodes 4-7 are that face, node i + 4
// opposite node i. In the natural coordinates, node 0 is (-1, -1, -1),
// 1 (1, -1, -1), 2 (1, 1, -1), 3 (-1, 1, -1), and 4-7 the same at zeta = 1:
// this order gives a positive Jacobian.
#pragma once

#include "bridge/material.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace tb {

struct SolidMatrices {
    // Three translations (ux uy uz, global axes) per node, in the element's node order.
    Eigen::Matrix<double, 24, 24> K, M;
};

// The reason the element cannot be built (coincident nodes, zero or
// negative volume, a Jacobian not positive at a corner or Gauss point: nodes
// mirrored, out of order or too distorted), or empty.
std::string checkSolidGeometry(const std::array<Eigen::Vector3d, 8>& x_m);

SolidMatrices calcSolidMatrices(const Material& m, const std::array<Eigen::Vector3d, 8>& x_m);

// The volume the element's quadrature integrates (its consistent mass sums to rho times it).
double calcSolidVolume(const std::array<Eigen::Vector3d, 8>& x_m);

}  // namespace tb
