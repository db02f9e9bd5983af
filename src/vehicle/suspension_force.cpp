#include "vehicle/suspension_force.h"

namespace tb {

SimTK::Vec3 SuspensionForce::calcStretch(const SimTK::State& state, const Element& e) const {
    const SimTK::MobilizedBody& P = matter_.getMobilizedBody(e.parent);
    const SimTK::MobilizedBody& C = matter_.getMobilizedBody(e.child);
    return C.findStationLocationInGround(state, e.station_on_child) -
           P.findStationLocationInGround(state, e.station_on_parent);
}

void SuspensionForce::calcForce(const SimTK::State& state,
                                SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    for (const Element& e : elements_) {
        const SimTK::MobilizedBody& P = matter_.getMobilizedBody(e.parent);
        const SimTK::MobilizedBody& C = matter_.getMobilizedBody(e.child);
        const SimTK::Vec3 d = calcStretch(state, e);
        const SimTK::Vec3 v = C.findStationVelocityInGround(state, e.station_on_child) -
                              P.findStationVelocityInGround(state, e.station_on_parent);
        // On the child, in ground (= track) axes.
        const SimTK::Vec3 f = calcSpringDamperForce(e.stiffness_N_m, e.damping_Ns_m, d, v);
        C.applyForceToBodyPoint(state, e.station_on_child, f, body_forces);
        P.applyForceToBodyPoint(state, e.station_on_parent, -f, body_forces);
    }
}

SimTK::Real SuspensionForce::calcPotentialEnergy(const SimTK::State& state) const {
    SimTK::Real pe = 0;
    for (const Element& e : elements_) pe += calcSpringEnergy(e.stiffness_N_m, calcStretch(state, e));
    return pe;
}

}  // namespace tb
