// The bridge inside the Simbody system: a force element that owns the modal
// coordinates. q and qdot of every mode are z states, so Simbody's
// integrator advances the modal equations (the study's eq. 4,
// qddot + 2 zeta omega qdot + omega^2 q = Phi^T P) together with the vehicles,
// in one state vector. Each wheel presses on a rail line through a contact
// spring (wheel_rail_contact.h) and is guided laterally by another; their
// forces act on the wheelsets and, through the rail-line shapes, on the modes.
// Or, with perfect contact (held_wheelsets.h), the rail carries the
// wheelsets: their inertia joins the modal equations as a moving mass,
// (I + Phi_c^T A Phi_c) qddot = ..., solved here by conjugate gradients.
// The track's irregularity, when there is one, lies on top of the rail's
// motion in both (coupling/rail_irregularity.h). The bridge's stiff modes,
// when some are kept quasi-statically (quasi_static_modes.h), add their
// static response to the wheel loads to the rail under the wheels.
//
// Axes: x along the bridge from its first abutment, y left, z up. The
// vehicles' coordinates are measured in a frame that travels with the train
// at the constant speed; a wheel's station is at x = front_x0 + v t + x_ref.
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/held_wheelsets.h"
#include "coupling/quasi_static_modes.h"
#include "coupling/rail_shapes.h"
#include "track/irregularity_profile.h"

#include <Eigen/Core>
#include <Simbody.h>

#include <memory>
#include <vector>

namespace tb {

struct WheelContact {
    SimTK::MobilizedBodyIndex wheelset;  // invalid when the rail holds the wheelsets
    SimTK::Vec3 station;    // contact point on the wheelset, from its centre of mass
    double x_ref_m = 0;     // along the travelling frame (the train's front at 0)
    double z_ref_m = 0;     // height of the contact point in the reference state
    double y_ref_m = 0;
    int rail_line = 0;      // in ModalBridge::rail_lines
    bool left_rail = true;  // which rail's irregularity
    double static_load_N = 0;
    double stiffness_N_m = 0;          // normal (contact springs only)
    double lateral_stiffness_N_m = 0;  // guidance (contact springs only)
};

// The loads between the vehicles and the rails at one state (Stage::Dynamics).
// Every vector is sized once, in realizeTopology: a realization allocates nothing.
struct BridgeCouplingCache {
    Eigen::VectorXd modal_force;        // Phi^T P, per mode (held: without the term in qddot)
    std::vector<RailShapes::Point> points;  // where each wheel is
    // The rail's dynamic force on each wheel (z up, y left per wheel; the
    // static load not included). Held wheelsets: without the part that
    // gives them the modal acceleration's rail acceleration, Phi_c qddot.
    Eigen::VectorXd rail_forces_N;
    // Held wheelsets: the rail's motion under each wheel (z, y rows), the
    // part of its acceleration that does not depend on qddot, and the
    // springs' working storage.
    Eigen::VectorXd rail_u, rail_v, rail_convective_a;
    HeldWheelsets::Scratch held;
    // Quasi-static modes: their coordinates, the rail's displacement and
    // velocity under the wheels from them (z, y rows), the loads on the
    // rail that make them, and a held run's trial motion and body forces.
    Eigen::VectorXd stiff_q, stiff_qdot, stiff_u, stiff_v, rail_load_N, trial_u, trial_v;
    SimTK::Vector_<SimTK::SpatialVec> trial_body_forces;
};

// The wheel forces (Stage::Acceleration: with held wheelsets they carry
// the inertia of the modal acceleration).
struct WheelForces {
    std::vector<double> normal_N;   // per wheel, total (static + dynamic)
    std::vector<double> lateral_N;  // per wheel, rail on wheel
    int wheels_off = 0;             // out of contact (held: that would pull on the rail)
};

class ModalBridgeForce : public SimTK::Force::Custom::Implementation {
public:
    ModalBridgeForce(const SimTK::GeneralForceSubsystem& forces,
                     const SimTK::SimbodyMatterSubsystem& matter, const ModalBridge& bridge,
                     std::vector<WheelContact> wheels, double speed_m_s, double front_x0_m,
                     std::unique_ptr<const HeldWheelsets> held = nullptr,
                     std::shared_ptr<const IrregularityProfile> irregularity = nullptr,
                     std::unique_ptr<const QuasiStaticModes> stiff = nullptr);

    // The modal coordinates and velocities of a state, and their ż: views
    // into the state's z and ż (no copy), which follow the state's later
    // changes; copy them to keep a value.
    using ModalView = Eigen::Map<const Eigen::VectorXd>;
    ModalView getModalCoordinates(const SimTK::State& s) const;
    ModalView getModalVelocities(const SimTK::State& s) const;
    ModalView getModalAccelerations(const SimTK::State& s) const;  // Stage::Acceleration
    // Starts the bridge displaced and moving (free vibration from given modal coordinates).
    void setModalState(SimTK::State& s, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
    const BridgeCouplingCache& getCouplingCache(const SimTK::State& s) const;  // Stage::Dynamics
    // The quasi-static modes (null: none) and their coordinates under the
    // wheel loads of a state, the wheelsets' inertia included (Stage::Acceleration).
    const QuasiStaticModes* getQuasiStaticModes() const { return stiff_.get(); }
    void calcQuasiStaticCoordinates(const SimTK::State& s, Eigen::VectorXd& q) const;
    const WheelForces& getWheelForces(const SimTK::State& s) const;            // Stage::Acceleration
    double findWheelX(const SimTK::State& s, int wheel) const;
    // The bridge's kinetic energy, with that of the wheelsets it carries when
    // held (their motion includes the track's irregularity). The energies are
    // the integrated system's: std::logic_error with quasi-static modes.
    double calcBridgeKineticEnergy(const SimTK::State& s) const;
    int getModeCount() const { return omega2_.size(); }
    int getWheelCount() const { return wheels_.size(); }
    SimTK::ZIndex getFirstZIndex() const { return z0_; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces,
                   SimTK::Vector& mobility_forces) const override;
    // Bridge strain energy, contact springs and the work of the static wheel
    // loads on the bridge (P w_rail): conserved with the kinetic energies when
    // undamped, still and on smooth rails (an irregularity does work).
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    void realizeAcceleration(const SimTK::State& state) const override;

private:
    struct WheelRail {
        RailShapes::Point point;  // where the wheel is on its rail line
        double rail_z_m;          // the bridge's part of the rail's height
        double compression_m, lateral_gap_m;  // with the irregularity
    };
    using ModalRef = RailShapes::ModalRef;
    WheelRail calcWheelRail(const SimTK::State& s, int wheel, ModalRef q) const;
    // Held wheelsets: where every wheel is, the rail under it (z, y rows),
    // and the modal equations' operator x + Phi_c^T A Phi_c x.
    void findPoints(const SimTK::State& s, std::vector<RailShapes::Point>& points) const;
    void calcRailMotion(const std::vector<RailShapes::Point>& points, ModalRef q, ModalRef qdot,
                        Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& convective_a) const;
    struct CarriedMassScratch;
    // out = x + Phi_c^T A Phi_c x; also writes rail_x = Phi_c x.
    void applyCarriedMass(const std::vector<RailShapes::Point>& points, ModalRef x, Eigen::VectorXd& rail_x,
                          Eigen::VectorXd& out, Eigen::VectorXd& vehicle_force) const;
    void calcHeldForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;
    // Contact springs: the rail's force on each wheel into c.rail_forces_N
    // and where each wheel is into c.points, the rail raised by c.stiff_u.
    void calcContactForces(const SimTK::State& s, BridgeCouplingCache& c) const;
    // The stiff modes' static response to the wheels' loads, which depend on
    // it: c.stiff_u by fixed-point iteration from zero, each pass
    // recalculating c.rail_forces_N for the last c.stiff_u. Each pass
    // contracts the change by the wheel's stiffness times the stiff modes'
    // flexibility under it (1e-4 on a suspension, 5e-2 on a Hertz spring).
    template <class RailForces>
    void solveQuasiStatic(BridgeCouplingCache& c, const RailForces& calcRailForces) const;
    // The modal accelerations into m.qddot, and the rail's force on each
    // wheel with their part in them into m.rail_forces_N.
    void calcHeldModalAccelerations(const SimTK::State& s, CarriedMassScratch& m) const;

    const SimTK::GeneralForceSubsystem& forces_;
    const SimTK::SimbodyMatterSubsystem& matter_;
    std::vector<WheelContact> wheels_;
    double speed_m_s_, front_x0_m_;
    Eigen::VectorXd omega2_, two_zeta_omega_;
    RailShapes rail_;
    std::unique_ptr<const HeldWheelsets> held_;
    std::shared_ptr<const IrregularityProfile> irregularity_;  // null: smooth rails
    std::unique_ptr<const QuasiStaticModes> stiff_;            // null: every mode integrated
    // Set in realizeTopology: mutable because Simbody's topology hook is const.
    mutable SimTK::ZIndex z0_;
    mutable SimTK::CacheEntryIndex cache_, wheel_cache_;
    mutable SimTK::CacheEntryIndex scratch_;  // realizeAcceleration's working storage, never "realized"
};

}  // namespace tb
