// One Simbody system for a whole train on a modal bridge: every vehicle's
// bodies and suspension (vehicle/multibody_vehicle.h), placed along a frame
// that travels with the train, and the bridge as the force element that owns
// the modal coordinates (modal_bridge_force.h). The zero state is the static
// equilibrium of the train on the rigid approach track (smooth where it
// stands: an irregularity fades in ahead of it, scenario/scenario_track.h).
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/coupling_settings.h"
#include "coupling/modal_bridge_force.h"
#include "coupling/train_wheels.h"
#include "vehicle/consist.h"
#include "vehicle/multibody_vehicle.h"

#include <Simbody.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tb {

class TrainOnBridge {
public:
    // irregularity: the track's, null for smooth rails. The bridge's modes
    // above quasi_static_above_hz are kept quasi-statically
    // (quasi_static_modes.h), above calcDefaultQuasiStaticCutoff for 0;
    // std::invalid_argument if that leaves none to integrate.
    TrainOnBridge(const Train& train, const ModalBridge& bridge, const TrainPlacement& placement,
                  const ContactSettings& contact,
                  std::shared_ptr<const IrregularityProfile> irregularity = nullptr,
                  double quasi_static_above_hz = std::numeric_limits<double>::infinity());
    TrainOnBridge(const TrainOnBridge&) = delete;  // subsystems point at system_
    TrainOnBridge& operator=(const TrainOnBridge&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return system_; }
    const ModalBridgeForce& getBridgeForce() const { return *bridge_force_; }
    // The bridge's modes the force element integrates (indices into the
    // bridge's), in the order of its modal coordinates.
    const std::vector<int>& getIntegratedModes() const { return integrated_modes_; }
    double getQuasiStaticCutoffHz() const { return quasi_static_above_hz_; }
    // The body of each vehicle that carries its passengers (its heaviest).
    const SimTK::MobilizedBody& getCarBody(int vehicle) const;
    int getVehicleCount() const { return car_bodies_.size(); }
    // Every vehicle's floor points (vehicle/floor_points.h) as stations of its
    // car body, vehicle by vehicle: the order of Results' floor points.
    const std::vector<SpringEnd>& getFloorStations() const { return floor_stations_; }
    // Where the wheels are, in the ModalBridgeForce's order.
    const TrainLayout& getLayout() const { return layout_; }

    // The static equilibrium on the rigid approach, realized to Stage::Model,
    // with error weights that make the modal states count (docs/coupling.md).
    SimTK::State makeInitialState() const;

private:
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    const ModalBridgeForce* bridge_force_ = nullptr;  // owned by forces_
    std::vector<SimTK::MobilizedBodyIndex> car_bodies_;
    std::vector<SpringEnd> floor_stations_;
    TrainLayout layout_;
    std::vector<int> integrated_modes_;
    double quasi_static_above_hz_;
    Eigen::VectorXd z_weights_;
};

}  // namespace tb
