// References for the solvers' tests (and the beam and trains they run on) that share none of the solvers' code:
// Yang & Yau's sprung mass on a simply supported beam (1997), integrated by
// fixed-step RK4 on the modal equations, and Fryba's closed-form moving force.
#pragma once

#include "bridge/analytic_bridge.h"
#include "bridge/modal_bridge.h"
#include "common/units.h"
#include "solvers/results.h"
#include "solvers/run_settings.h"
#include "vehicle/consist.h"

#include <string>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tb {

inline constexpr double kG = 9.80665;
inline constexpr double kL = 25, kEI = 8.323e9, kMu = 2303;  // yang_yau_beam.toml
inline constexpr double kMv = 5750, kKv = 1595e3, kMw = 5;   // quarter_car.urdf
inline constexpr int kModes = 10;
inline constexpr double kSpeed = kmhToMs(100);

inline double phi(int n, double x) {
    return x <= 0 || x >= kL ? 0 : std::sqrt(2 / (kMu * kL)) * std::sin(n * kPi * x / kL);
}
inline double omega(int n) { return std::pow(n * kPi / kL, 2) * std::sqrt(kEI / kMu); }

struct Peaks {
    double midspan_m = 0, body_mps2 = 0;
};

// Fixed-step RK4 of s' = rhs(t, s) over the crossing, 0 to L / v, for a
// state (q, q', y, y', ...) of the beam's modes and the body: the peak
// midspan deflection and the peak of the body's acceleration y''.
template <class Rhs>
Peaks integrateCrossing(const Rhs& rhs, int size, double dt) {
    const int n = kModes;
    std::vector<double> s(size, 0);
    Peaks p;
    const int steps = static_cast<int>(std::round(kL / kSpeed / dt));
    auto add = [&](const std::vector<double>& a, const std::vector<double>& b, double h) {
        std::vector<double> out(size);
        for (int i = 0; i < size; ++i) out[i] = a[i] + h * b[i];
        return out;
    };
    for (int k = 0; k < steps; ++k) {
        const double t = k * dt;
        const auto k1 = rhs(t, s), k2 = rhs(t + dt / 2, add(s, k1, dt / 2)),
                   k3 = rhs(t + dt / 2, add(s, k2, dt / 2)), k4 = rhs(t + dt, add(s, k3, dt));
        for (int i = 0; i < size; ++i) s[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        double w = 0;
        for (int i = 0; i < n; ++i) w += phi(i + 1, kL / 2) * s[i];
        p.midspan_m = std::max(p.midspan_m, std::abs(w));
        p.body_mps2 = std::max(p.body_mps2, std::abs(rhs(t + dt, s)[2 * n + 1]));
    }
    return p;
}

// The sprung mass with a massless wheel that stays on the beam (the study's
// perfect contact), or with the 5 kg wheelset on a contact spring of total
// stiffness kc. State: q (modes), qdot, y, ydot, zw, zwdot (the last two
// unused without a spring: one size for both keeps GCC's bounds analysis quiet).
inline Peaks integrateReference(double kc, double dt = 2e-5) {
    const bool spring = kc > 0;
    const int n = kModes, size = 2 * n + 4;
    auto rhs = [&](double t, const std::vector<double>& s) {
        std::vector<double> d(size, 0);
        const double x = kSpeed * t;
        double w = 0;
        for (int i = 0; i < n; ++i) w += phi(i + 1, x) * s[i];
        const double y = s[2 * n];
        double force;  // pressing wheel and rail together
        if (spring) {
            const double zw = s[2 * n + 2];
            force = (kMv + kMw) * kG + kc * (w - zw);
            d[2 * n + 2] = s[2 * n + 3];
            d[2 * n + 3] = (kc * (w - zw) - kKv * (zw - y)) / kMw;
            d[2 * n + 1] = -kKv * (y - zw) / kMv;
        } else {
            force = kMv * kG + kKv * (w - y);
            d[2 * n + 1] = kKv * (w - y) / kMv;
        }
        d[2 * n] = s[2 * n + 1];
        for (int i = 0; i < n; ++i) {
            d[i] = s[n + i];
            d[n + i] = -omega(i + 1) * omega(i + 1) * s[i] - phi(i + 1, x) * force;
        }
        return d;
    };
    return integrateCrossing(rhs, size, dt);
}

// The damped sprung mass on a heavy wheelset (damped_quarter_car.urdf:
// body kMv on kKv and c, wheelset m_w) kept on the beam: the wheel moves as
// the beam under it, z_w = sum phi_n(vt) q_n, with the velocity
// phi q' + v phi_x q and the acceleration phi q'' + 2 v phi_x q' + v^2 phi_xx q
// of the exact sine shapes. The contact force N, which the wheel's
// acceleration and so the beam's make implicit, is solved at every stage.
// RK4 on (q, q', y, y').
inline Peaks integrateRailFollowingReference(double m_w, double c, double dt = 2e-5) {
    const int n = kModes, size = 2 * n + 2;
    auto rhs = [&](double t, const std::vector<double>& s) {
        std::vector<double> d(size, 0);
        const double x = kSpeed * t;
        const bool on = x > 0 && x < kL;
        double zw = 0, zw_dot = 0, r = 0, S = 0, phi_w2q = 0;
        for (int i = 0; i < n && on; ++i) {
            const double k = (i + 1) * kPi / kL, a = std::sqrt(2 / (kMu * kL));
            const double p = a * std::sin(k * x), px = a * k * std::cos(k * x), pxx = -k * k * p;
            zw += p * s[i];
            zw_dot += p * s[n + i] + kSpeed * px * s[i];
            r += 2 * kSpeed * px * s[n + i] + kSpeed * kSpeed * pxx * s[i];
            S += p * p;
            phi_w2q += p * omega(i + 1) * omega(i + 1) * s[i];
        }
        const double y = s[2 * n], y_dot = s[2 * n + 1];
        const double suspension = kKv * (zw - y) + c * (zw_dot - y_dot);  // up on the body
        // N = (M + m_w) g + suspension + m_w zw'', zw'' = sum phi q'' + r, q'' = -phi N - omega^2 q.
        const double N = on ? ((kMv + m_w) * kG + suspension + m_w * (r - phi_w2q)) / (1 + m_w * S) : 0;
        for (int i = 0; i < n; ++i) {
            d[i] = s[n + i];
            d[n + i] = -omega(i + 1) * omega(i + 1) * s[i] - phi(i + 1, x) * N;
        }
        d[2 * n] = y_dot;
        d[2 * n + 1] = suspension / kMv;
        return d;
    };
    return integrateCrossing(rhs, size, dt);
}

inline ModalBridge makeBeam(double damping = 0, int rail_nodes = 201) {
    SimplySupportedSpans s;
    s.length_m = kL;
    s.EI_Nm2 = kEI;
    s.mass_per_length_kg_m = kMu;
    s.damping_ratio = damping;
    s.modes_per_span = kModes;
    s.nodes_per_span = rail_nodes;
    return makeSimplySupportedBridge(s);
}

inline Peaks calcPeaks(const Results& r, const ModalBridge& b) {
    const Eigen::VectorXd w = r.q * b.findOutput("midspan").row.transpose();
    return {w.cwiseAbs().maxCoeff(), r.carbody_vertical_mps2.cwiseAbs().maxCoeff()};
}

// Records both ratios of ours to the reference and expects each within its tolerance.
// `label` prefixes the recorded ratios when a test checks more than one run.
inline void expectPeaksNear(const Peaks& ours, const Peaks& ref, double midspan_tolerance,
                            double body_tolerance, const std::string& label = "") {
    ::testing::Test::RecordProperty(label + "midspan_ratio", std::to_string(ours.midspan_m / ref.midspan_m));
    ::testing::Test::RecordProperty(label + "body_acceleration_ratio", std::to_string(ours.body_mps2 / ref.body_mps2));
    EXPECT_NEAR(ours.midspan_m / ref.midspan_m, 1, midspan_tolerance) << ours.midspan_m << " vs " << ref.midspan_m;
    EXPECT_NEAR(ours.body_mps2 / ref.body_mps2, 1, body_tolerance) << ours.body_mps2 << " vs " << ref.body_mps2;
}

// A single crossing of the beam at kSpeed from its first support, sampled at 2 kHz.
inline RunSettings makeCrossingSettings() {
    RunSettings r;
    r.placement.speed_m_s = kSpeed;
    r.placement.front_x0_m = 0;
    r.free_vibration_s = 0;
    r.output_rate_hz = 2000;
    return r;
}

inline Train readTestTrain(const char* name) {
    return readTrain(std::string(TRAINBRIDGE_SOURCE_DIR) + "/tests/testdata/coupling/" + name);
}

// Fryba's undamped moving force P (downward) on the beam, midspan
// deflection (down negative) at time t after entering:
// w = -sum 2P/(mu L) / (omega_n^2 - Omega_n^2) [sin(Omega_n t) - Omega_n/omega_n sin(omega_n t)] sin(n pi/2),
// Omega_n = n pi v / L; at Omega_n = omega_n its limit (sin - Omega t cos)/(2 Omega^2).
inline double calcFrybaMidspan(double P, double v, double t, double L = kL, double EI = kEI,
                               double mu = kMu, int terms = 200) {
    double w = 0;
    for (int n = 1; n <= terms; ++n) {
        const double Om = n * kPi * v / L, om = std::pow(n * kPi / L, 2) * std::sqrt(EI / mu);
        const double shape = std::sin(n * kPi / 2);
        if (shape == 0) continue;
        const double response = std::abs(om - Om) < 1e-9 * om
                                    ? (std::sin(Om * t) - Om * t * std::cos(Om * t)) / (2 * Om * Om)
                                    : (std::sin(Om * t) - Om / om * std::sin(om * t)) / (om * om - Om * Om);
        w -= 2 * P / (mu * L) * response * shape;
    }
    return w;
}

}  // namespace tb
