#include "coupling/train_on_bridge.h"

#include "coupling/wheel_rail_contact.h"
#include "io/input_error.h"
#include "vehicle/linear_model.h"
#include "vehicle/multibody_vehicle.h"
#include "vehicle/static_equilibrium.h"

#include <algorithm>

namespace tb {
namespace {

// Contact points 1.5 m apart (standard gauge) when the bridge has one rail line.
constexpr double kHalfContactSpacing_m = 0.75;

// What counts as a significant change of the bridge (docs/coupling.md):
// 1 mm of rail motion, or 1 m/s^2 of rail acceleration.
constexpr double kRailScale_m = 1e-3, kRailAccelerationScale_mps2 = 1.0;

}  // namespace

TrainOnBridge::TrainOnBridge(const Train& train, const ModalBridge& bridge,
                             const TrainPlacement& placement, const ContactSettings& contact)
    : matter_(system_), forces_(system_) {
    // The wheels of a wheelset run on the track's left and right rails, or both on the
    // bridge's only line.
    const auto [left, right] = bridge.findTrackRails(placement.track);
    if (left < 0)
        throw InputError(bridge.name, 0, "the bridge has no rail lines track" +
                                             std::to_string(placement.track) + "_left/_right");
    const double half_spacing = left != right
                                    ? 0.5 * (bridge.rail_lines[left].y_m - bridge.rail_lines[right].y_m)
                                    : kHalfContactSpacing_m;

    const std::vector<Axle> axles = train.findAxles();
    const double lead = axles.front().distance_from_front_m;
    last_axle_m_ = axles.back().distance_from_front_m - lead;
    // Static wheel loads: once per vehicle type.
    std::vector<StaticEquilibrium> equilibria;
    for (const VehicleType& t : train.types)
        equilibria.push_back(calcStaticEquilibrium(t.spec, assembleLinearModel(t.spec)));
    std::vector<WheelContact> wheels;
    for (int v = 0; v < static_cast<int>(train.vehicles.size()); ++v) {
        const VehicleType& type = train.types[train.vehicles[v].type];
        const VehicleSpec& spec = type.spec;
        // Travelling frame: x = 0 at the leading axle, x forward.
        const double origin = lead - (train.vehicles[v].front_m + type.length_m / 2);
        const std::vector<SimTK::MobilizedBodyIndex> mobods =
            addVehicle(matter_, forces_, spec, origin);
        int heaviest = 0;
        for (int b = 1; b < static_cast<int>(spec.bodies.size()); ++b)
            if (spec.bodies[b].mass_kg > spec.bodies[heaviest].mass_kg) heaviest = b;
        car_bodies_.push_back(mobods[heaviest]);

        const StaticEquilibrium& eq = equilibria[train.vehicles[v].type];
        const std::vector<int> wheelsets = spec.findWheelsets();
        for (size_t k = 0; k < wheelsets.size(); ++k) {
            const RigidBodySpec& ws = spec.bodies[wheelsets[k]];
            const double radius = contact.wheel_radius_m > 0 ? contact.wheel_radius_m : ws.com_m.z();
            const double load = 0.5 * eq.axle_load_N[k];
            for (int side : {+1, -1}) {
                WheelContact w;
                w.wheelset = mobods[wheelsets[k]];
                w.station = SimTK::Vec3(0, side * half_spacing - ws.com_m.y(), -ws.com_m.z());
                w.x_ref_m = origin + ws.com_m.x();
                w.y_ref_m = side * half_spacing;
                w.z_ref_m = 0;  // rail level
                w.rail_line = side > 0 ? left : right;
                w.static_load_N = load;
                w.stiffness_N_m = contact.law == "hertz" ? calcHertzStiffness(load, radius)
                                                         : contact.stiffness_N_m;
                w.lateral_stiffness_N_m = contact.lateral_stiffness_N_m;
                wheels.push_back(w);
                wheel_vehicle_.push_back(v);
                wheel_names_.push_back("v" + std::to_string(v + 1) + "_ws" + std::to_string(k + 1) +
                                       (side > 0 ? "_left" : "_right"));
            }
        }
    }
    auto* force = new ModalBridgeForce(forces_, matter_, bridge, std::move(wheels),
                                       placement.speed_m_s, placement.front_x0_m);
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
        const double omega = 2 * M_PI * bridge.frequency_hz[i];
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
