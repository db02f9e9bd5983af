// VehicleSpec: everything trainbridge knows about one rail vehicle, read from
// its URDF file. Both formulations are built from it: the Simbody multibody
// system (multibody_vehicle.h) and the linear matrices (linear_model.h).
//
// Axes are the vehicle's track frame: x forward along the track, y to the
// left, z up; the origin is on the track centreline at rail level, below the
// vehicle's centre. Every position is given in that frame in the reference
// configuration, which is the static equilibrium: coordinates measure motion
// away from it, and gravity enters only through the static loads.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

// A generalized coordinate of a body: translation along or rotation about a
// track axis.
enum class Axis { X, Y, Z, RX, RY, RZ };

const char* getAxisName(Axis axis);  // "x", "y", "z", "rx", "ry", "rz"

struct RigidBodySpec {
    std::string name;
    double mass_kg = 0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  // reference position
    Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about com, track axes
    std::vector<Axis> dofs;  // mobilities relative to the track, in order
    bool is_wheelset = false;  // held by the rail (rigid track) or coupled to it
};

// A linear spring-damper between two bodies at one point. Each body is
// attached at the material point that coincides with point_m in the
// reference configuration; the force acts along the track axes with the
// given per-axis stiffness and damping (the paper's K_H/K_V, C_H/C_V, ...).
struct SpringDamperSpec {
    std::string name;
    std::string stage;  // "primary", "secondary", ... (for reports)
    int parent = -1;    // body index, or kTrack
    int child = -1;
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d stiffness_N_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d damping_Ns_m = Eigen::Vector3d::Zero();
};

struct VehicleSpec {
    static constexpr int kTrack = -1;  // body index of the (rigid) track

    std::string name;
    std::string file;
    std::vector<RigidBodySpec> bodies;
    std::vector<SpringDamperSpec> springs;

    double calcTotalMass() const;
    // Indices of the wheelsets, in the order they appear in the file.
    std::vector<int> findWheelsets() const;
    // The body that carries the passengers: the heaviest.
    int findCarBody() const;
};

}  // namespace tb
