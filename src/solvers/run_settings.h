// How a run is made, for every solver: where the train starts and how fast
// it goes, the contact, each solver's own settings, how long the free
// vibration is recorded and how often the outputs are sampled.
#pragma once

#include "common/named_enum.h"
#include "common/result_error.h"
#include "common/unusable_settings.h"
#include "coupling/coupling_settings.h"
#include "track/irregularity_profile.h"

#include <memory>

#include <stdexcept>
#include <string>

namespace tb {

// The monolithic solver's Simbody integrator. The defaults suit perfect
// contact: with the stiffest motion the bridge's highest mode, RK3 steps at
// the samples' 2 ms within 0.4% of a converged run. A contact spring's
// wheelset hop (~200 Hz) wants rk-merson (docs/coupling.md).
enum class IntegratorMethod { RkMerson, Rk3, RkFeldberg, Verlet };
inline constexpr NameTable<IntegratorMethod, 4> kIntegratorNames{
    {{IntegratorMethod::RkMerson, "rk-merson"}, {IntegratorMethod::Rk3, "rk3"},
     {IntegratorMethod::RkFeldberg, "rk-feldberg"}, {IntegratorMethod::Verlet, "verlet"}}};

struct IntegratorSettings {
    IntegratorMethod method = IntegratorMethod::Rk3;
    double accuracy = 1e-3;
    double max_step_s = 2e-3;
    double fixed_step_s = 0;           // > 0: no error control, this step
    // The bridge's modes above this frequency are kept quasi-statically
    // (coupling/quasi_static_modes.h); 0: the default rule there.
    double quasi_static_above_hz = 0;
};

// The study's staggered scheme (Section 4.3): Newmark-beta (beta = 1/4,
// gamma = 1/2) on each subsystem, alternated within a step until the
// accelerations change by less than `tolerance` (relative).
struct StaggeredSettings {
    double step_s = 0;  // 0: the longest step up to 1 ms that divides the output interval
    double tolerance = 1e-3;
    int max_iterations = 50;
};

// The moving-load model's step: the axle loads are sampled at this step and
// the modal equations integrated exactly for loads linear between samples.
// 0: the output interval.
struct MovingLoadSettings {
    double step_s = 0;
};

struct RunSettings {
    TrainPlacement placement;
    // The track's irregularity under every wheel, the same profile for every
    // solver that has wheels; null: smooth rails. It must cover the wheels'
    // path (checkIrregularityCoverage) and be zero where they stand at t = 0.
    std::shared_ptr<const IrregularityProfile> irregularity;
    ContactSettings contact;            // monolithic only: the staggered scheme keeps the wheels on the rail
    IntegratorSettings integrator;
    StaggeredSettings staggered;
    MovingLoadSettings moving_load;
    double free_vibration_s = 2.0;     // after the last axle leaves the bridge
    double output_rate_hz = 500;
};

// A run that blew up: when, and which state first went bad.
class SimulationDiverged : public ResultError {
public:
    using ResultError::ResultError;
};

// The largest run trainbridge takes. Beyond them a slip in an input (a speed
// of 1e-300 km/h, a step of 1e-300 s, a bridge 1e308 m long) would size
// arrays past any memory or run for years; UnusableSettings names the limit.
inline constexpr double kMaxSpeed_kmh = 1000;      // above any railway's (the record is 575 km/h)
inline constexpr double kMaxRunSamples = 1e7;      // 5.6 hours at 500 Hz
inline constexpr double kMaxRunSteps = 1e8;        // steps of a fixed or a longest step over the run
inline constexpr double kMaxHistoryValues = 5e8;   // 4 GB of sampled histories

// The time the run ends: the last axle off the bridge plus the free vibration.
double calcEndTime(const RunSettings& s, double last_axle_offset_m, double bridge_length_m);

// The stretch of track the wheels run over up to t_end: from where the last
// axle stands at t = 0 to where the leading axle arrives.
struct WheelPath {
    double from_m = 0, to_m = 0;
};
WheelPath calcWheelPath(const RunSettings& s, double last_axle_offset_m, double t_end);

// UnusableSettings when the irregularity profile does not cover the wheels' path.
void checkIrregularityCoverage(const RunSettings& s, double last_axle_offset_m, double t_end);

// The number of output samples, from t = 0 to the end time; UnusableSettings
// above kMaxRunSamples.
int calcSampleCount(const RunSettings& s, double t_end);

// UnusableSettings when steps of step_s (a fixed step, or the longest an
// error control may take) would number more than kMaxRunSteps up to t_end.
void checkStepCount(double t_end, double step_s, const std::string& key);

// Fixed steps per output interval; UnusableSettings unless the step
// divides the interval (to 1e-9 of it) at most a million times. step_s = 0: as few as keep the step
// at or below longest_default_s.
int calcStepsPerSample(double step_s, double output_rate_hz, double longest_default_s);

}  // namespace tb
