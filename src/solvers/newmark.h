// Newmark-beta at a constant step, in acceleration form. Over a step the new
// displacement and velocity are linear in the new acceleration a1,
//   u1 = u0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1)
//   v1 = v0 + dt ((1 - gamma) a0 + gamma a1),
// so M a1 + C v1 + K u1 = F1 is solved for a1 with the effective mass
// M + gamma dt C + beta dt^2 K. The predicted parts (a1 = 0) are fixed for
// the step, which is what lets the staggered scheme iterate on a1 alone.
// beta = 1/4, gamma = 1/2 (the trapezoidal rule, the study's choice) is
// unconditionally stable and adds no numerical damping.
#pragma once

#include <Eigen/Core>

namespace tb {

struct Newmark {
    double dt_s = 1e-3;
    double beta = 0.25, gamma = 0.5;

    Eigen::VectorXd predictDisplacement(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                        const Eigen::VectorXd& a0) const {
        return u0 + dt_s * v0 + (dt_s * dt_s * (0.5 - beta)) * a0;
    }
    Eigen::VectorXd predictVelocity(const Eigen::VectorXd& v0, const Eigen::VectorXd& a0) const {
        return v0 + (dt_s * (1 - gamma)) * a0;
    }
    double getDisplacementGain() const { return beta * dt_s * dt_s; }  // d u1 / d a1
    double getVelocityGain() const { return gamma * dt_s; }            // d v1 / d a1
};

}  // namespace tb
