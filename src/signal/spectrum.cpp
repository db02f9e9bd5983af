#include "signal/spectrum.h"

#include <unsupported/Eigen/FFT>

#include <complex>
#include <stdexcept>
#include <vector>

namespace tb {

AmplitudeSpectrum calcAmplitudeSpectrum(const Eigen::VectorXd& record, double sample_rate_hz) {
    const int n = record.size();
    if (n == 0) throw std::invalid_argument("the amplitude spectrum of an empty record");
    std::vector<double> x(record.data(), record.data() + n);
    std::vector<std::complex<double>> X;
    Eigen::FFT<double> fft;
    fft.fwd(X, x);
    const int bins = n / 2 + 1;
    AmplitudeSpectrum s;
    s.frequency_hz.resize(bins);
    s.amplitude.resize(bins);
    for (int k = 0; k < bins; ++k) {
        s.frequency_hz[k] = k * sample_rate_hz / n;
        // One-sided: the negative frequencies' half folded in, except at 0 and Nyquist.
        const bool single = k == 0 || 2 * k == n;
        s.amplitude[k] = (single ? 1.0 : 2.0) * std::abs(X[k]) / n;
    }
    return s;
}

}  // namespace tb
