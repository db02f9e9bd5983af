// The second time derivative of uniformly sampled signals by central
// differences of fourth order: a component at frequency f comes out with a
// relative error of about (2 pi f dt)^4 / 90 (2e-4 at 30 Hz sampled at
// 500 Hz). The two samples at each end take second-order formulas.
#pragma once

#include <Eigen/Core>

namespace tb {

// Each column a signal, each row a sample, dt apart; at least four rows.
Eigen::MatrixXd calcSecondDerivative(const Eigen::MatrixXd& samples, double dt_s);

}  // namespace tb
