#include "oma/ssi_cov.h"

#include "common/units.h"
#include "common/unusable_settings.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>

namespace tb {
namespace {

// Modal phase collinearity: how nearly the components of a complex shape lie
// on one line in the complex plane, ((l1 - l2) / (l1 + l2))^2 with l1, l2
// the eigenvalues of the covariance of [Re; Im]: 1 for a real mode.
double calcMpc(const Eigen::VectorXcd& phi) {
    const double sxx = phi.real().squaredNorm(), syy = phi.imag().squaredNorm();
    const double sxy = phi.real().dot(phi.imag());
    const double mean = (sxx + syy) / 2, spread = std::hypot((sxx - syy) / 2, sxy);
    const double l1 = mean + spread, l2 = mean - spread;
    return std::pow((l1 - l2) / (l1 + l2), 2);
}

}  // namespace

double calcMac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    if (a.size() != b.size())
        throw std::invalid_argument("calcMac: shapes of " + std::to_string(a.size()) + " and " +
                                    std::to_string(b.size()) + " channels");
    return std::norm(a.dot(b)) / (a.squaredNorm() * b.squaredNorm());
}

SsiResult identifySsiCov(const Eigen::MatrixXd& Y, double fs, const std::vector<int>& refs,
                         const SsiOptions& options) {
    const int l = Y.rows(), N = Y.cols(), r = refs.size();
    if (r == 0) throw UnusableSettings("no reference channel");
    for (int k : refs)
        if (k < 0 || k >= l)
            throw std::out_of_range("reference channel " + std::to_string(k) + " of " + std::to_string(l));
    // The observability matrix (l i rows) must hold the largest order.
    const int i = options.block_rows > 0 ? options.block_rows
                                         : std::max(2, (options.max_order + r - 1) / r);
    // ... and the Toeplitz matrix (l i x r i) as many singular values.
    if (l * i < options.max_order || r * i < options.max_order)
        throw UnusableSettings(std::to_string(i) + " block rows x " + std::to_string(r) +
                                    " reference channels (of " + std::to_string(l) + ") below the largest model order " +
                                    std::to_string(options.max_order));
    if (N < 2 * i + 10 * l)
        throw UnusableSettings("too few samples for " + std::to_string(i) + " block rows");

    Eigen::MatrixXd Yref(r, N);
    for (int k = 0; k < r; ++k) Yref.row(k) = Y.row(refs[k]);
    // R_k = E[y_{t+k} y_ref,t'], k = 1 .. 2i - 1.
    std::vector<Eigen::MatrixXd> R(2 * i);
    for (int k = 1; k < 2 * i; ++k)
        R[k] = Y.rightCols(N - k) * Yref.leftCols(N - k).transpose() / (N - k);
    // T = [R_i R_{i-1} ... R_1; R_{i+1} ... R_2; ...; R_{2i-1} ... R_i].
    Eigen::MatrixXd T(l * i, r * i);
    for (int p = 0; p < i; ++p)
        for (int q = 0; q < i; ++q) T.block(l * p, r * q, l, r) = R[i + p - q];
    Eigen::BDCSVD<Eigen::MatrixXd> svd(T, Eigen::ComputeThinU | Eigen::ComputeThinV);

    SsiResult result;
    result.singular_values = svd.singularValues();
    for (int n = options.min_order; n <= options.max_order; n += options.order_step) {
        const Eigen::VectorXd s = svd.singularValues().head(n).cwiseSqrt();
        const Eigen::MatrixXd O = svd.matrixU().leftCols(n) * s.asDiagonal();
        // O_down = O_up A: the shift structure of the observability matrix.
        const Eigen::MatrixXd A = O.topRows(l * (i - 1)).completeOrthogonalDecomposition().solve(
            O.bottomRows(l * (i - 1)));
        const Eigen::MatrixXd C = O.topRows(l);
        Eigen::EigenSolver<Eigen::MatrixXd> eig(A);
        std::vector<Pole> poles;
        for (int k = 0; k < n; ++k) {
            const std::complex<double> mu = eig.eigenvalues()[k];
            if (mu.imag() <= 0) continue;  // one of each conjugate pair; no real poles
            const std::complex<double> lambda = std::log(mu) * fs;
            Pole p;
            p.order = n;
            p.frequency_hz = std::abs(lambda) / kTwoPi;
            p.damping_ratio = -lambda.real() / std::abs(lambda);
            p.shape = C * eig.eigenvectors().col(k);
            int lead;
            p.shape.cwiseAbs().maxCoeff(&lead);
            p.shape /= p.shape[lead];
            p.mpc = calcMpc(p.shape);
            poles.push_back(p);
        }
        result.poles.push_back(poles);
    }
    return result;
}

}  // namespace tb
