#include "coupling/modal_bridge_force.h"

#include "coupling/coupling_settings.h"
#include "coupling/rail_irregularity.h"
#include "coupling/wheel_rail_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tb {
namespace {

// The carried mass's conjugate gradients stop at this residual relative to
// the right-hand side: far below the integrator's accuracy (1e-3), and
// reached in about three products on the default job (docs/coupling.md).
constexpr double kCarriedMassTolerance = 1e-6;
// The operator is I plus a small positive semi-definite part: CG converges in
// a handful of products, so reaching this many means a broken operator.
constexpr int kCarriedMassMaxIterations = 100;

}  // namespace

ModalBridgeForce::ModalBridgeForce(const SimTK::GeneralForceSubsystem& forces,
                                   const SimTK::SimbodyMatterSubsystem& matter,
                                   const ModalBridge& bridge, std::vector<WheelContact> wheels,
                                   double speed_m_s, double front_x0_m,
                                   std::unique_ptr<const HeldWheelsets> held,
                                   std::shared_ptr<const IrregularityProfile> irregularity,
                                   std::unique_ptr<const QuasiStaticModes> stiff)
    : forces_(forces), matter_(matter), wheels_(std::move(wheels)),
      speed_m_s_(speed_m_s), front_x0_m_(front_x0_m), rail_(bridge), held_(std::move(held)),
      irregularity_(std::move(irregularity)), stiff_(std::move(stiff)) {
    omega2_ = bridge.calcAngularFrequencies().cwiseAbs2();
    two_zeta_omega_ = bridge.calcModalDamping();
}

// realizeAcceleration's working storage with held wheelsets: the conjugate
// gradients' vectors, the rail's acceleration under the wheels and the rail
// forces with their inertia part.
struct ModalBridgeForce::CarriedMassScratch {
    Eigen::VectorXd qddot, b, r, p, Ap;             // per mode
    Eigen::VectorXd rail_a, rail_p, rail_forces_N;  // per wheel, z and y rows
    Eigen::VectorXd vehicle_force;                  // the largest vehicle's rows
};

void ModalBridgeForce::realizeTopology(SimTK::State& state) const {
    const int n = getModeCount(), rows = 2 * getWheelCount();
    z0_ = forces_.allocateZ(state, SimTK::Vector(2 * n, 0.0));
    BridgeCouplingCache c;
    c.modal_force = Eigen::VectorXd::Zero(n);
    c.points.resize(wheels_.size());
    c.rail_forces_N = Eigen::VectorXd::Zero(rows);
    if (held_) {
        c.rail_u = c.rail_v = c.rail_convective_a = Eigen::VectorXd::Zero(rows);
        c.held = held_->makeScratch();
    }
    if (stiff_) {
        c.stiff_q = c.stiff_qdot = Eigen::VectorXd::Zero(stiff_->getModeCount());
        c.stiff_u = c.stiff_v = c.rail_load_N = c.trial_u = c.trial_v = Eigen::VectorXd::Zero(rows);
        c.trial_body_forces.resize(matter_.getNumBodies());
    }
    cache_ = forces_.allocateLazyCacheEntry(state, SimTK::Stage::Dynamics,
                                            new SimTK::Value<BridgeCouplingCache>(c));
    WheelForces w;
    w.normal_N.assign(wheels_.size(), 0);
    w.lateral_N.assign(wheels_.size(), 0);
    wheel_cache_ = forces_.allocateLazyCacheEntry(state, SimTK::Stage::Acceleration,
                                                  new SimTK::Value<WheelForces>(w));
    if (held_) {
        CarriedMassScratch m;
        m.qddot = m.b = m.r = m.p = m.Ap = Eigen::VectorXd::Zero(n);
        m.rail_a = m.rail_p = m.rail_forces_N = Eigen::VectorXd::Zero(rows);
        int largest = 0;
        for (int v = 0; v < held_->getVehicleCount(); ++v) largest = std::max(largest, held_->getRows(v).count);
        m.vehicle_force = Eigen::VectorXd::Zero(largest);
        scratch_ = forces_.allocateLazyCacheEntry(state, SimTK::Stage::Acceleration,
                                                  new SimTK::Value<CarriedMassScratch>(m));
    }
}

namespace {

// n values of a subsystem's z (or zdot) from `first` on, in place. Simbody
// keeps a subsystem's z as one contiguous block of the state's y.
Eigen::Map<const Eigen::VectorXd> mapSlice(const SimTK::Vector& z, int first, int n) {
    if (!z.hasContiguousData()) throw std::logic_error("ModalBridgeForce: the z states are not contiguous");
    return Eigen::Map<const Eigen::VectorXd>(&z[0] + first, n);
}
Eigen::Map<Eigen::VectorXd> mapSlice(SimTK::Vector& z, int first, int n) {
    if (!z.hasContiguousData()) throw std::logic_error("ModalBridgeForce: the z states are not contiguous");
    return Eigen::Map<Eigen::VectorXd>(&z[0] + first, n);
}

}  // namespace

ModalBridgeForce::ModalView ModalBridgeForce::getModalCoordinates(const SimTK::State& s) const {
    return mapSlice(forces_.getZ(s), z0_, getModeCount());
}

ModalBridgeForce::ModalView ModalBridgeForce::getModalVelocities(const SimTK::State& s) const {
    return mapSlice(forces_.getZ(s), z0_ + getModeCount(), getModeCount());
}

ModalBridgeForce::ModalView ModalBridgeForce::getModalAccelerations(const SimTK::State& s) const {
    return mapSlice(forces_.getZDot(s), z0_ + getModeCount(), getModeCount());
}

void ModalBridgeForce::setModalState(SimTK::State& s, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qdot) const {
    if (q.size() != getModeCount() || qdot.size() != getModeCount())
        throw std::invalid_argument("ModalBridgeForce::setModalState: " + std::to_string(q.size()) + " and " +
                                    std::to_string(qdot.size()) + " values for " +
                                    std::to_string(getModeCount()) + " modes");
    SimTK::Vector& z = forces_.updZ(s);
    mapSlice(z, z0_, getModeCount()) = q;
    mapSlice(z, z0_ + getModeCount(), getModeCount()) = qdot;
}

double ModalBridgeForce::findWheelX(const SimTK::State& s, int wheel) const {
    return TrainPlacement{0, speed_m_s_, front_x0_m_}.findX(wheels_[wheel].x_ref_m, s.getTime());
}

ModalBridgeForce::WheelRail ModalBridgeForce::calcWheelRail(const SimTK::State& s, int i, ModalRef q) const {
    const WheelContact& w = wheels_[i];
    WheelRail r;
    r.point = rail_.findPoint(w.rail_line, findWheelX(s, i));
    r.rail_z_m = rail_.calcVertical(r.point, q).w_m;
    double rail_z = r.rail_z_m, rail_y = rail_.calcLateral(r.point, q).w_m;
    if (irregularity_) {
        const IrregularityProfile::RailValue ir = irregularity_->calcRail(w.left_rail, r.point.x_m);
        rail_z += ir.vertical.r_m;
        rail_y += ir.lateral.r_m;
    }
    const SimTK::Vec3 p =
        matter_.getMobilizedBody(w.wheelset).findStationLocationInGround(s, w.station);
    // The rail moving down (w < 0) opens the contact; the wheel moving down closes it.
    r.compression_m = rail_z - (p[2] - w.z_ref_m);
    r.lateral_gap_m = rail_y - (p[1] - w.y_ref_m);
    return r;
}

namespace {

// The stiff modes' response has converged when a pass changes it by less
// than this, relative to its size, far below the integrator's accuracy.
constexpr double kQuasiStaticTolerance = 1e-6;
// Each pass contracts the change at least twentyfold on a Hertz spring
// (docs/coupling.md): this many passes without converging means a contact
// stiffer than the bridge under it, which the quasi-static modes cannot carry.
constexpr int kQuasiStaticMaxPasses = 30;

}  // namespace

template <class RailForces>
void ModalBridgeForce::solveQuasiStatic(BridgeCouplingCache& c, const RailForces& calcRailForces) const {
    const RailShapes& rail = stiff_->getRail();
    c.stiff_u.setZero();
    c.stiff_v.setZero();
    for (int pass = 0;; ++pass) {
        calcRailForces();
        for (int i = 0; i < getWheelCount(); ++i) {
            c.rail_load_N[2 * i] = -(wheels_[i].static_load_N + c.rail_forces_N[2 * i]);
            c.rail_load_N[2 * i + 1] = -c.rail_forces_N[2 * i + 1];
        }
        stiff_->calcCoordinates(c.points, c.rail_load_N, c.stiff_q);
        stiff_->calcConvectiveRate(c.points, c.rail_load_N, speed_m_s_, c.stiff_qdot);
        double change = 0, size = 0;
        for (int i = 0; i < getWheelCount(); ++i) {
            const RailShapes::RailValue z = rail.calcVertical(c.points[i], c.stiff_q);
            const RailShapes::RailValue y = rail.calcLateral(c.points[i], c.stiff_q);
            change = std::max({change, std::abs(z.w_m - c.stiff_u[2 * i]), std::abs(y.w_m - c.stiff_u[2 * i + 1])});
            size = std::max({size, std::abs(z.w_m), std::abs(y.w_m)});
            c.stiff_u.segment<2>(2 * i) << z.w_m, y.w_m;
            // The rail under a moving wheel, Phi(x_i) q: its rate is Phi(x_i) qdot + v Phi'(x_i) q.
            c.stiff_v.segment<2>(2 * i) << rail.calcVertical(c.points[i], c.stiff_qdot).w_m + speed_m_s_ * z.slope,
                rail.calcLateral(c.points[i], c.stiff_qdot).w_m + speed_m_s_ * y.slope;
        }
        if (change <= kQuasiStaticTolerance * size) return;
        if (pass == kQuasiStaticMaxPasses)
            throw std::runtime_error("the quasi-static modes under the wheels did not converge in " +
                                     std::to_string(kQuasiStaticMaxPasses) + " passes");
    }
}

void ModalBridgeForce::calcContactForces(const SimTK::State& s, BridgeCouplingCache& c) const {
    const ModalView q = getModalCoordinates(s);
    for (int i = 0; i < getWheelCount(); ++i) {
        const WheelContact& w = wheels_[i];
        WheelRail r = calcWheelRail(s, i, q);
        if (stiff_) {
            r.compression_m += c.stiff_u[2 * i];
            r.lateral_gap_m += c.stiff_u[2 * i + 1];
        }
        const NormalContact n = calcNormalContact(w.static_load_N, w.stiffness_N_m, r.compression_m);
        c.points[i] = r.point;
        c.rail_forces_N[2 * i] = n.force_N - w.static_load_N;
        c.rail_forces_N[2 * i + 1] = w.lateral_stiffness_N_m * r.lateral_gap_m;  // rail on wheel
    }
}

void ModalBridgeForce::calcForce(const SimTK::State& s,
                                 SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    if (held_) return calcHeldForces(s, body_forces);
    BridgeCouplingCache& c = SimTK::Value<BridgeCouplingCache>::updDowncast(
                                 forces_.updCacheEntry(s, cache_)).upd();
    if (stiff_)
        solveQuasiStatic(c, [&] { calcContactForces(s, c); });
    else
        calcContactForces(s, c);
    c.modal_force.setZero();
    for (int i = 0; i < getWheelCount(); ++i) {
        const WheelContact& w = wheels_[i];
        const double fz = c.rail_forces_N[2 * i], fy = c.rail_forces_N[2 * i + 1];
        // The vehicle's coordinates already carry the static load against
        // gravity: the wheelset feels the change only. The rail feels all of it,
        // spread over the segment's two nodes by eq. (12).
        matter_.getMobilizedBody(w.wheelset).applyForceToBodyPoint(s, w.station, SimTK::Vec3(0, fy, fz), body_forces);
        rail_.addWheelLoad(c.points[i], w.static_load_N, fz, fy, c.modal_force);
    }
    forces_.markCacheValueRealized(s, cache_);
}

const BridgeCouplingCache& ModalBridgeForce::getCouplingCache(const SimTK::State& s) const {
    return SimTK::Value<BridgeCouplingCache>::downcast(forces_.getCacheEntry(s, cache_)).get();
}

const WheelForces& ModalBridgeForce::getWheelForces(const SimTK::State& s) const {
    return SimTK::Value<WheelForces>::downcast(forces_.getCacheEntry(s, wheel_cache_)).get();
}

void ModalBridgeForce::realizeAcceleration(const SimTK::State& s) const {
    const BridgeCouplingCache& c = getCouplingCache(s);
    const int n = getModeCount();
    const ModalView q = getModalCoordinates(s), qdot = getModalVelocities(s);
    Eigen::Map<Eigen::VectorXd> zdot = mapSlice(forces_.updZDot(s), z0_, 2 * n);
    zdot.head(n) = qdot;
    const Eigen::VectorXd* rail_forces = &c.rail_forces_N;
    if (held_) {
        CarriedMassScratch& m =
            SimTK::Value<CarriedMassScratch>::updDowncast(forces_.updCacheEntry(s, scratch_)).upd();
        calcHeldModalAccelerations(s, m);
        zdot.tail(n) = m.qddot;
        rail_forces = &m.rail_forces_N;
    } else {
        zdot.tail(n) = c.modal_force - two_zeta_omega_.cwiseProduct(qdot) - omega2_.cwiseProduct(q);
    }

    WheelForces& w = SimTK::Value<WheelForces>::updDowncast(forces_.updCacheEntry(s, wheel_cache_)).upd();
    w.wheels_off = 0;
    for (int i = 0; i < getWheelCount(); ++i) {
        w.normal_N[i] = wheels_[i].static_load_N + (*rail_forces)[2 * i];
        w.lateral_N[i] = (*rail_forces)[2 * i + 1];
        if (isWheelOff(w.normal_N[i])) ++w.wheels_off;
    }
    forces_.markCacheValueRealized(s, wheel_cache_);
}

void ModalBridgeForce::findPoints(const SimTK::State& s, std::vector<RailShapes::Point>& points) const {
    points.resize(getWheelCount());
    for (int i = 0; i < getWheelCount(); ++i) points[i] = rail_.findPoint(wheels_[i].rail_line, findWheelX(s, i));
}

void ModalBridgeForce::calcRailMotion(const std::vector<RailShapes::Point>& points, ModalRef q, ModalRef qdot,
                                      Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& convective_a) const {
    for (size_t i = 0; i < points.size(); ++i) {
        RailShapes::WheelMotion w = rail_.calcMotion(points[i], speed_m_s_, q, qdot);
        if (irregularity_)
            addIrregularity(irregularity_->calcRail(wheels_[i].left_rail, points[i].x_m), speed_m_s_, w);
        u.segment<2>(2 * i) << w.z.u, w.y.u;
        v.segment<2>(2 * i) << w.z.v, w.y.v;
        convective_a.segment<2>(2 * i) << w.z.convective_a, w.y.convective_a;
    }
}

void ModalBridgeForce::applyCarriedMass(const std::vector<RailShapes::Point>& points, ModalRef x,
                                        Eigen::VectorXd& rail_x, Eigen::VectorXd& out,
                                        Eigen::VectorXd& vehicle_force) const {
    // Vehicle by vehicle, so that the shapes under its wheels come from
    // memory once for both passes.
    out = x;
    rail_x.setZero();
    for (int v = 0; v < held_->getVehicleCount(); ++v) {
        const HeldWheelsets::Rows rows = held_->getRows(v);
        bool on_bridge = false;
        for (int i = rows.getFirstWheel(); i < rows.getEndWheel(); ++i) {
            on_bridge = on_bridge || points[i].isOnLine();
            rail_x[2 * i] = rail_.calcVertical(points[i], x).w_m;
            rail_x[2 * i + 1] = rail_.calcLateral(points[i], x).w_m;
        }
        if (!on_bridge) continue;
        auto force = vehicle_force.head(rows.count);
        force.setZero();
        held_->addInertiaForces(v, rail_x.segment(rows.first, rows.count), force);
        for (int i = rows.getFirstWheel(); i < rows.getEndWheel(); ++i) {
            const int row = 2 * i - rows.first;  // the wheel's z row in the vehicle's forces
            rail_.addLoad(points[i], force[row + 1], force[row], out);
        }
    }
}

void ModalBridgeForce::calcHeldForces(const SimTK::State& s,
                                      SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
    BridgeCouplingCache& c = SimTK::Value<BridgeCouplingCache>::updDowncast(
                                 forces_.updCacheEntry(s, cache_)).upd();
    findPoints(s, c.points);
    calcRailMotion(c.points, getModalCoordinates(s), getModalVelocities(s), c.rail_u, c.rail_v, c.rail_convective_a);
    // The springs' forces for the rail's motion (u, v), vehicle by vehicle:
    // on the bogies into `on_bodies`, on the rail into c.rail_forces_N.
    auto calcSprings = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                           SimTK::Vector_<SimTK::SpatialVec>& on_bodies) {
        for (int k = 0; k < held_->getVehicleCount(); ++k) {
            const HeldWheelsets::Rows rows = held_->getRows(k);
            held_->calcForces(k, s, matter_, u.segment(rows.first, rows.count), v.segment(rows.first, rows.count),
                              c.rail_convective_a.segment(rows.first, rows.count), on_bodies,
                              c.rail_forces_N.segment(rows.first, rows.count), c.held);
        }
    };
    if (stiff_) {
        // Trial passes with the rail lowered by the stiff modes, their forces
        // on the bogies set apart. The last pass's forces are the ones
        // applied: its iterate is within kQuasiStaticTolerance of the converged one.
        solveQuasiStatic(c, [&] {
            c.trial_u = c.rail_u + c.stiff_u;
            c.trial_v = c.rail_v + c.stiff_v;
            c.trial_body_forces.setToZero();
            calcSprings(c.trial_u, c.trial_v, c.trial_body_forces);
        });
        body_forces += c.trial_body_forces;
        c.rail_u += c.stiff_u;
        c.rail_v += c.stiff_v;
    } else {
        calcSprings(c.rail_u, c.rail_v, body_forces);
    }
    c.modal_force.setZero();
    for (int i = 0; i < getWheelCount(); ++i)
        rail_.addWheelLoad(c.points[i], wheels_[i].static_load_N, c.rail_forces_N[2 * i], c.rail_forces_N[2 * i + 1],
                           c.modal_force);
    forces_.markCacheValueRealized(s, cache_);
}

void ModalBridgeForce::calcQuasiStaticCoordinates(const SimTK::State& s, Eigen::VectorXd& q) const {
    if (!stiff_) throw std::logic_error("ModalBridgeForce: no modes are kept quasi-statically");
    // From the wheel loads with the wheelsets' inertia, which the wheels' own
    // pass could not have (it precedes the modal accelerations): the better
    // estimate of what the stiff modes carry.
    const BridgeCouplingCache& c = getCouplingCache(s);
    const WheelForces& w = getWheelForces(s);
    Eigen::VectorXd load(2 * getWheelCount());
    for (int i = 0; i < getWheelCount(); ++i) load.segment<2>(2 * i) << -w.normal_N[i], -w.lateral_N[i];
    stiff_->calcCoordinates(c.points, load, q);
}

void ModalBridgeForce::calcHeldModalAccelerations(const SimTK::State& s, CarriedMassScratch& m) const {
    const BridgeCouplingCache& c = getCouplingCache(s);
    m.b = c.modal_force - two_zeta_omega_.cwiseProduct(getModalVelocities(s)) -
          omega2_.cwiseProduct(getModalCoordinates(s));
    // The carried mass is symmetric positive semi-definite and small against
    // the bridge's unit modal masses: conjugate gradients from the bridge
    // alone reach kCarriedMassTolerance in three products on the default job
    // (each one pass over the wheels). Phi_c qddot, the rail's acceleration
    // under the wheels from the modes, is kept alongside.
    applyCarriedMass(c.points, m.b, m.rail_a, m.Ap, m.vehicle_force);
    m.qddot = m.b;
    m.r = m.b - m.Ap;
    m.p = m.r;
    double rr = m.r.squaredNorm();
    const double tolerance2 = kCarriedMassTolerance * kCarriedMassTolerance * std::max(m.b.squaredNorm(), 1e-300);
    for (int k = 0; rr > tolerance2; ++k) {
        if (k == kCarriedMassMaxIterations)
            throw std::runtime_error("the wheelsets' inertia on the bridge: conjugate gradients did not converge");
        applyCarriedMass(c.points, m.p, m.rail_p, m.Ap, m.vehicle_force);
        const double alpha = rr / m.p.dot(m.Ap);
        m.qddot += alpha * m.p;
        m.rail_a += alpha * m.rail_p;
        m.r -= alpha * m.Ap;
        const double rr_next = m.r.squaredNorm();
        m.p = m.r + (rr_next / rr) * m.p;
        rr = rr_next;
    }
    // The convective part of the rail's acceleration is in rail_forces_N already.
    m.rail_forces_N = c.rail_forces_N;
    for (int v = 0; v < held_->getVehicleCount(); ++v) {
        const HeldWheelsets::Rows rows = held_->getRows(v);
        held_->addInertiaForces(v, m.rail_a.segment(rows.first, rows.count),
                                m.rail_forces_N.segment(rows.first, rows.count));
    }
}

SimTK::Real ModalBridgeForce::calcPotentialEnergy(const SimTK::State& s) const {
    if (stiff_) throw std::logic_error("ModalBridgeForce: no energy with quasi-static modes (they are not states)");
    const ModalView q = getModalCoordinates(s);
    double e = 0.5 * omega2_.dot(q.cwiseAbs2());
    if (held_) {
        std::vector<RailShapes::Point> points;
        findPoints(s, points);
        Eigen::VectorXd u(2 * getWheelCount()), v(u.size()), a(u.size());
        calcRailMotion(points, q, Eigen::VectorXd::Zero(q.size()), u, v, a);
        // The static loads work on the bridge's motion alone, as on a contact spring (rail_z_m).
        for (int i = 0; i < getWheelCount(); ++i)
            e += wheels_[i].static_load_N * rail_.calcVertical(points[i], q).w_m;
        return e + held_->calcPotentialEnergy(s, matter_, u);
    }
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
    if (stiff_) throw std::logic_error("ModalBridgeForce: no energy with quasi-static modes (they are not states)");
    const ModalView qdot = getModalVelocities(s);
    double e = 0.5 * qdot.squaredNorm();
    if (!held_) return e;
    std::vector<RailShapes::Point> points;
    findPoints(s, points);
    Eigen::VectorXd u(2 * getWheelCount()), v(u.size()), a(u.size());
    calcRailMotion(points, getModalCoordinates(s), qdot, u, v, a);
    return e + held_->calcKineticEnergy(v);
}

}  // namespace tb
