#include "solvers/staggered_solver.h"

#include "coupling/rail_irregularity.h"
#include "coupling/rail_shapes.h"
#include "coupling/wheel_rail_contact.h"
#include "coupling/train_wheels.h"
#include "solvers/newmark.h"
#include "solvers/rail_following_vehicle.h"
#include "vehicle/floor_points.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tb {
namespace {

// Newmark's period error at 30 Hz (the filtered band) is (omega dt)^2 / 12 = 0.3% at 1 ms.
constexpr double kDefaultStep_s = 1e-3;

// The bridge subsystem: uncoupled modal equations, q'' + 2 zeta omega q' + omega^2 q = p.
class NewmarkModes {
public:
    NewmarkModes(const ModalBridge& b, const Newmark& scheme) : scheme_(scheme) {
        stiffness_ = b.calcAngularFrequencies().array().square();
        damping_ = b.calcModalDamping().array();
        effective_mass_ = 1 + scheme.getVelocityGain() * damping_ + scheme.getDisplacementGain() * stiffness_;
        q_ = qdot_ = qddot_ = Eigen::VectorXd::Zero(b.getModeCount());
    }
    void beginStep() {
        predicted_q_ = scheme_.predictDisplacement(q_, qdot_, qddot_);
        predicted_qdot_ = scheme_.predictVelocity(qdot_, qddot_);
    }
    Eigen::VectorXd solve(const Eigen::VectorXd& modal_force) const {
        return (modal_force.array() - damping_ * predicted_qdot_.array() - stiffness_ * predicted_q_.array()) /
               effective_mass_;
    }
    void acceptStep(const Eigen::VectorXd& qddot) {
        q_ = predicted_q_ + scheme_.getDisplacementGain() * qddot;
        qdot_ = predicted_qdot_ + scheme_.getVelocityGain() * qddot;
        qddot_ = qddot;
    }
    const Eigen::VectorXd& getPredictedQ() const { return predicted_q_; }
    const Eigen::VectorXd& getPredictedQdot() const { return predicted_qdot_; }
    const Eigen::VectorXd& getQ() const { return q_; }
    const Eigen::VectorXd& getQddot() const { return qddot_; }

private:
    Newmark scheme_;
    Eigen::ArrayXd stiffness_, damping_, effective_mass_;
    Eigen::VectorXd q_, qdot_, qddot_, predicted_q_, predicted_qdot_;
};

// The rail's motion under a moving wheel (RailShapes::calcMotion). Within a
// step it is linear in the new modal acceleration; the parts fixed by the
// prediction are kept.
class WheelRailMotion {
public:
    // At a step's start, with the wheel at x at the step's end: the parts the
    // predicted modal state (q^, q^') and the track's irregularity fix.
    bool predict(const RailShapes& rail, const IrregularityProfile* irregularity, const TrainWheel& wheel,
                 double x_m, double v, const Eigen::VectorXd& qp, const Eigen::VectorXd& qdp) {
        point_ = rail.findPoint(wheel.rail_line, x_m);
        predicted_ = rail.calcMotion(point_, v, qp, qdp);
        if (irregularity) addIrregularity(irregularity->calcRail(wheel.left_rail, x_m), v, predicted_);
        return point_.isOnLine();
    }
    // Displacement, velocity and acceleration (z, y) for the modal
    // acceleration a: calcMotion at q = q^ + du a, q' = q^' + dv a, plus phi a.
    void complete(const RailShapes& rail, const Eigen::VectorXd& a, double v, double du, double dv,
                  Eigen::Ref<Eigen::Vector2d> u, Eigen::Ref<Eigen::Vector2d> ud, Eigen::Ref<Eigen::Vector2d> udd) const {
        const RailShapes::RailValue z = rail.calcVertical(point_, a), y = rail.calcLateral(point_, a);
        const double za = z.w_m, zsa = z.slope, ya = y.w_m, ysa = y.slope;
        const RailShapes::Motion &zp = predicted_.z, &yp = predicted_.y;
        u << zp.u + du * za, yp.u + du * ya;
        ud << zp.v + dv * za + v * du * zsa, yp.v + dv * ya + v * du * ysa;
        udd << zp.convective_a + za + 2 * v * dv * zsa, yp.convective_a + ya + 2 * v * dv * ysa;
    }
    const RailShapes::Point& getPoint() const { return point_; }

private:
    RailShapes::Point point_;
    RailShapes::WheelMotion predicted_;
};

// The train and the bridge of one staggered run, advanced step by step.
class StaggeredRun {
public:
    StaggeredRun(const Train& train, const ModalBridge& bridge, const TrainLayout& layout,
                 const RunSettings& run, const Newmark& scheme)
        : layout_(layout), settings_(run.staggered), scheme_(scheme), placement_(run.placement),
          irregularity_(run.irregularity), rail_(bridge),
          modes_(bridge, scheme), motion_(layout.wheels.size()) {
        const int vehicle_count = train.vehicles.size(), wheel_count = layout.wheels.size();
        for (int v = 0, w = 0; v < vehicle_count; ++v) {
            std::vector<int> wheelsets;
            std::vector<double> y;
            first_wheel_.push_back(w);
            for (; w < wheel_count && layout.wheels[w].vehicle == v; ++w) {
                wheelsets.push_back(layout.wheels[w].wheelset);
                y.push_back(layout.wheels[w].y_m);
            }
            const int type = train.vehicles[v].type;
            std::vector<Eigen::Vector3d> floor;
            for (const FloorPoint& p : findFloorPoints(train.types[type])) floor.push_back(p.point_m);
            floor_point_count_.push_back(floor.size());
            vehicles_.emplace_back(train.types[type].spec, layout.models[type], wheelsets, y, scheme, floor);
            const int rows = 2 * vehicles_.back().getWheelCount();
            rail_u_.push_back(Eigen::VectorXd::Zero(rows));
        }
        rail_v_ = rail_a_ = forces_ = rail_u_;
        modal_force_ = Eigen::VectorXd::Zero(bridge.getModeCount());
        qddot_ = modal_force_;
    }

    struct StepOutcome {
        int iterations = 0;
        bool converged = false;
    };
    // One Newmark step to time t: both subsystems predicted, then alternated
    // until the accelerations settle.
    StepOutcome step(double t) {
        modes_.beginStep();
        for (RailFollowingVehicle& veh : vehicles_) veh.beginStep();
        const Eigen::VectorXd& qp = modes_.getPredictedQ();
        const Eigen::VectorXd& qdp = modes_.getPredictedQdot();
        bool coupled = false;  // a wheel on the bridge
        for (size_t w = 0; w < motion_.size(); ++w)
            coupled |= motion_[w].predict(rail_, irregularity_.get(), layout_.wheels[w],
                                          placement_.findX(layout_.wheels[w].x_ref_m, t),
                                          placement_.speed_m_s, qp, qdp);
        qddot_ = modes_.getQddot();  // first guess: the last step's
        relaxation_ = 1;
        first_pass_ = true;
        StepOutcome o;
        while (!o.converged && o.iterations < settings_.max_iterations) {
            ++o.iterations;
            // Uncoupled (no wheel on the bridge), one pass is exact.
            o.converged = iterate() || !coupled;
        }
        modes_.acceptStep(qddot_);
        for (RailFollowingVehicle& veh : vehicles_) veh.acceptStep();
        return o;
    }

    // The sample k of the results: the bridge, the car bodies, the wheel forces.
    void sample(int k, Results& r) const {
        r.q.row(k) = modes_.getQ().transpose();
        r.qddot.row(k) = modes_.getQddot().transpose();
        bool lifted = false;
        for (size_t v = 0, point = 0; v < vehicles_.size(); ++v) {
            const Eigen::Vector3d a = vehicles_[v].getCarBodyAcceleration();
            r.carbody_vertical_mps2(k, v) = a.z();
            r.carbody_lateral_mps2(k, v) = a.y();
            for (int i = 0; i < floor_point_count_[v]; ++i, ++point) {
                const Eigen::Vector3d f = vehicles_[v].getCarBodyPointAcceleration(i);
                r.floor_vertical_mps2(k, point) = f.z();
                r.floor_lateral_mps2(k, point) = f.y();
            }
            for (int j = 0; j < vehicles_[v].getWheelCount(); ++j) {
                const int w = first_wheel_[v] + j;
                r.wheel_normal_N(k, w) = layout_.wheels[w].static_load_N + forces_[v][2 * j];
                r.wheel_lateral_N(k, w) = forces_[v][2 * j + 1];
                lifted = lifted || isWheelOff(r.wheel_normal_N(k, w));
            }
        }
        if (lifted) ++r.lost_contact_samples;  // the rail would have to pull the wheel down
    }

    bool isFinite() const { return modes_.getQ().allFinite() && modes_.getQddot().allFinite(); }

private:
    // One pass: the vehicles on the rail as the bridge's current iterate
    // moves it, then the bridge under their forces. Converged, the vehicles
    // and wheel forces kept are those of the last pass, driven by the
    // bridge's previous iterate: within the tolerance.
    bool iterate() {
        const double du = scheme_.getDisplacementGain(), dv = scheme_.getVelocityGain();
        double vehicle_change = 0;
        for (size_t v = 0; v < vehicles_.size(); ++v) {
            for (int j = 0; j < vehicles_[v].getWheelCount(); ++j)
                motion_[first_wheel_[v] + j].complete(rail_, qddot_, placement_.speed_m_s, du, dv,
                                                      rail_u_[v].segment<2>(2 * j), rail_v_[v].segment<2>(2 * j),
                                                      rail_a_[v].segment<2>(2 * j));
            vehicle_change = std::max(vehicle_change, vehicles_[v].solve(rail_u_[v], rail_v_[v], rail_a_[v], forces_[v]));
        }
        // The bridge under the wheels' forces: static load plus the rails' reaction, reversed.
        modal_force_.setZero();
        for (size_t v = 0; v < vehicles_.size(); ++v)
            for (int j = 0; j < vehicles_[v].getWheelCount(); ++j) {
                const int w = first_wheel_[v] + j;
                rail_.addWheelLoad(motion_[w].getPoint(), layout_.wheels[w].static_load_N, forces_[v][2 * j],
                                   forces_[v][2 * j + 1], modal_force_);
            }
        const Eigen::VectorXd next = modes_.solve(modal_force_);
        const double size = next.norm(), change = (next - qddot_).norm();
        relax(next);
        return change <= settings_.tolerance * size && vehicle_change <= settings_.tolerance;
    }

    // Aitken's dynamic relaxation of the bridge's iterate (Irons and Tuck;
    // Kuttler and Wall for partitioned solvers): the plain alternation
    // diverges when the wheelsets held on the rails outweigh the modal mass
    // of the modes they ride on (a span alone, rail modes of a few tonnes),
    // as a partitioned solver's added-mass instability. The fixed point,
    // and so the converged step, is the same; the first pass is unrelaxed.
    void relax(const Eigen::VectorXd& next) {
        residual_.swap(previous_residual_);
        residual_ = next - qddot_;
        if (!first_pass_) {
            residual_change_ = residual_ - previous_residual_;  // sized once: no allocation after the first step
            const double c2 = residual_change_.squaredNorm();
            if (c2 > 0) relaxation_ *= -previous_residual_.dot(residual_change_) / c2;
        }
        first_pass_ = false;
        qddot_ += relaxation_ * residual_;
    }

    const TrainLayout& layout_;
    const StaggeredSettings& settings_;
    const Newmark scheme_;
    const TrainPlacement placement_;
    const std::shared_ptr<const IrregularityProfile> irregularity_;  // null: smooth rails
    const RailShapes rail_;
    NewmarkModes modes_;
    std::vector<RailFollowingVehicle> vehicles_;
    std::vector<int> first_wheel_;  // of each vehicle, in layout.wheels
    std::vector<int> floor_point_count_;  // of each vehicle
    std::vector<WheelRailMotion> motion_;
    std::vector<Eigen::VectorXd> rail_u_, rail_v_, rail_a_, forces_;  // per vehicle, two rows per wheel
    Eigen::VectorXd modal_force_, qddot_;
    Eigen::VectorXd residual_, previous_residual_, residual_change_;  // of the last two passes: Aitken's factor
    double relaxation_ = 1;
    bool first_pass_ = true;
};

}  // namespace

Results runStaggered(const Train& train, const ModalBridge& bridge, const RunSettings& settings,
                     const std::function<void(double, double)>& progress) {
    const auto start = std::chrono::steady_clock::now();
    const int substeps = calcStepsPerSample(settings.staggered.step_s, settings.output_rate_hz, kDefaultStep_s);
    const Newmark scheme{1 / settings.output_rate_hz / substeps};
    if (settings.placement.front_x0_m > 0)  // at rest on the rigid approach, the start is an equilibrium (zero accelerations)
        throw UnusableSettings("the staggered solver starts the train before the bridge (front_x0_m <= 0)");
    const TrainLayout layout = calcTrainLayout(train, bridge, settings.placement.track);
    const double t_end = calcEndTime(settings, layout.last_axle_m, bridge.length_m);
    const int samples = calcSampleCount(settings, t_end);
    checkStepCount(t_end, scheme.dt_s, "[staggered] step_s");
    checkIrregularityCoverage(settings, layout.last_axle_m, t_end);
    StaggeredRun run(train, bridge, layout, settings, scheme);

    Results r = allocateResults(SolverKind::Staggered, settings.placement.speed_m_s, settings.output_rate_hz,
                                samples, bridge.getModeCount(), train.vehicles.size(), layout.wheels.size());
    describeTrain(train, layout, r);
    r.irregular_track = settings.irregularity != nullptr;
    auto last_report = start;
    double t = 0;
    for (int k = 0; k < samples; ++k) {
        for (int sub = 0; k > 0 && sub < substeps; ++sub) {
            t = ((k - 1) * substeps + sub + 1) * scheme.dt_s;
            const StaggeredRun::StepOutcome o = run.step(t);
            ++r.steps;
            r.iterations += o.iterations;
            r.max_step_iterations = std::max(r.max_step_iterations, o.iterations);
            if (!o.converged && r.unconverged_steps++ == 0) r.first_unconverged_time_s = t;
        }
        if (!run.isFinite()) {
            std::ostringstream m;
            m << "the simulation diverged at t = " << t
              << " s: the bridge's modal state is not finite (try a smaller [staggered] step_s)";
            throw SimulationDiverged(m.str());
        }
        r.time_s[k] = k / settings.output_rate_hz;
        run.sample(k, r);
        const auto now = std::chrono::steady_clock::now();
        if (progress && now - last_report > std::chrono::seconds(1)) {
            progress(r.time_s[k], t_end);
            last_report = now;
        }
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace tb
