// Reference-based covariance-driven stochastic subspace identification
// (Peeters & De Roeck, 1999), the method of the study's Section 2.3: output
// correlations against the reference channels, their block Toeplitz
// matrix, one SVD, and from it the system matrices of every model order.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace tb {

struct SsiOptions {
    int block_rows = 0;       // i: Toeplitz block rows (0: chosen from the orders)
    int min_order = 2, max_order = 80, order_step = 2;
};

struct Pole {
    int order;
    double frequency_hz, damping_ratio;
    Eigen::VectorXcd shape;  // at every channel, largest component real and 1
    double mpc;              // modal phase collinearity, 1 for a real (normal) mode
};

struct SsiResult {
    std::vector<std::vector<Pole>> poles;  // per order, physical-looking poles (Im > 0)
    Eigen::VectorXd singular_values;
};

// records: channels x samples, sampled at fs_hz; refs: indices of the
// reference channels. Throws std::out_of_range for a reference index that is
// no channel, UnusableSettings for no reference, for block rows too few
// to hold the largest order (channels x block rows and references x block
// rows must reach it) and for records too short for the block rows.
SsiResult identifySsiCov(const Eigen::MatrixXd& records, double fs_hz,
                         const std::vector<int>& refs, const SsiOptions& options);

// Modal assurance criterion |a^H b|^2 / ((a^H a)(b^H b)).
double calcMac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

}  // namespace tb
