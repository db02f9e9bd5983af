#include "solvers/run_settings.h"

#include <cmath>
#include <sstream>

namespace tb {

double calcEndTime(const RunSettings& s, double last_axle_offset_m, double bridge_length_m) {
    const double travel = bridge_length_m - s.placement.front_x0_m + last_axle_offset_m;
    return travel / s.placement.speed_m_s + s.free_vibration_s;
}

WheelPath calcWheelPath(const RunSettings& s, double last_axle_offset_m, double t_end) {
    return {s.placement.front_x0_m - last_axle_offset_m, s.placement.front_x0_m + s.placement.speed_m_s * t_end};
}

void checkIrregularityCoverage(const RunSettings& s, double last_axle_offset_m, double t_end) {
    if (!s.irregularity) return;
    const WheelPath p = calcWheelPath(s, last_axle_offset_m, t_end);
    if (s.irregularity->coversRange(p.from_m, p.to_m)) return;
    std::ostringstream m;
    m << "the irregularity profile covers x = " << s.irregularity->getStart_m() << " to "
      << s.irregularity->getEnd_m() << " m; the wheels run over x = " << p.from_m << " to " << p.to_m << " m";
    throw UnusableSettings(m.str());
}

int calcSampleCount(const RunSettings& s, double t_end) {
    const double n = std::floor(t_end * s.output_rate_hz) + 1;
    if (!(n <= kMaxRunSamples)) {  // NaN too
        std::ostringstream m;
        m << "the run lasts " << t_end << " s (the train's crossing at " << s.placement.speed_m_s
          << " m/s and the free vibration): " << n << " samples at " << s.output_rate_hz
          << " Hz, more than the " << kMaxRunSamples << " a run may record";
        throw UnusableSettings(m.str());
    }
    return static_cast<int>(n);
}

void checkStepCount(double t_end, double step_s, const std::string& key) {
    if (t_end / step_s <= kMaxRunSteps) return;
    std::ostringstream m;
    m << key << " = " << step_s << " s over the run's " << t_end << " s: " << t_end / step_s
      << " steps, more than the " << kMaxRunSteps << " a run may take";
    throw UnusableSettings(m.str());
}

int calcStepsPerSample(double step_s, double output_rate_hz, double longest_default_s) {
    const double interval = 1 / output_rate_hz;
    if (step_s <= 0) return static_cast<int>(std::ceil(interval / longest_default_s * (1 - 1e-9)));
    const double ratio = interval / step_s;
    if (!(ratio <= 1e6)) {
        std::ostringstream m;
        m << "a step of " << step_s << " s is over a million steps per output interval of " << interval << " s";
        throw UnusableSettings(m.str());
    }
    const long n = std::lround(ratio);
    if (n < 1 || std::abs(n * step_s - interval) > 1e-9 * interval) {
        std::ostringstream m;
        m << "a step of " << step_s << " s does not divide the output interval of " << interval
          << " s (1 / output_rate_hz)";
        throw UnusableSettings(m.str());
    }
    return static_cast<int>(n);
}

}  // namespace tb
