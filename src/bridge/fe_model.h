// A finite-element model of a bridge: nodes with six dofs (ux uy uz rx ry rz
// along and about the global x (along the bridge), y (lateral), z (up)),
// 3D Timoshenko beams with eccentric connections, flat four-node shells,
// eight-node solids, springs between two nodes per direction, point masses,
// rigid links and coupled dofs, supports.
#pragma once

#include "bridge/material.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace tb {

using DofMask = std::array<bool, 6>;  // ux uy uz rx ry rz
using DofValues = std::array<double, 6>;

struct BeamSection {
    std::string name;
    double E_Pa = 0, G_Pa = 0, density_kg_m3 = 0;
    double A_m2 = 0;
    double Iy_m4 = 0, Iz_m4 = 0;  // about the local y and z axes (z: section "up")
    double J_m4 = 0;              // torsion constant
    double shear_area_y_m2 = 0;   // effective shear areas; 0 means no shear deformation
    double shear_area_z_m2 = 0;
    double added_mass_kg_m = 0;   // non-structural mass per length (track, ballast, ...)
};

struct FeBeam {
    int node1 = -1, node2 = -1, section = -1;
    // From the node to the beam's end, global axes: an eccentric connection.
    Eigen::Vector3d offset1_m = Eigen::Vector3d::Zero(), offset2_m = Eigen::Vector3d::Zero();
    // Any vector in the local x-z plane, not along the beam: fixes the section's "up".
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

struct ShellSection {
    std::string name;
    double E_Pa = 0, poisson = 0, density_kg_m3 = 0;
    double thickness_m = 0;
};

// Nodes in order around the element; the four must lie in one plane.
struct FeShell {
    std::array<int, 4> nodes{-1, -1, -1, -1};
    int section = -1;
};

struct SolidMaterial : Material {
    std::string name;
};

// Nodes 0-3 around one face, turning right-handed about the direction to the
// opposite face 4-7, node i + 4 opposite node i (solid_element.h).
struct FeSolid {
    std::array<int, 8> nodes{-1, -1, -1, -1, -1, -1, -1, -1};
    int material = -1;
};

struct FeSpring {
    int node1 = -1, node2 = -1;
    DofValues stiffness{};  // per global dof, N/m or N m/rad
};

struct FePointMass {
    int node = -1;
    double mass_kg = 0;
    Eigen::Vector3d rotary_inertia_kgm2 = Eigen::Vector3d::Zero();
};

// The slave node's masked dofs follow the master's: rigid, as points of one
// rigid body (u_s = u_m + theta_m x r, theta_s = theta_m); otherwise equal
// (coupled dofs).
struct FeLink {
    int master = -1, slave = -1;
    bool rigid = true;
    DofMask dofs{true, true, true, true, true, true};
};

struct FeSupport {
    int node = -1;
    DofMask fixed{};
};

struct FeModel {
    std::string source;  // where the model came from, for error messages
    std::vector<Eigen::Vector3d> nodes_m;
    std::vector<BeamSection> sections;
    std::vector<FeBeam> beams;
    std::vector<ShellSection> shell_sections;
    std::vector<FeShell> shells;
    std::vector<SolidMaterial> solid_materials;
    std::vector<FeSolid> solids;
    std::vector<FeSpring> springs;
    std::vector<FePointMass> masses;
    std::vector<FeLink> links;
    std::vector<FeSupport> supports;

    int getDofCount() const { return 6 * static_cast<int>(nodes_m.size()); }
};

}  // namespace tb
