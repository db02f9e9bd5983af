#include "vehicle/multibody_vehicle.h"

#include "vehicle/suspension_force.h"

namespace tb {
namespace {

SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

// FunctionBased mobilizer functions, in Simbody's order: rotations about x,
// y, z (body-fixed sequence), then translations along x, y, z.
int getSpatialIndex(Axis a) {
    switch (a) {
        case Axis::RX: return 0;
        case Axis::RY: return 1;
        case Axis::RZ: return 2;
        case Axis::X: return 3;
        case Axis::Y: return 4;
        case Axis::Z: return 5;
    }
    return -1;
}

}  // namespace

std::vector<SimTK::MobilizedBodyIndex> addVehicle(SimTK::SimbodyMatterSubsystem& matter,
                                                  SimTK::GeneralForceSubsystem& forces,
                                                  const VehicleSpec& spec, double origin_x_m) {
    const SimTK::Vec3 origin(origin_x_m, 0, 0);
    std::vector<SimTK::MobilizedBodyIndex> mobods;
    for (const RigidBodySpec& b : spec.bodies) {
        const Eigen::Matrix3d& I = b.inertia_kgm2;
        const SimTK::Inertia inertia(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                     SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
        // Body frame at the centre of mass, axes along the track's.
        const SimTK::Body::Rigid body(SimTK::MassProperties(b.mass_kg, SimTK::Vec3(0), inertia));

        std::vector<const SimTK::Function*> functions(6, nullptr);
        std::vector<std::vector<int>> coords(6);
        for (int k = 0; k < static_cast<int>(b.dofs.size()); ++k) {
            SimTK::Vector identity(2);
            identity[0] = 1;  // f(q_k) = q_k
            identity[1] = 0;
            const int s = getSpatialIndex(b.dofs[k]);
            functions[s] = new SimTK::Function::Linear(identity);
            coords[s] = {k};
        }
        for (auto& f : functions)
            if (!f) f = new SimTK::Function::Constant(0, 0);
        // The mobilizer takes ownership of the functions.
        SimTK::MobilizedBody::FunctionBased mobod(
            matter.updGround(), SimTK::Transform(origin + toVec3(b.com_m)), body,
            SimTK::Transform(), static_cast<int>(b.dofs.size()), functions, coords);
        mobods.push_back(mobod.getMobilizedBodyIndex());
    }

    std::vector<SuspensionForce::Element> elements;
    for (const SpringDamperSpec& s : spec.springs) {
        SuspensionForce::Element e;
        auto attach = [&](int body, SimTK::MobilizedBodyIndex& index, SimTK::Vec3& station) {
            index = body == VehicleSpec::kTrack ? SimTK::GroundIndex : mobods[body];
            station = body == VehicleSpec::kTrack ? origin + toVec3(s.point_m)
                                                  : toVec3(s.point_m - spec.bodies[body].com_m);
        };
        attach(s.parent, e.parent, e.station_on_parent);
        attach(s.child, e.child, e.station_on_child);
        e.stiffness_N_m = toVec3(s.stiffness_N_m);
        e.damping_Ns_m = toVec3(s.damping_Ns_m);
        elements.push_back(e);
    }
    SimTK::Force::Custom(forces, new SuspensionForce(matter, std::move(elements)));
    return mobods;
}

MultibodyVehicle::MultibodyVehicle(const VehicleSpec& spec)
    : wheelsets_(spec.findWheelsets()), matter_(system_), forces_(system_) {
    mobods_ = addVehicle(matter_, forces_, spec, 0);
    system_.realizeTopology();
}

SimTK::State MultibodyVehicle::makeHeldState() const {
    SimTK::State state = system_.getDefaultState();
    for (int w : wheelsets_) getBody(w).lock(state, SimTK::Motion::Position);
    system_.realize(state, SimTK::Stage::Instance);
    return state;
}

SimTK::UIndex MultibodyVehicle::getUIndex(const SimTK::State& state, int body, int k) const {
    return SimTK::UIndex(getBody(body).getFirstUIndex(state) + k);
}

SimTK::QIndex MultibodyVehicle::getQIndex(const SimTK::State& state, int body, int k) const {
    return SimTK::QIndex(getBody(body).getFirstQIndex(state) + k);
}

}  // namespace tb
