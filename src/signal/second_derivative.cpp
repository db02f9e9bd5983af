#include "signal/second_derivative.h"

#include <stdexcept>
#include <string>

namespace tb {

Eigen::MatrixXd calcSecondDerivative(const Eigen::MatrixXd& y, double dt) {
    const Eigen::Index n = y.rows();
    if (n < 4 || !(dt > 0))
        throw std::invalid_argument("calcSecondDerivative: " + std::to_string(n) + " samples " +
                                    std::to_string(dt) + " s apart (needs four or more, dt > 0)");
    const double h2 = dt * dt;
    Eigen::MatrixXd a(n, y.cols());
    // One-sided at the ends, then the three-point stencil next to them.
    a.row(0) = (2 * y.row(0) - 5 * y.row(1) + 4 * y.row(2) - y.row(3)) / h2;
    a.row(n - 1) = (2 * y.row(n - 1) - 5 * y.row(n - 2) + 4 * y.row(n - 3) - y.row(n - 4)) / h2;
    a.row(1) = (y.row(0) - 2 * y.row(1) + y.row(2)) / h2;
    a.row(n - 2) = (y.row(n - 3) - 2 * y.row(n - 2) + y.row(n - 1)) / h2;
    for (Eigen::Index k = 2; k + 2 < n; ++k)
        a.row(k) = (-y.row(k - 2) + 16 * y.row(k - 1) - 30 * y.row(k) + 16 * y.row(k + 1) - y.row(k + 2)) / (12 * h2);
    return a;
}

}  // namespace tb
