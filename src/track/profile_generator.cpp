// The random profile: request checks, the per-kind random phases and the
// spectral synthesis by the inverse FFT (Eigen's, as signal/lowpass.cpp).
#include "track/profile_generator.h"

#include "common/format_number.h"
#include "common/units.h"
#include "common/unusable_settings.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tb {
namespace {

constexpr int kMaxSamples = 1 << 22;
// The default spacing and the coarsest one, as fractions of the shortest wavelength.
constexpr double kDefaultSamplesPerWave = 20;
constexpr double kMinSamplesPerWave = 4;

void requirePositive(double v, const char* what) {
    if (!std::isfinite(v) || v <= 0)
        throw UnusableSettings(std::string("track profile: ") + what + " " + formatNumber(v) +
                                    ", expected a positive number");
}

std::uint64_t calcSplitMix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// Our own map of the 64 bits to [0, 1): std::uniform_real_distribution's is
// implementation-defined, so it would give other phases on another library.
double getUnitUniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

// One kind's profile on the whole grid: the two-sided spectrum X_k =
// (N / 2) a_k e^{i phi_k}, X_{N-k} its conjugate, which Eigen's inverse FFT
// (scaled by 1/N) turns into sum a_k cos(2 pi k n / N + phi_k).
std::vector<double> makeChannel(TrackSpectrum spectrum, IrregularityKind kind, std::uint64_t seed, int n_grid,
                                double spacing_m, int k_first, int k_last) {
    std::mt19937_64 engine(calcSplitMix64(calcSplitMix64(seed) + static_cast<std::uint64_t>(kind)));
    const double d_omega = kTwoPi / (n_grid * spacing_m);
    std::vector<std::complex<double>> spectrum_k(n_grid, 0.0);
    // A phase for every k from 1, in band or not: the phase of a frequency
    // does not depend on where the band starts.
    for (int k = 1; k <= k_last; ++k) {
        const double phase = kTwoPi * getUnitUniform(engine);
        if (k < k_first) continue;
        const double amplitude_m = std::sqrt(2 * calcIrregularityPsd(spectrum, kind, k * d_omega) * d_omega);
        spectrum_k[k] = std::polar(0.5 * n_grid * amplitude_m, phase);
        spectrum_k[n_grid - k] = std::conj(spectrum_k[k]);
    }
    std::vector<double> values;
    Eigen::FFT<double> fft;
    fft.inv(values, spectrum_k);
    return values;
}

}  // namespace

ProfileSamples makeRandomProfile(const ProfileRequest& r) {
    requirePositive(r.min_wavelength_m, "minimum wavelength (m)");
    requirePositive(r.max_wavelength_m, "maximum wavelength (m)");
    requirePositive(r.length_m, "length (m)");
    if (!std::isfinite(r.start_x_m))
        throw UnusableSettings("track profile: start x " + formatNumber(r.start_x_m) + " m, expected a number");
    if (r.min_wavelength_m >= r.max_wavelength_m)
        throw UnusableSettings("track profile: minimum wavelength " + formatNumber(r.min_wavelength_m) +
                                    " m, expected less than the maximum wavelength " +
                                    formatNumber(r.max_wavelength_m) + " m");
    if (r.length_m < r.max_wavelength_m)
        throw UnusableSettings("track profile: length " + formatNumber(r.length_m) +
                                    " m, expected at least the maximum wavelength " +
                                    formatNumber(r.max_wavelength_m) + " m");
    const double spacing_m = r.spacing_m ? *r.spacing_m : r.min_wavelength_m / kDefaultSamplesPerWave;
    requirePositive(spacing_m, "sample spacing (m)");
    if (spacing_m > r.min_wavelength_m / kMinSamplesPerWave)
        throw UnusableSettings("track profile: sample spacing " + formatNumber(spacing_m) +
                                    " m, expected at most a quarter of the minimum wavelength (" +
                                    formatNumber(r.min_wavelength_m / kMinSamplesPerWave) + " m)");
    // Up to the first sample at or past the end; the tolerance keeps a length
    // that is a whole number of spacings from getting one sample more.
    const double intervals = std::ceil(r.length_m / spacing_m * (1 - 1e-12));
    if (intervals + 1 > kMaxSamples)
        throw UnusableSettings("track profile: " + formatNumber(intervals + 1) +
                                    " samples (length / spacing), expected at most " + std::to_string(kMaxSamples));
    const int n_samples = static_cast<int>(intervals) + 1;
    int n_grid = 1;
    while (n_grid < n_samples) n_grid *= 2;

    // Wavelength N dx / k inside [min, max].
    const double period_m = n_grid * spacing_m;
    const int k_first = static_cast<int>(std::ceil(period_m / r.max_wavelength_m));
    const int k_last = static_cast<int>(std::floor(period_m / r.min_wavelength_m));
    if (k_first > k_last)
        throw UnusableSettings("track profile: the band " + formatNumber(r.min_wavelength_m) + " - " +
                                    formatNumber(r.max_wavelength_m) + " m holds no wavelength L / k of the grid's period L = " +
                                    formatNumber(period_m) + " m, expected a wider band or a longer profile");

    std::vector<double> kinds[kIrregularityKindCount];
    for (int i = 0; i < kIrregularityKindCount; ++i) {
        const auto kind = static_cast<IrregularityKind>(i);
        kinds[i] = hasIrregularityKind(r.spectrum, kind)
                       ? makeChannel(r.spectrum, kind, r.seed, n_grid, spacing_m, k_first, k_last)
                       : std::vector<double>(n_grid, 0.0);
    }
    const std::vector<double>& vertical = kinds[static_cast<int>(IrregularityKind::Vertical)];
    const std::vector<double>& alignment = kinds[static_cast<int>(IrregularityKind::Alignment)];
    const std::vector<double>& cross_level = kinds[static_cast<int>(IrregularityKind::CrossLevel)];

    ProfileSamples p;
    p.x_m.resize(n_samples);
    for (std::vector<double>& v : p.values_m) v.resize(n_samples);
    for (int n = 0; n < n_samples; ++n) {
        p.x_m[n] = r.start_x_m + n * spacing_m;
        p.values_m[static_cast<int>(RailChannel::LeftVertical)][n] = vertical[n] + 0.5 * cross_level[n];
        p.values_m[static_cast<int>(RailChannel::RightVertical)][n] = vertical[n] - 0.5 * cross_level[n];
        p.values_m[static_cast<int>(RailChannel::LeftLateral)][n] = alignment[n];
        p.values_m[static_cast<int>(RailChannel::RightLateral)][n] = alignment[n];
    }
    return p;
}

}  // namespace tb
