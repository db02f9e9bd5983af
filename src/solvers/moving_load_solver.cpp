#include "solvers/moving_load_solver.h"

#include "coupling/rail_shapes.h"
#include "coupling/train_wheels.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <chrono>
#include <cmath>

namespace tb {
namespace {

// q'' + 2 zeta omega q' + omega^2 q = p(t), p linear over a step of length h:
// with the load and its (constant) rate as two more states, the system is
// linear and autonomous, so one step is exp(A h) exactly. Its first two rows
// give eight coefficients per mode, d(q1, qdot1) / d(q0, qdot0, p0, p1),
// computed once (Eigen's matrix exponential: Pade with scaling and squaring,
// accurate down to the smallest steps, where a closed form cancels digits).
class ExactModalStep {
public:
    ExactModalStep(const ModalBridge& b, double h) {
        const Eigen::VectorXd omega = b.calcAngularFrequencies(), c = b.calcModalDamping();
        const int n = omega.size();
        for (Eigen::ArrayXd* a : {&qq_, &qv_, &qp0_, &qp1_, &vq_, &vv_, &vp0_, &vp1_}) a->resize(n);
        for (int i = 0; i < n; ++i) {
            Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // state (q, qdot, p, pdot)
            A(0, 1) = 1;
            A(1, 0) = -omega[i] * omega[i];
            A(1, 1) = -c[i];
            A(1, 2) = 1;
            A(2, 3) = 1;
            const Eigen::Matrix4d E = (A * h).exp();
            // pdot = (p1 - p0) / h
            qq_[i] = E(0, 0), qv_[i] = E(0, 1), qp0_[i] = E(0, 2) - E(0, 3) / h, qp1_[i] = E(0, 3) / h;
            vq_[i] = E(1, 0), vv_[i] = E(1, 1), vp0_[i] = E(1, 2) - E(1, 3) / h, vp1_[i] = E(1, 3) / h;
        }
    }
    // Advances (q, qdot) over one step with the load going from p0 to p1.
    void advance(Eigen::ArrayXd& q, Eigen::ArrayXd& qdot, const Eigen::VectorXd& p0,
                 const Eigen::VectorXd& p1) const {
        const Eigen::ArrayXd q1 = qq_ * q + qv_ * qdot + qp0_ * p0.array() + qp1_ * p1.array();
        qdot = vq_ * q + vv_ * qdot + vp0_ * p0.array() + vp1_ * p1.array();
        q = q1;
    }

private:
    Eigen::ArrayXd qq_, qv_, qp0_, qp1_, vq_, vv_, vp0_, vp1_;  // d(q1, qdot1) / d(q0, qdot0, p0, p1)
};

}  // namespace

Results calcMovingLoadResponse(const ModalBridge& bridge, const std::vector<MovingLoad>& loads,
                       const RunSettings& settings, double t_end) {
    const auto start = std::chrono::steady_clock::now();
    const int substeps = calcStepsPerSample(settings.moving_load.step_s, settings.output_rate_hz,
                                            1 / settings.output_rate_hz);
    const double h = 1 / settings.output_rate_hz / substeps;
    const ExactModalStep exact(bridge, h);
    const RailShapes rail(bridge);
    const double speed = settings.placement.speed_m_s;
    const int n = bridge.getModeCount(), samples = calcSampleCount(settings, t_end);
    checkStepCount(t_end, h, "[moving_load] step_s");
    const Eigen::ArrayXd omega2 = bridge.calcAngularFrequencies().array().square();
    const Eigen::ArrayXd two_zeta_omega = bridge.calcModalDamping().array();

    auto calcModalForce = [&](double t, Eigen::VectorXd& p) {
        p.setZero();
        for (const MovingLoad& l : loads)
            rail.addWheelLoad(rail.findPoint(l.rail_line, settings.placement.findX(l.x_ref_m, t)), l.load_N, 0, 0, p);
    };
    Results r = allocateResults(SolverKind::MovingLoad, speed, settings.output_rate_hz, samples, n, 0, 0);
    Eigen::ArrayXd q = Eigen::ArrayXd::Zero(n), qdot = q;
    Eigen::VectorXd p(n), next(n);  // the modal load at the step's start and end
    calcModalForce(0, p);
    // Samples gathered a block at a time and written to the (samples x modes)
    // histories as blocks: a row at a time would touch a cache line per mode.
    constexpr int kBlock = 64;
    Eigen::MatrixXd q_block(n, kBlock), qddot_block(n, kBlock);
    for (int k = 0; k < samples; ++k) {
        for (int sub = 0; k > 0 && sub < substeps; ++sub) {
            calcModalForce(((k - 1) * substeps + sub + 1) * h, next);
            exact.advance(q, qdot, p, next);
            p.swap(next);
            ++r.steps;
        }
        r.time_s[k] = k / settings.output_rate_hz;
        q_block.col(k % kBlock) = q.matrix();
        qddot_block.col(k % kBlock) = (p.array() - two_zeta_omega * qdot - omega2 * q).matrix();
        if (k % kBlock == kBlock - 1 || k == samples - 1) {
            const int first = k - k % kBlock, count = k % kBlock + 1;
            r.q.middleRows(first, count) = q_block.leftCols(count).transpose();
            r.qddot.middleRows(first, count) = qddot_block.leftCols(count).transpose();
        }
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

std::vector<MovingLoad> findMovingLoads(const TrainLayout& layout) {
    std::vector<MovingLoad> loads;
    for (const TrainWheel& w : layout.wheels) loads.push_back({w.rail_line, w.x_ref_m, w.static_load_N});
    return loads;
}

Results runMovingLoad(const Train& train, const ModalBridge& bridge, const RunSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    if (settings.irregularity)
        throw UnusableSettings("the moving-load model has no vehicles, so no track irregularity can act on "
                               "it (run it on smooth rails: without [irregularity])");
    const TrainLayout layout = calcTrainLayout(train, bridge, settings.placement.track);
    const std::vector<MovingLoad> loads = findMovingLoads(layout);
    Results r = calcMovingLoadResponse(bridge, loads, settings,
                               calcEndTime(settings, layout.last_axle_m, bridge.length_m));
    // The wheels carry their static loads throughout.
    const int samples = r.time_s.size(), wheels = loads.size();
    r.wheel_normal_N.resize(samples, wheels);
    for (int w = 0; w < wheels; ++w) r.wheel_normal_N.col(w).setConstant(loads[w].load_N);
    r.wheel_lateral_N.setZero(samples, wheels);
    describeWheels(layout, r);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace tb
