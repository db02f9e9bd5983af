#include "coupling/train_on_bridge.h"

#include "coupling/wheel_rail_contact.h"
#include "coupling/train_wheels.h"
#include "vehicle/floor_points.h"
#include "vehicle/multibody_vehicle.h"

#include "common/units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tb {
namespace {

// What counts as a significant change of the bridge (docs/coupling.md):
// 1 mm of rail motion, or 1 m/s^2 of rail acceleration.
constexpr double kRailScale_m = 1e-3, kRailAccelerationScale_mps2 = 1.0;

}  // namespace

TrainOnBridge::TrainOnBridge(const Train& train, const ModalBridge& full_bridge,
                             const TrainPlacement& placement, const ContactSettings& contact,
                             std::shared_ptr<const IrregularityProfile> irregularity, double quasi_static_above_hz)
    : matter_(system_), forces_(system_), layout_(calcTrainLayout(train, full_bridge, placement.track)) {
    const TrainLayout& layout = layout_;
    const bool held = contact.law == ContactLaw::Rigid;
    std::vector<std::vector<SimTK::MobilizedBodyIndex>> mobods;
    for (int v = 0; v < static_cast<int>(train.vehicles.size()); ++v) {
        // Travelling frame: x = 0 at the leading axle, x forward.
        const VehicleSpec& spec = train.types[train.vehicles[v].type].spec;
        mobods.push_back(addVehicle(matter_, forces_, spec, layout.vehicle_origin_m[v], nullptr,
                                    held ? WheelsetMobility::HeldByRail : WheelsetMobility::Free));
        car_bodies_.push_back(mobods.back()[spec.findCarBody()]);
        for (const FloorPoint& p : findFloorPoints(train.types[train.vehicles[v].type]))
            floor_stations_.push_back(
                findSpringEnd(spec, mobods.back(), spec.findCarBody(), p.point_m, layout.vehicle_origin_m[v]));
    }
    std::vector<WheelContact> wheels;
    for (const TrainWheel& t : layout.wheels) {
        const RigidBodySpec& ws = train.types[train.vehicles[t.vehicle].type].spec.bodies[t.wheelset];
        const double radius = contact.wheel_radius_m > 0 ? contact.wheel_radius_m : ws.com_m.z();
        WheelContact w;
        w.wheelset = mobods[t.vehicle][t.wheelset];
        w.station = SimTK::Vec3(0, t.y_m - ws.com_m.y(), -ws.com_m.z());
        w.x_ref_m = t.x_ref_m;
        w.y_ref_m = t.y_m;
        w.z_ref_m = 0;  // rail level
        w.rail_line = t.rail_line;
        w.left_rail = t.left_rail;
        w.static_load_N = t.static_load_N;
        if (!held) {
            w.stiffness_N_m = contact.law == ContactLaw::Hertz ? calcHertzStiffness(t.static_load_N, radius)
                                                     : contact.stiffness_N_m;
            w.lateral_stiffness_N_m = contact.lateral_stiffness_N_m;
        }
        wheels.push_back(w);
    }
    // The fastest hop of a wheelset on its contact springs: it drives the bridge's modes near it.
    double fastest_hop_hz = 0;
    for (size_t i = 0; i < wheels.size();) {
        const TrainWheel& t = layout.wheels[i];
        double k = 0;
        for (; i < wheels.size() && layout.wheels[i].vehicle == t.vehicle && layout.wheels[i].wheelset == t.wheelset; ++i)
            k += wheels[i].stiffness_N_m;
        const double m = train.types[train.vehicles[t.vehicle].type].spec.bodies[t.wheelset].mass_kg;
        fastest_hop_hz = std::max(fastest_hop_hz, std::sqrt(k / m) / kTwoPi);
    }
    quasi_static_above_hz_ =
        quasi_static_above_hz > 0 ? quasi_static_above_hz : calcDefaultQuasiStaticCutoff(full_bridge, fastest_hop_hz);
    integrated_modes_ = findDynamicModes(full_bridge, quasi_static_above_hz_);
    const std::vector<int> stiff = findQuasiStaticModes(full_bridge, quasi_static_above_hz_);
    if (integrated_modes_.empty())
        throw std::invalid_argument("TrainOnBridge: every mode of bridge '" + full_bridge.name + "' is above " +
                                    std::to_string(quasi_static_above_hz_) + " Hz, none left to integrate");
    const ModalBridge bridge = stiff.empty() ? full_bridge : selectModes(full_bridge, integrated_modes_);
    auto* force = new ModalBridgeForce(forces_, matter_, bridge, std::move(wheels), placement.speed_m_s,
                                       placement.front_x0_m,
                                       held ? std::make_unique<const HeldWheelsets>(train, layout, mobods) : nullptr,
                                       std::move(irregularity),
                                       stiff.empty() ? nullptr : std::make_unique<const QuasiStaticModes>(full_bridge, stiff));
    SimTK::Force::Custom(forces_, force);  // takes ownership
    bridge_force_ = force;
    system_.realizeTopology();

    // Error weights: the reciprocal of a significant change. A modal
    // coordinate matters as much as the rail motion, or, for the stiff modes,
    // the rail acceleration (omega^2 q) it makes.
    const int n = bridge.getModeCount();
    z_weights_.resize(2 * n);
    for (int i = 0; i < n; ++i) {
        double largest = 0;
        for (const RailLine& line : bridge.rail_lines)
            largest = std::max({largest, line.vertical_m.col(i).cwiseAbs().maxCoeff(),
                                line.lateral_m.col(i).cwiseAbs().maxCoeff()});
        const double omega = bridge.calcAngularFrequencies()[i];
        const double per_q = largest * std::max(1 / kRailScale_m, omega * omega / kRailAccelerationScale_mps2);
        z_weights_[i] = per_q;
        z_weights_[n + i] = per_q / omega;
    }
}

const SimTK::MobilizedBody& TrainOnBridge::getCarBody(int vehicle) const {
    return matter_.getMobilizedBody(car_bodies_[vehicle]);
}

SimTK::State TrainOnBridge::makeInitialState() const {
    SimTK::State state = system_.getDefaultState();
    system_.realizeModel(state);
    const int z_start = state.getZStart(forces_.getMySubsystemIndex()) + bridge_force_->getFirstZIndex();
    for (int i = 0; i < z_weights_.size(); ++i)
        if (z_weights_[i] > 0) state.updZWeights()[z_start + i] = z_weights_[i];
    return state;
}

}  // namespace tb
