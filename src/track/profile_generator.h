// A random track irregularity profile drawn from a published spectrum
// (track/track_spectrum.h), for runs on tracks nobody measured: the same
// request and seed give the same profile on every machine, so a scenario's
// track is reproducible from its file alone.
#pragma once

#include "track/profile_samples.h"
#include "track/track_spectrum.h"

#include <cstdint>
#include <optional>

namespace tb {

struct ProfileRequest {
    TrackSpectrum spectrum = TrackSpectrum::GermanLow;
    // The band of wavelengths the profile holds; the spectrum is cut sharply
    // at both ends.
    double min_wavelength_m = 1;
    double max_wavelength_m = 120;
    double start_x_m = 0;
    double length_m = 1000;  // at least max_wavelength_m
    // Between samples; none: min_wavelength_m / 20, so that the shortest
    // wave is drawn smoothly enough to interpolate linearly between samples.
    // At most min_wavelength_m / 4.
    std::optional<double> spacing_m;
    std::uint64_t seed = 0;
};

// The profile of `request`: samples at start_x_m + n * spacing, n = 0 ... up
// to the first x at or past start_x_m + length_m.
//
// Spectral representation by the FFT: on a grid of N samples (N the power of
// two that holds them, period L = N dx), each channel is
//   sum over k of sqrt(2 S(O_k) dO) cos(O_k (x - start_x_m) + phi_k),
//   O_k = k dO, dO = 2 pi / L,
// over the k whose wavelength 2 pi / O_k lies in the band, phi_k independent
// and uniform in [0, 2 pi): its variance over the period is sum S(O_k) dO.
// The vertical profile z_v and the cross-level dz (the height difference
// left - right) are independent; left vertical = z_v + dz/2, right = z_v - dz/2.
// The alignment y_a moves both rails alike (left and right lateral = y_a, the
// gauge unchanged). A kind the spectrum lacks is zero.
//
// Each kind's phases come from its own std::mt19937_64 (a sequence the C++
// standard fixes), seeded from `seed` and the kind through splitmix64, and
// mapped to [0, 1) by the top 53 bits: the phases are the same everywhere,
// and adding a kind changes no other. The values agree across machines to
// rounding (the FFT's twiddles come from the C library's cos and sin).
//
// UnusableSettings, naming the value and what was expected, for a
// request that is not positive and finite where it must be, a band whose
// minimum is not below its maximum, a spacing that does not resolve the
// shortest wavelength (fewer than 4 samples per wave), a length shorter than
// the longest wavelength, a band that holds no frequency of the grid, or more
// than 2^22 samples.
ProfileSamples makeRandomProfile(const ProfileRequest& request);

}  // namespace tb
