// A vehicle as a Simbody multibody system, built from its VehicleSpec:
// each body on mobilizers with exactly the coordinates its <dofs> lists,
// relative to Ground (the track frame), and the suspension as one force
// element. Gravity is not in the system: the coordinates measure motion away
// from the static equilibrium, as in the study's eq. (1), and the static
// loads are those of static_equilibrium.h.
#pragma once

#include "vehicle/vehicle_spec.h"

#include <Simbody.h>

#include <vector>

namespace tb {

// Where coordinate k of a body's <dofs> lives: a body may ride on two
// mobilizers (multibody_vehicle.cpp says which).
struct VehicleCoordinate {
    SimTK::MobilizedBodyIndex mobod;
    int local = 0;  // index among that mobilizer's q (and u)
};

// Adds a vehicle's bodies and its suspension force to a system, the
// vehicle's track frame at `origin_x_m` along the system's x axis. Returns
// the mobilized body of each spec body, in spec order, and, if asked, where
// each of its coordinates is. With WheelsetMobility::HeldByRail the
// wheelsets and the springs that touch them are left out (their entries
// invalid): the rail moves them (coupling/held_wheelsets.h).
enum class WheelsetMobility { Free, HeldByRail };
std::vector<SimTK::MobilizedBodyIndex> addVehicle(
    SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
    const VehicleSpec& spec, double origin_x_m,
    std::vector<std::vector<VehicleCoordinate>>* coordinates = nullptr,
    WheelsetMobility wheelsets = WheelsetMobility::Free);

// Where a spring's end on `body` (or the track) attaches in such a system:
// the mobilized body (Ground for the track) and the station on it.
struct SpringEnd {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 station;
};
SpringEnd findSpringEnd(const VehicleSpec& spec, const std::vector<SimTK::MobilizedBodyIndex>& mobods,
                        int body, const Eigen::Vector3d& point_m, double origin_x_m);

// One vehicle alone on a rigid track (modes, linearisation, free decay).
class MultibodyVehicle {
public:
    explicit MultibodyVehicle(const VehicleSpec& spec);
    MultibodyVehicle(const MultibodyVehicle&) = delete;  // subsystems point at system_
    MultibodyVehicle& operator=(const MultibodyVehicle&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
    const SimTK::MobilizedBody& getBody(int body) const {
        return matter_.getMobilizedBody(mobods_[body]);
    }

    // The reference state with every wheelset locked in place: the vehicle
    // standing on a rigid track. Realized to Stage::Instance.
    SimTK::State makeHeldState() const;

    // Simbody's u (and q) index of coordinate `k` of `body`'s <dofs>.
    SimTK::UIndex getUIndex(const SimTK::State& state, int body, int k) const;
    SimTK::QIndex getQIndex(const SimTK::State& state, int body, int k) const;

private:
    std::vector<int> wheelsets_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    std::vector<SimTK::MobilizedBodyIndex> mobods_;
    std::vector<std::vector<VehicleCoordinate>> coordinates_;
};

}  // namespace tb
