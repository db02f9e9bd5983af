#include "oma/ambient.h"

#include "common/units.h"
#include "common/unusable_settings.h"

#include <Eigen/Cholesky>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>

namespace tb {

Eigen::MatrixXd simulateAmbient(const ModalBridge& b, const AmbientOptions& o) {
    std::vector<int> modes;
    for (int m = 0; m < b.getModeCount(); ++m)
        if (b.frequency_hz[m] < 0.45 * o.fs_hz) modes.push_back(m);
    if (modes.empty())
        throw UnusableSettings("no mode of " + b.name + " lies below 0.45 of the sampling frequency");
    const double wanted = std::round(o.duration_s * o.fs_hz);
    if (!(wanted >= 2 && wanted * o.channels.size() <= kMaxAmbientValues))
        throw UnusableSettings("records of " + std::to_string(wanted) + " samples of " + std::to_string(o.channels.size()) +
                               " channels: expected at least 2 samples and at most " +
                               std::to_string(static_cast<long>(kMaxAmbientValues)) + " values");
    const int n = modes.size(), samples = static_cast<int>(wanted);
    const double h = 1 / o.fs_hz;

    // Modal forces of independent unit white noise at every rail node: their
    // covariance is S = Phi_L' Phi_L; generate them as L z, L L' = S.
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
    for (const RailLine& r : b.rail_lines)
        for (const Eigen::MatrixXd* shapes : {&r.vertical_m, &r.lateral_m}) {
            Eigen::MatrixXd P(shapes->rows(), n);
            for (int k = 0; k < n; ++k) P.col(k) = shapes->col(modes[k]);
            S += P.transpose() * P;
        }
    S.diagonal().array() += 1e-12 * S.diagonal().maxCoeff();
    const Eigen::MatrixXd L = S.llt().matrixL();

    // Exact zero-order-hold step of q'' + 2 zeta w q' + w^2 q = f for each mode.
    std::vector<Eigen::Matrix<double, 2, 3>> step(n);
    Eigen::VectorXd w(n), z(n);
    for (int k = 0; k < n; ++k) {
        w[k] = kTwoPi * b.frequency_hz[modes[k]];
        z[k] = b.damping_ratio[modes[k]];
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        a(0, 1) = 1;
        a(1, 0) = -w[k] * w[k];
        a(1, 1) = -2 * z[k] * w[k];
        a(1, 2) = 1;
        step[k] = (a * h).exp().topRows(2);
    }
    Eigen::MatrixXd R(o.channels.size(), n);
    for (size_t c = 0; c < o.channels.size(); ++c) {
        const RecoveryRow& row = b.findOutput(o.channels[c]);
        for (int k = 0; k < n; ++k) R(c, k) = row.row[modes[k]];
    }

    std::mt19937 rng(o.seed);
    std::normal_distribution<double> white(0, 1);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), e(n), acc(n);
    Eigen::MatrixXd y(o.channels.size(), samples);
    // Five time constants of the slowest-decaying mode, so that the records start stationary.
    const double settle_samples = (5 / (z.array() * w.array()).minCoeff()) * o.fs_hz;
    if (!(settle_samples <= kMaxAmbientValues))
        throw UnusableSettings("the modes of " + b.name + " are too lightly damped to settle under the noise (" +
                               "the least damped takes five time constants of " +
                               std::to_string(settle_samples / o.fs_hz) + " s; damping 0 never settles)");
    const int settle = static_cast<int>(settle_samples);
    for (int t = -settle; t < samples; ++t) {
        for (int k = 0; k < n; ++k) e[k] = white(rng);
        const Eigen::VectorXd f = L * e;
        for (int k = 0; k < n; ++k) {
            acc[k] = f[k] - 2 * z[k] * w[k] * v[k] - w[k] * w[k] * q[k];
            const Eigen::Vector3d s(q[k], v[k], f[k]);
            q[k] = step[k].row(0).dot(s);
            v[k] = step[k].row(1).dot(s);
        }
        if (t >= 0) y.col(t) = R * acc;
    }
    for (int c = 0; c < y.rows(); ++c) {
        const double rms = std::sqrt(y.row(c).squaredNorm() / samples);
        for (int t = 0; t < samples; ++t) y(c, t) += o.noise_ratio * rms * white(rng);
    }
    return y;
}

}  // namespace tb
