#include "bridge/modal_solver.h"

#include "bridge/sparse_ldlt.h"
#include "common/result_error.h"
#include "common/units.h"
#include "io/input_error.h"

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tb {
namespace {

// Up to this many dofs one dense generalized solve (n^3 work, n^2 memory)
// returns every mode at once, which shift-invert windows would not beat.
constexpr int kDenseLimit = 600;
// Lanczos vectors per wanted eigenvalue: Spectra advises ncv >= 2 nev.
constexpr int kKrylovPerWanted = 2;
// Spectra's restart limit (its default) and a convergence tolerance 100x
// tighter than its default 1e-10: windows are spliced between eigenvalues
// that may be close.
constexpr int kLanczosMaxRestarts = 1000;
constexpr double kLanczosTolerance = 1e-12;
// Eigenvalues closer than this (relative) count as repeated: the symmetric
// spans of a viaduct give pairs that agree to rounding. No window is closed,
// and no Sturm count taken, between them.
constexpr double kRepeatedTolerance = 1e-8;
// The dense solve's largest eigenvalue counts as covered despite rounding.
constexpr double kCoverMargin = 1e-6;
// Deflated reruns that look for the copies of repeated eigenvalues a
// single-vector Lanczos run missed; each finds at least one, so needing more
// than a few means the Sturm count and the runs disagree.
constexpr int kMaxDeflationRuns = 5;
// The smallest deflated run: one for a single missing mode converges poorly.
constexpr int kMinDeflationWindow = 6;

// (K - sigma M)^-1 x for Spectra's shift-invert mode, with the modes found
// already projected out (explicit deflation): single-vector Lanczos finds
// one copy of a repeated eigenvalue, the deflated run the others.
class ShiftInvertOp {
public:
    using Scalar = double;
    ShiftInvertOp(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                  const Eigen::MatrixXd& locked)
        : K_(K), M_(M), locked_(locked), M_locked_(M * locked) {}
    Eigen::Index rows() const { return K_.rows(); }
    Eigen::Index cols() const { return K_.cols(); }
    void set_shift(const double& sigma) {
        if (!ldlt_.factorize(K_ - sigma * M_))
            throw ResultError("K - sigma M is singular at sigma = " + std::to_string(sigma));
    }
    void perform_op(const double* x, double* y) const {
        ldlt_.solve(x, y);
        if (locked_.cols() == 0) return;
        Eigen::Map<Eigen::VectorXd> out(y, K_.rows());
        out -= locked_ * (M_locked_.transpose() * out);
    }

private:
    const Eigen::SparseMatrix<double>& K_;
    const Eigen::SparseMatrix<double>& M_;
    const Eigen::MatrixXd& locked_;
    const Eigen::MatrixXd M_locked_;
    SparseLdlt ldlt_;
};

struct Window {
    std::vector<double> lambda;  // ascending
    Eigen::MatrixXd shapes;
};

Window runLanczos(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                  double sigma, int nev, const Eigen::MatrixXd& locked) {
    ShiftInvertOp op(K, M, locked);
    Spectra::SparseSymMatProd<double> bop(M);
    const int n = K.rows();
    const int ncv = std::min(n, kKrylovPerWanted * nev + 1);
    Spectra::SymGEigsShiftSolver<ShiftInvertOp, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>
        eigs(op, bop, nev, ncv, sigma);
    eigs.init();
    try {
        eigs.compute(Spectra::SortRule::LargestMagn, kLanczosMaxRestarts, kLanczosTolerance,
                     Spectra::SortRule::SmallestAlge);
    } catch (const std::runtime_error& e) {  // Spectra's "eigen decomposition failed"
        throw ResultError(std::string("the Lanczos iteration failed at sigma = ") + std::to_string(sigma) + ": " + e.what());
    }
    if (eigs.info() != Spectra::CompInfo::Successful)
        throw ResultError("the Lanczos iteration did not converge at sigma = " +
                                 std::to_string(sigma));
    Window w;
    const Eigen::VectorXd values = eigs.eigenvalues();
    w.lambda.assign(values.data(), values.data() + values.size());
    w.shapes = eigs.eigenvectors();
    for (int j = 0; j < w.shapes.cols(); ++j)
        w.shapes.col(j) /= std::sqrt(w.shapes.col(j).dot(M * w.shapes.col(j)));
    return w;
}

}  // namespace

int countEigenvaluesBelow(const Eigen::SparseMatrix<double>& K,
                          const Eigen::SparseMatrix<double>& M, double lambda) {
    SparseLdlt ldlt;
    if (!ldlt.factorize(K - lambda * M))
        throw ResultError("K - lambda M is singular at an eigenvalue");
    return ldlt.countNegativePivots();
}

namespace {

// Modes found so far, in ascending order once a window is closed.
struct ModeSet {
    std::vector<double> lambda;
    std::vector<Eigen::VectorXd> shapes;
    double covered = 0;  // every eigenvalue below it is in `lambda`
    int windows = 0;     // Lanczos runs made

    void sortAscending() {
        std::vector<int> order(lambda.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
        std::vector<double> sorted_lambda;
        std::vector<Eigen::VectorXd> sorted_shapes;
        for (int i : order) {
            sorted_lambda.push_back(lambda[i]);
            sorted_shapes.push_back(shapes[i]);
        }
        lambda.swap(sorted_lambda);
        shapes.swap(sorted_shapes);
    }
};

// The number of modes the request wants, after refusing what cannot be met.
int checkRequest(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                 const ModeRequest& request, double lambda_max, const std::string& source) {
    const int n = K.rows();
    if (request.count > n)
        throw InputError(source, 0, "asked for " + std::to_string(request.count) +
                                        " modes, but the model has " + std::to_string(n) +
                                        " independent dofs");
    if (request.count <= 0 && !(request.fmax_hz > 0))
        throw InputError(source, 0, "ask for a number of modes or a positive fmax_hz");
    if (n < 3) throw InputError(source, 0, "the model has fewer than 3 independent dofs");
    for (const auto& [A, name] : {std::pair{&K, "stiffness"}, std::pair{&M, "mass"}})
        if (!Eigen::Map<const Eigen::VectorXd>(A->valuePtr(), A->nonZeros()).allFinite())
            throw InputError(source, 0, std::string("the model's ") + name +
                                            " matrix holds a value that is not finite: a section, material or "
                                            "spring far out of range");

    // A supported structure has K positive definite: no negative pivot at 0.
    SparseLdlt check;
    if (!check.factorize(K) || check.countNegativePivots() > 0)
        throw InputError(source, 0, "K is singular or indefinite: some part of the model "
                                    "can move without straining (missing supports or links?)");

    const int wanted = request.count > 0 ? request.count : countEigenvaluesBelow(K, M, lambda_max);
    if (wanted == 0)
        throw InputError(source, 0, "no mode below " + std::to_string(request.fmax_hz) + " Hz");
    if (n > kDenseLimit && wanted > n / 2)
        throw InputError(source, 0, "asked for " + std::to_string(wanted) +
                                        " modes of a model with " + std::to_string(n) +
                                        " dofs: ask for at most half of them");
    return wanted;
}

ModeSet solveDense(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M) {
    const int n = K.rows();
    const Eigen::MatrixXd Kd(K), Md(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Kd, Md);
    ModeSet m;
    for (int i = 0; i < n; ++i) {
        m.lambda.push_back(dense.eigenvalues()[i]);
        m.shapes.push_back(dense.eigenvectors().col(i));
    }
    m.covered = dense.eigenvalues()[n - 1] * (1 + kCoverMargin);
    return m;
}

// One window at shift sigma: its eigenvalues between `covered` and `close`
// join the set, with the copies of repeated ones found by deflated reruns
// until the Sturm count below `close` is met. The window's reach (the largest
// distance of its eigenvalues from sigma) is returned; none if the window
// left a gap below it.
std::optional<double> addWindow(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                                const ModeRequest& request, double sigma, ModeSet& m) {
    const int n = K.rows();
    const Window w = runLanczos(K, M, sigma, std::min(request.window, n / 2), Eigen::MatrixXd(n, 0));
    ++m.windows;
    // The eigenvalues nearest sigma are all of those within `radius` of it.
    const double radius = std::max(sigma - w.lambda.front(), w.lambda.back() - sigma);
    if (sigma - radius > m.covered) return std::nullopt;
    // Close the window between its two highest well-separated eigenvalues;
    // those above are found again by the next one.
    int top = static_cast<int>(w.lambda.size()) - 1;
    while (top > 1 && w.lambda[top] - w.lambda[top - 1] < kRepeatedTolerance * w.lambda[top]) --top;
    const double close = 0.5 * (w.lambda[top] + w.lambda[top - 1]);
    auto accept = [&](const Window& found) {
        for (size_t i = 0; i < found.lambda.size(); ++i)
            if (found.lambda[i] > m.covered && found.lambda[i] < close) {
                m.lambda.push_back(found.lambda[i]);
                m.shapes.push_back(found.shapes.col(i));
            }
    };
    accept(w);
    // Copies of repeated eigenvalues that the run missed: deflate and run again.
    const int expected = countEigenvaluesBelow(K, M, close);
    for (int tries = 0; static_cast<int>(m.lambda.size()) < expected; ++tries) {
        if (tries == kMaxDeflationRuns)
            throw ResultError("modal solver: the Sturm count below " +
                                     std::to_string(std::sqrt(close) / kTwoPi) +
                                     " Hz stays above the modes found");
        Eigen::MatrixXd locked(n, m.shapes.size());
        for (size_t i = 0; i < m.shapes.size(); ++i) locked.col(i) = m.shapes[i];
        const int missing = expected - m.lambda.size();
        accept(runLanczos(K, M, sigma, std::min(std::max(kKrylovPerWanted * missing, kMinDeflationWindow), n / 2),
                          locked));
        ++m.windows;
    }
    if (static_cast<int>(m.lambda.size()) != expected)
        throw ResultError("modal solver: more modes found below " +
                                 std::to_string(std::sqrt(close) / kTwoPi) + " Hz than the Sturm count");
    m.sortAscending();
    m.covered = close;
    return radius;
}

// Windows of shifts from 0 up, until the wanted modes (or every mode up to
// lambda_max) are covered.
ModeSet solveWindows(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                     const ModeRequest& request, int wanted, double lambda_max) {
    ModeSet m;
    double sigma = 0;
    while (static_cast<int>(m.lambda.size()) < wanted || (request.count == 0 && m.covered < lambda_max)) {
        const std::optional<double> radius = addWindow(K, M, request, sigma, m);
        // A gap below the window: step back towards what is covered.
        sigma = radius ? m.covered + 0.5 * *radius : 0.5 * (sigma + m.covered);
    }
    return m;
}

}  // namespace

ModalSolution solveModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                         const ModeRequest& request, const std::string& source) {
    const int n = K.rows();
    const double lambda_max = std::pow(kTwoPi * request.fmax_hz, 2);
    const int wanted = checkRequest(K, M, request, lambda_max, source);
    ModeSet m;
    try {
        m = n <= kDenseLimit ? solveDense(K, M) : solveWindows(K, M, request, wanted, lambda_max);
    } catch (const ResultError& e) {
        throw ResultError(source + ": the modal solver failed (" + e.what() +
                          "): are the model's stiffnesses and masses within a few orders of magnitude of each other?");
    }
    const std::vector<double>& lambda = m.lambda;

    ModalSolution sol;
    sol.windows = m.windows;
    const int keep = request.count > 0
                         ? request.count
                         : static_cast<int>(std::count_if(lambda.begin(), lambda.end(),
                                                          [&](double l) { return l <= lambda_max; }));
    // Proof that none was missed: the inertia of K - top M counts them all. The
    // count is taken between two distinct eigenvalues at or above the last one kept.
    double top = m.covered;
    int expected = lambda.size();
    if (request.count == 0) {
        top = lambda_max;
        expected = keep;
    } else {
        for (int j = keep; j < static_cast<int>(lambda.size()); ++j)
            if (lambda[j] - lambda[j - 1] > kRepeatedTolerance * lambda[j]) {
                top = 0.5 * (lambda[j - 1] + lambda[j]);
                expected = j;
                break;
            }
    }
    sol.sturm_count = countEigenvaluesBelow(K, M, top);
    if (sol.sturm_count != expected)
        throw ResultError(source + ": the modal solver found " + std::to_string(expected) + " modes below " +
                          std::to_string(std::sqrt(top) / kTwoPi) + " Hz, the Sturm count says " +
                          std::to_string(sol.sturm_count) +
                          ": are the model's stiffnesses and masses within a few orders of magnitude of each other?");
    sol.omega2.resize(keep);
    sol.shapes.resize(n, keep);
    for (int i = 0; i < keep; ++i) {
        sol.omega2[i] = m.lambda[i];
        sol.shapes.col(i) = m.shapes[i];
    }
    if (!sol.omega2.allFinite() || !sol.shapes.allFinite())
        throw ResultError(source + ": the modal solver's frequencies or shapes are not finite: are the model's "
                                   "stiffnesses and masses within a few orders of magnitude of each other?");
    return sol;
}

}  // namespace tb
