#include "signal/lowpass.h"

#include <unsupported/Eigen/FFT>

#include <complex>
#include <vector>

namespace tb {

Eigen::VectorXd calcLowPass(const Eigen::VectorXd& record, double sample_rate_hz, double cutoff_hz) {
    const int n = record.size();
    if (n == 0) return record;
    int m = 1;
    while (m < 2 * n) m *= 2;
    std::vector<double> padded(m, 0.0);
    for (int i = 0; i < n; ++i) padded[i] = record[i];
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, padded);
    for (int k = 0; k < m; ++k) {
        const double f = sample_rate_hz * std::min(k, m - k) / m;
        if (f > cutoff_hz) spectrum[k] = 0;
    }
    std::vector<double> filtered;
    fft.inv(filtered, spectrum);
    return Eigen::Map<const Eigen::VectorXd>(filtered.data(), n);
}

Eigen::VectorXd calcDecimated(const Eigen::VectorXd& record, double sample_rate_hz, int factor) {
    const Eigen::VectorXd smooth = calcLowPass(record, sample_rate_hz, 0.4 * sample_rate_hz / factor);
    Eigen::VectorXd out((record.size() + factor - 1) / factor);
    for (int k = 0; k < out.size(); ++k) out[k] = smooth[k * factor];
    return out;
}

}  // namespace tb
