// The flat four-node shell (the study's shell63 role): membrane with
// incompatible modes (Wilson-Taylor QM6, exact in in-plane bending of a
// rectangle), Mindlin plate bending with MITC4 assumed transverse shear
// (Bathe-Dvorkin, free of shear locking in thin plates), and a small
// drilling stiffness tying the rotation about the normal to the membrane's
// rotation, so that rigid-body motions stay free of strain.
#pragma once

#include "bridge/fe_model.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace tb {

using Matrix24d = Eigen::Matrix<double, 24, 24>;

struct ShellMatrices {
    Matrix24d K, M;  // global dofs, six per node in the element's node order
};

// The reason the element cannot be built (not flat, not convex, nodes out of
// order), or empty.
std::string checkShellGeometry(const std::array<Eigen::Vector3d, 4>& x_m);

ShellMatrices calcShellMatrices(const ShellSection& s, const std::array<Eigen::Vector3d, 4>& x_m);

}  // namespace tb
