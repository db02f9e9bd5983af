#include "scenario/scenario_track.h"

#include "common/units.h"
#include "io/input_error.h"
#include "scenario/scenario.h"
#include "track/profile_generator.h"

#include <algorithm>
#include <sstream>

namespace tb {
namespace {

constexpr double kMeasuredFadeIn_m = 20;

// The stretch of track every run up to max_speed_m_s rolls over: from the
// last axle's start to the leading axle's position at the end of the free
// vibration (run_settings.h calcWheelPath at that speed).
WheelPath calcWheelPathUpTo(const Scenario& s, const Train& train, const ModalBridge& bridge, double max_speed_m_s) {
    const double last_axle = train.calcLastAxleOffset();
    RunSettings fastest = s.run;
    fastest.placement.speed_m_s = max_speed_m_s;
    return calcWheelPath(fastest, last_axle, calcEndTime(fastest, last_axle, bridge.length_m));
}

}  // namespace

double IrregularitySettings::getFadeIn_m() const {
    if (fade_in_m > 0) return fade_in_m;
    return spectrum ? max_wavelength_m : kMeasuredFadeIn_m;
}

std::string describeIrregularity(const IrregularitySettings& s) {
    if (!s.isOn()) return "smooth rails";
    if (!s.spectrum) return "the measured profile " + s.profile_file;
    std::ostringstream d;
    d << getNameIn(kTrackSpectrumNames, *s.spectrum) << " random profile, wavelengths " << s.min_wavelength_m
      << " to " << s.max_wavelength_m << " m, seed " << s.seed;
    std::string missing;
    for (const NamedValue<IrregularityKind>& k : kIrregularityKindNames)
        if (!hasIrregularityKind(*s.spectrum, k.value)) missing += (missing.empty() ? "" : " or ") + std::string(k.name);
    if (!missing.empty()) d << " (no " << missing << ": their constants could not be verified)";
    return d.str();
}

double calcDefaultApproach_m(const IrregularitySettings& s, double speed_m_s) {
    return s.getFadeIn_m() + kSettling_s * speed_m_s;
}

std::shared_ptr<const IrregularityProfile> makeScenarioIrregularity(const Scenario& s, const Train& train,
                                                                    const ModalBridge& bridge,
                                                                    double max_speed_m_s) {
    const IrregularitySettings& g = s.irregularity;
    if (!g.isOn()) return nullptr;
    const WheelPath path = calcWheelPathUpTo(s, train, bridge, max_speed_m_s);
    ProfileSamples samples;
    if (g.spectrum) {
        const double highest_hz = max_speed_m_s / g.min_wavelength_m, nyquist_hz = s.run.output_rate_hz / 2;
        if (highest_hz >= nyquist_hz) {
            std::ostringstream m;
            m << "[irregularity] band_m: the shortest wavelength, " << g.min_wavelength_m << " m, passes at "
              << highest_hz << " Hz at " << msToKmh(max_speed_m_s) << " km/h; [output] rate_hz = "
              << s.run.output_rate_hz << " resolves up to " << nyquist_hz
              << " Hz (raise rate_hz or the band's shortest wavelength)";
            const int line = s.findLine("irregularity.band_m");
            throw InputError(s.file, line > 0 ? line : s.findLine("irregularity"), m.str());
        }
        ProfileRequest request;
        request.spectrum = *g.spectrum;
        request.min_wavelength_m = g.min_wavelength_m;
        request.max_wavelength_m = g.max_wavelength_m;
        request.seed = g.seed;
        // A shortest wavelength beyond each end, so that the spline's natural
        // ends (zero curvature) lie outside the wheels' path.
        const double margin = g.min_wavelength_m;
        request.start_x_m = path.from_m - margin;
        request.length_m = std::max(path.to_m - path.from_m + 2 * margin, g.max_wavelength_m);
        try {
            samples = makeRandomProfile(request);
        } catch (const UnusableSettings& e) {
            throw InputError(s.file, s.findLine("irregularity"), std::string("[irregularity]: ") + e.what());
        }
    } else {
        samples = readProfileCsv(g.profile_file);
        const double start = samples.x_m.front(), end = samples.x_m.back();
        if (start > path.from_m || end < path.to_m) {
            std::ostringstream m;
            m << "[irregularity] profile: " << g.profile_file << " covers x = " << start << " to " << end
              << " m; the wheels run over x = " << path.from_m << " to " << path.to_m
              << " m (x from the bridge's first abutment, the train starting at x = " << s.run.placement.front_x0_m
              << " m)";
            throw InputError(s.file, s.findLine("irregularity.profile"), m.str());
        }
    }
    fadeInProfile(samples, s.run.placement.front_x0_m, g.getFadeIn_m());
    return std::make_shared<const IrregularityProfile>(std::move(samples));
}

}  // namespace tb
