#include "solvers/moving_load_solver.h"

#include "coupling/rail_shapes.h"
#include "coupling/train_wheels.h"

#include <chrono>
#include <cmath>

namespace tb {
namespace {

// q'' + 2 zeta omega q' + omega^2 q = p(t), p linear over a step of length h:
// the exact solution is a particular part (linear in t) plus the free decay
// of what remains, all per mode (0 <= zeta < 1, omega > 0). It is linear in
// (q0, q0', p0, p1), so the step is eight coefficients per mode, found by
// applying the closed form to each unit input.
class ExactModalStep {
public:
    ExactModalStep(const ModalBridge& b, double h) {
        const Eigen::ArrayXd omega = 2 * M_PI * b.frequency_hz.array();
        const Eigen::ArrayXd zw = b.damping_ratio.array() * omega;
        const Eigen::ArrayXd wd = omega * (1 - b.damping_ratio.array().square()).sqrt();
        const Eigen::ArrayXd e = (-zw * h).exp(), c = (wd * h).cos(), s = (wd * h).sin();
        const Eigen::ArrayXd w2 = omega.square();
        const int n = omega.size();
        auto solve = [&](const Eigen::ArrayXd& q0, const Eigen::ArrayXd& v0, const Eigen::ArrayXd& p0,
                         const Eigen::ArrayXd& p1, Eigen::ArrayXd& q1, Eigen::ArrayXd& v1) {
            const Eigen::ArrayXd slope = (p1 - p0) / h;
            const Eigen::ArrayXd c1 = slope / w2;  // particular part c0 + c1 t
            const Eigen::ArrayXd c0 = p0 / w2 - 2 * zw * slope / (w2 * w2);
            const Eigen::ArrayXd A = q0 - c0;      // free part e^(-zeta omega t) (A cos + B sin)
            const Eigen::ArrayXd B = (v0 - c1 + zw * A) / wd;
            q1 = e * (A * c + B * s) + c0 + c1 * h;
            v1 = e * ((wd * B - zw * A) * c - (wd * A + zw * B) * s) + c1;
        };
        const Eigen::ArrayXd one = Eigen::ArrayXd::Ones(n), zero = Eigen::ArrayXd::Zero(n);
        solve(one, zero, zero, zero, qq_, vq_);
        solve(zero, one, zero, zero, qv_, vv_);
        solve(zero, zero, one, zero, qp0_, vp0_);
        solve(zero, zero, zero, one, qp1_, vp1_);
    }
    // Advances (q, qdot) over one step with the load going from p0 to p1.
    void advance(Eigen::ArrayXd& q, Eigen::ArrayXd& qdot, const Eigen::ArrayXd& p0,
                 const Eigen::ArrayXd& p1) const {
        const Eigen::ArrayXd q1 = qq_ * q + qv_ * qdot + qp0_ * p0 + qp1_ * p1;
        qdot = vq_ * q + vv_ * qdot + vp0_ * p0 + vp1_ * p1;
        q = q1;
    }

private:
    Eigen::ArrayXd qq_, qv_, qp0_, qp1_, vq_, vv_, vp0_, vp1_;  // d(q1, qdot1) / d(q0, qdot0, p0, p1)
};

}  // namespace

Results runMovingLoads(const ModalBridge& bridge, const std::vector<MovingLoad>& loads,
                       const RunSettings& settings, double t_end) {
    const auto start = std::chrono::steady_clock::now();
    const int substeps = calcStepsPerSample(settings.moving_load.step_s, settings.output_rate_hz,
                                            1 / settings.output_rate_hz);
    const double h = 1 / settings.output_rate_hz / substeps;
    const ExactModalStep exact(bridge, h);
    const RailShapes rail(bridge);
    const double speed = settings.placement.speed_m_s, x0 = settings.placement.front_x0_m;
    const int n = bridge.getModeCount(), samples = calcSampleCount(settings, t_end);
    const Eigen::ArrayXd omega2 = (2 * M_PI * bridge.frequency_hz.array()).square();
    const Eigen::ArrayXd two_zeta_omega = 4 * M_PI * bridge.damping_ratio.array() * bridge.frequency_hz.array();

    auto calcModalForce = [&](double t) {
        Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
        for (const MovingLoad& l : loads)
            rail.addLoad(rail.findPoint(l.rail_line, x0 + speed * t + l.x_ref_m), 0, -l.load_N, p);
        return Eigen::ArrayXd(p);
    };
    Results r = allocateResults("moving-load", speed, samples, n, 0, loads.size());
    Eigen::ArrayXd q = Eigen::ArrayXd::Zero(n), qdot = q, p = calcModalForce(0);
    // Samples gathered a block at a time and written to the (samples x modes)
    // histories as blocks: a row at a time would touch a cache line per mode.
    constexpr int kBlock = 64;
    Eigen::MatrixXd q_block(n, kBlock), qddot_block(n, kBlock);
    for (int k = 0; k < samples; ++k) {
        for (int sub = 0; k > 0 && sub < substeps; ++sub) {
            const Eigen::ArrayXd next = calcModalForce(((k - 1) * substeps + sub + 1) * h);
            exact.advance(q, qdot, p, next);
            p = next;
            ++r.steps;
        }
        r.time_s[k] = k / settings.output_rate_hz;
        q_block.col(k % kBlock) = q.matrix();
        qddot_block.col(k % kBlock) = (p - two_zeta_omega * qdot - omega2 * q).matrix();
        if (k % kBlock == kBlock - 1 || k == samples - 1) {
            const int first = k - k % kBlock, count = k % kBlock + 1;
            r.q.middleRows(first, count) = q_block.leftCols(count).transpose();
            r.qddot.middleRows(first, count) = qddot_block.leftCols(count).transpose();
        }
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

Results runMovingLoad(const Train& train, const ModalBridge& bridge, const RunSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    const TrainLayout layout = layTrain(train, bridge, settings.placement.track);
    std::vector<MovingLoad> loads;
    for (const TrainWheel& w : layout.wheels) loads.push_back({w.rail_line, w.x_ref_m, w.static_load_N});
    Results r = runMovingLoads(bridge, loads, settings,
                               calcEndTime(settings, layout.last_axle_m, bridge.length_m));
    r.wheel_lateral_N.setZero();
    for (size_t w = 0; w < loads.size(); ++w) {
        r.wheel_normal_N.col(w).setConstant(loads[w].load_N);
        r.wheel_static_N.push_back(loads[w].load_N);
        r.wheel_names.push_back(layout.wheels[w].name);
        r.wheel_vehicle.push_back(layout.wheels[w].vehicle);
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace tb
