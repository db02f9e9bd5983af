#include "coupling/modal_bridge_force.h"

#include "coupling/wheel_rail_contact.h"

namespace tb {

ModalBridgeForce::ModalBridgeForce(const SimTK::GeneralForceSubsystem& forces,
                                   const SimTK::SimbodyMatterSubsystem& matter,
                                   const ModalBridge& bridge, std::vector<WheelContact> wheels,
                                   double speed_m_s, double front_x0_m)
    : forces_(forces), matter_(matter), wheels_(std::move(wheels)),
      speed_m_s_(speed_m_s), front_x0_m_(front_x0_m), rail_(bridge) {
    omega2_ = bridge.calcAngularFrequencies().cwiseAbs2();
    two_zeta_omega_ = bridge.calcModalDamping();
}

void ModalBridgeForce::realizeTopology(SimTK::State& state) const {
    const int n = getModeCount();
    z0_ = forces_.allocateZ(state, SimTK::Vector(2 * n, 0.0));
    BridgeCouplingCache c;
    c.modal_force = Eigen::VectorXd::Zero(n);
    c.normal_N.assign(wheels_.size(), 0);
    c.lateral_N.assign(wheels_.size(), 0);
    cache_ = forces_.allocateLazyCacheEntry(state, SimTK::Stage::Dynamics,
                                            new SimTK::Value<BridgeCouplingCache>(c));
}

namespace {

// n values of a subsystem's z (or zdot) from `first` on, and back.
Eigen::VectorXd readSlice(const SimTK::Vector& z, int first, int n) {
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) out[i] = z[first + i];
    return out;
}
void writeSlice(SimTK::Vector& z, int first, const Eigen::VectorXd& values) {
    for (int i = 0; i < values.size(); ++i) z[first + i] = values[i];
}

}  // namespace

Eigen::VectorXd ModalBridgeForce::getModalCoordinates(const SimTK::State& s) const {
    return readSlice(forces_.getZ(s), z0_, getModeCount());
}

Eigen::VectorXd ModalBridgeForce::getModalVelocities(const SimTK::State& s) const {
    return readSlice(forces_.getZ(s), z0_ + getModeCount(), getModeCount());
}

Eigen::VectorXd ModalBridgeForce::getModalAccelerations(const SimTK::State& s) const {
    return readSlice(forces_.getZDot(s), z0_ + getModeCount(), getModeCount());
}

void ModalBridgeForce::setModalState(SimTK::State& s, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qdot) const {
    SimTK::Vector& z = forces_.updZ(s);
    writeSlice(z, z0_, q);
    writeSlice(z, z0_ + getModeCount(), qdot);
}

double ModalBridgeForce::findWheelX(const SimTK::State& s, int wheel) const {
    return front_x0_m_ + speed_m_s_ * s.getTime() + wheels_[wheel].x_ref_m;
}

ModalBridgeForce::WheelRail ModalBridgeForce::calcWheelRail(const SimTK::State& s, int i,
                                                            const Eigen::VectorXd& q) const {
    const WheelContact& w = wheels_[i];
    WheelRail r;
    r.point = rail_.findPoint(w.rail_line, findWheelX(s, i));
    r.rail_z_m = rail_.calcVertical(r.point, q).w_m;
    const double rail_y = rail_.calcLateral(r.point, q).w_m;
    const SimTK::Vec3 p =
        matter_.getMobilizedBody(w.wheelset).findStationLocationInGround(s, w.station);
    // The rail moving down (w < 0) opens the contact; the wheel moving down closes it.
    r.compression_m = r.rail_z_m - (p[2] - w.z_ref_m);
    r.lateral_gap_m = rail_y - (p[1] - w.y_ref_m);
    return r;
}

void ModalBridgeForce::calcForce(const SimTK::State& s,
                                 SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const Eigen::VectorXd q = getModalCoordinates(s);
    BridgeCouplingCache& c = SimTK::Value<BridgeCouplingCache>::updDowncast(
                                 forces_.updCacheEntry(s, cache_)).upd();
    c.modal_force.setZero();
    c.wheels_off = 0;
    for (int i = 0; i < getWheelCount(); ++i) {
        const WheelContact& w = wheels_[i];
        const WheelRail r = calcWheelRail(s, i, q);
        const NormalContact n = calcNormalContact(w.static_load_N, w.stiffness_N_m, r.compression_m);
        const double fy = w.lateral_stiffness_N_m * r.lateral_gap_m;  // rail on wheel
        c.normal_N[i] = n.force_N;
        c.lateral_N[i] = fy;
        if (!n.in_contact) ++c.wheels_off;
        // The vehicle's coordinates already carry the static load against
        // gravity: the wheelset feels the change only. The rail feels all of it,
        // spread over the segment's two nodes by eq. (12).
        matter_.getMobilizedBody(w.wheelset)
            .applyForceToBodyPoint(s, w.station, SimTK::Vec3(0, fy, n.force_N - w.static_load_N),
                                   body_forces);
        rail_.addLoad(r.point, -fy, -n.force_N, c.modal_force);
    }
    forces_.markCacheValueRealized(s, cache_);
}

const BridgeCouplingCache& ModalBridgeForce::getCouplingCache(const SimTK::State& s) const {
    return SimTK::Value<BridgeCouplingCache>::downcast(forces_.getCacheEntry(s, cache_)).get();
}

void ModalBridgeForce::realizeAcceleration(const SimTK::State& s) const {
    const Eigen::VectorXd q = getModalCoordinates(s), qdot = getModalVelocities(s);
    const Eigen::VectorXd qddot = getCouplingCache(s).modal_force -
                                  two_zeta_omega_.cwiseProduct(qdot) -
                                  omega2_.cwiseProduct(q);
    SimTK::Vector& zdot = forces_.updZDot(s);
    writeSlice(zdot, z0_, qdot);
    writeSlice(zdot, z0_ + getModeCount(), qddot);
}

SimTK::Real ModalBridgeForce::calcPotentialEnergy(const SimTK::State& s) const {
    const Eigen::VectorXd q = getModalCoordinates(s);
    double e = 0.5 * omega2_.dot(q.cwiseAbs2());
    for (int i = 0; i < getWheelCount(); ++i) {
        const WheelContact& w = wheels_[i];
        const WheelRail r = calcWheelRail(s, i, q);
        e += 0.5 * w.stiffness_N_m * r.compression_m * r.compression_m +
             w.static_load_N * r.rail_z_m +
             0.5 * w.lateral_stiffness_N_m * r.lateral_gap_m * r.lateral_gap_m;
    }
    return e;
}

double ModalBridgeForce::calcBridgeKineticEnergy(const SimTK::State& s) const {
    return 0.5 * getModalVelocities(s).squaredNorm();
}

}  // namespace tb
