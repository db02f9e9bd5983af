// Low-pass filtering and decimation of a sampled record by the discrete Fourier transform
// (Eigen's FFT): every component above the cut-off is removed and none below
// is touched, which is what EN 1990 Annex A2 asks of deck accelerations
// ("frequencies up to 30 Hz"). The record is padded with zeros to twice its
// length so that its end does not wrap onto its start.
#pragma once

#include <Eigen/Core>

namespace tb {

// With taper_from_hz < cutoff_hz the gain falls from 1 to 0 between them as
// a raised cosine instead of at once (no ringing at the cut-off).
Eigen::VectorXd calcLowPass(const Eigen::VectorXd& record, double sample_rate_hz, double cutoff_hz,
                            double taper_from_hz = -1);

// Every factor-th sample of the record low-passed (tapered from 0.6 to 0.8 of
// the new Nyquist frequency), so that nothing above it folds back.
Eigen::VectorXd calcDecimated(const Eigen::VectorXd& record, double sample_rate_hz, int factor);

}  // namespace tb
