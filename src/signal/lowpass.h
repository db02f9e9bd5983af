// Low-pass filtering of a sampled record by the discrete Fourier transform
// (Eigen's FFT): every component above the cut-off is removed and none below
// is touched, which is what EN 1990 Annex A2 asks of deck accelerations
// ("frequencies up to 30 Hz"). The record is padded with zeros to twice its
// length so that its end does not wrap onto its start.
#pragma once

#include <Eigen/Core>

namespace tb {

Eigen::VectorXd calcLowPass(const Eigen::VectorXd& record, double sample_rate_hz, double cutoff_hz);

}  // namespace tb
