// The passengers' comfort as JSON (docs/comfort.md; field names are read by
// other tools, keep them): one channel's indices (signal/comfort_indices.h),
// what `trainbridge comfort` writes per channel; and a run's, per vehicle at
// its floor points (vehicle/floor_points.h) with the worst vehicle, in
// summary.json.
#pragma once

#include "signal/comfort_indices.h"
#include "solvers/results.h"

#include <nlohmann/json.hpp>

namespace tb {

// {"axis", "max_abs_mps2", "rms_mps2", "weighting", "weighted_rms_mps2",
// "cc_max" (or "cc_reason"), "sperling_wz" (vertical, lateral),
// "en1990_comfort_level" (vertical)}.
nlohmann::json describeChannelComfort(const ChannelComfort& c);

// {"floor_points": {NAME: {"vertical": channel, "lateral": channel}},
// "n_mv" (at the floor centre: a list, one per 5 min, or null and
// "n_mv_reason"), "peak_floor_vertical_acceleration_mps2",
// "en1990_comfort_level"}. The vertical weighting: Wb, or ISO 2631-4's.
nlohmann::json summariseVehicleComfort(const Results& r, int vehicle,
                                       ComfortWeighting vertical = ComfortWeighting::Wb);

// {"worst_vehicle": {"index", "type", "peak_floor_vertical_acceleration_mps2",
// "en1990_comfort_level"}}, the worst by EN 1990's criterion (the peak
// vertical floor acceleration), from the vehicles' summaries; null for a run
// without vehicles.
nlohmann::json summariseTrainComfort(const Results& r, const nlohmann::json& vehicles);

// What `comfort` reports on acceleration records (data: channels x
// samples at fs): {"records": source, "fs_hz", "duration_s", "channels":
// {NAME: describeChannelComfort}, "points": {POINT: {"axes",
// "missing_axes", "n_mv" (or null and "n_mv_reason")}}}. A channel is told
// by its name's end, POINT_AXIS_mps2 or POINT_AXIS_acceleration_mps2 with
// AXIS vertical, lateral or longitudinal; other channels are left out.
// InputError naming `source` for records without such a channel or sampled
// below 10 Hz.
struct RecordsComfort {
    nlohmann::json summary;
    std::vector<int> channels;  // the acceleration channels' rows, in the records' order
};
RecordsComfort summariseRecordsComfort(const std::vector<std::string>& names, const Eigen::MatrixXd& data, double fs,
                                       ComfortWeighting vertical, const std::string& source);

}  // namespace tb
