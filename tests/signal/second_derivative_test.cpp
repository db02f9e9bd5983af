// Fourth-order central differences against closed-form derivatives.
#include "signal/second_derivative.h"

#include "common/units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tb {
namespace {

TEST(SecondDerivative, IsExactForCubicsAtEverySampleIncludingTheEnds) {
    const double dt = 0.01;
    const int n = 12;
    Eigen::MatrixXd y(n, 2);
    for (int k = 0; k < n; ++k) {
        const double t = k * dt;
        y(k, 0) = 1 + 2 * t - 3 * t * t + 4 * t * t * t;
        y(k, 1) = -5 * t * t;
    }
    const Eigen::MatrixXd a = calcSecondDerivative(y, dt);
    for (int k = 0; k < n; ++k) {
        EXPECT_NEAR(a(k, 0), -6 + 24 * k * dt, 1e-8) << "sample " << k;
        EXPECT_NEAR(a(k, 1), -10, 1e-8) << "sample " << k;
    }
}

TEST(SecondDerivative, ThirtyHertzSampledAt500HzIsWithinTheFourthOrderError) {
    // The interior stencil's relative error is (omega dt)^4 / 90 to leading order.
    const double f = 30, dt = 1.0 / 500, omega = kTwoPi * f;
    const int n = 400;
    Eigen::MatrixXd y(n, 1);
    for (int k = 0; k < n; ++k) y(k, 0) = std::sin(omega * k * dt + 0.3);
    const Eigen::MatrixXd a = calcSecondDerivative(y, dt);
    const double bound = std::pow(omega * dt, 4) / 90;
    double worst = 0;
    for (int k = 2; k + 2 < n; ++k) worst = std::max(worst, std::abs(a(k, 0) + omega * omega * y(k, 0)) / (omega * omega));
    RecordProperty("worst_relative_error", std::to_string(worst));
    EXPECT_LT(worst, 1.05 * bound);
    EXPECT_GT(worst, 0.5 * bound);  // the stencil is the fourth-order one, not better by luck
}

TEST(SecondDerivative, RefusesTooFewSamples) {
    EXPECT_THROW(calcSecondDerivative(Eigen::MatrixXd::Zero(3, 1), 0.1), std::invalid_argument);
    EXPECT_THROW(calcSecondDerivative(Eigen::MatrixXd::Zero(8, 1), 0), std::invalid_argument);
}

}  // namespace
}  // namespace tb
