// Low-pass filtering and decimation of a sampled record by the discrete Fourier transform
// (Eigen's FFT): every component above the cut-off is removed and none below
// is touched, which is what EN 1990 Annex A2 asks of deck accelerations
// ("frequencies up to 30 Hz"). The record is padded with zeros to twice its
// length so that its end does not wrap onto its start.
#pragma once

#include <Eigen/Core>

namespace tb {

Eigen::VectorXd calcLowPass(const Eigen::VectorXd& record, double sample_rate_hz, double cutoff_hz);

// Every factor-th sample of the record low-passed at 0.8 of the new Nyquist
// frequency, so that nothing above it folds back.
Eigen::VectorXd calcDecimated(const Eigen::VectorXd& record, double sample_rate_hz, int factor);

}  // namespace tb
