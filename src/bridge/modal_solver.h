// Modes of K phi = w^2 M phi by shift-invert Lanczos (Spectra) on CHOLMOD
// LDL' factors, in windows of shifts, each window checked against the
// Sturm count so that no mode in the requested range is missed.
#pragma once

#include "common/units.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace tb {

// The largest request any input may make: more modes than any model here
// has, and frequencies beyond any structural mode's (modal files are held to
// the same).
inline constexpr int kMaxModeCount = 100000;
inline constexpr double kMaxModeFrequency_hz = 1e5;
// What the commands solve a model for when the input asks for no number of modes.
inline constexpr int kDefaultModeCount = 300;

struct ModeRequest {
    int count = 0;        // the first `count` modes, or
    double fmax_hz = 0;   // every mode up to fmax_hz (when count == 0)
    int window = 60;      // modes per Lanczos run
};

struct ModalSolution {
    Eigen::VectorXd omega2;   // ascending, (rad/s)^2
    Eigen::MatrixXd shapes;   // M-orthonormal columns
    int windows = 0;          // shifts used
    int sturm_count = 0;      // eigenvalues below the top of the range, by LDL' inertia

    Eigen::VectorXd calcFrequencies_hz() const { return omega2.cwiseSqrt() / kTwoPi; }
};

// Throws InputError(source, ...) for a request that cannot be met: more
// modes than dofs, no mode requested, or a K with a zero-frequency motion.
ModalSolution solveModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                         const ModeRequest& request, const std::string& source);

// Number of eigenvalues of (K, M) below lambda.
int countEigenvaluesBelow(const Eigen::SparseMatrix<double>& K,
                          const Eigen::SparseMatrix<double>& M, double lambda);

}  // namespace tb
