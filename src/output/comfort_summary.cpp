#include "output/comfort_summary.h"

#include "common/format_number.h"
#include "io/input_error.h"

#include <array>
#include <map>
#include <optional>

namespace tb {
namespace {

struct Channel {
    std::string name, point;  // point: the name without its axis suffix
    ComfortAxis axis;
    int row;  // in the records
};

// A column named POINT_AXIS_mps2 or POINT_AXIS_acceleration_mps2; none for another name.
std::optional<Channel> findChannel(const std::string& name, int row) {
    for (const NamedValue<ComfortAxis>& a : kComfortAxisNames)
        for (const char* unit : {"_mps2", "_acceleration_mps2"}) {
            const std::string suffix = std::string("_") + a.name + unit;
            if (name.size() > suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                return Channel{name, name.substr(0, name.size() - suffix.size()), a.value, row};
        }
    return std::nullopt;
}

std::vector<Channel> findChannels(const std::vector<std::string>& names, const std::string& path) {
    std::vector<Channel> channels;
    for (size_t i = 0; i < names.size(); ++i)
        if (const std::optional<Channel> c = findChannel(names[i], i)) channels.push_back(*c);
    if (channels.empty())
        throw InputError(path, 0, "no acceleration channel: expected column names ending in "
                                  "_vertical_mps2, _lateral_mps2 or _longitudinal_mps2");
    return channels;
}

// N_MV of each point from its channels; axes it lacks count as zero.
nlohmann::json calcPointsJson(const std::vector<Channel>& channels,
                              const std::vector<Eigen::VectorXd>& weighted, double fs) {
    std::map<std::string, std::array<int, 3>> points;  // point -> index in channels per axis, -1 none
    for (size_t i = 0; i < channels.size(); ++i) {
        auto it = points.emplace(channels[i].point, std::array<int, 3>{-1, -1, -1}).first;
        int& slot = it->second[static_cast<int>(channels[i].axis)];
        if (slot < 0) slot = i;
    }
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [point, axes] : points) {
        std::array<const Eigen::VectorXd*, 3> xyz{};
        nlohmann::json used = nlohmann::json::array(), missing = nlohmann::json::array();
        for (int a = 0; a < 3; ++a) {
            (axes[a] >= 0 ? used : missing).push_back(kComfortAxisNames[a].name);
            if (axes[a] >= 0) xyz[a] = &weighted[axes[a]];
        }
        const MeanComfort m = calcMeanComfort(xyz, fs);
        nlohmann::json p = {{"axes", used}, {"missing_axes", missing}};
        p["n_mv"] = m.n_mv.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.n_mv);
        if (m.n_mv.empty()) p["n_mv_reason"] = m.reason;
        j[point] = p;
    }
    return j;
}

}  // namespace

nlohmann::json describeChannelComfort(const ChannelComfort& c) {
    nlohmann::json j = {{"axis", getNameIn(kComfortAxisNames, c.axis)},
                        {"max_abs_mps2", c.max_abs_mps2},
                        {"rms_mps2", c.rms_mps2},
                        {"weighting", getNameIn(kComfortWeightingNames, c.weighting)},
                        {"weighted_rms_mps2", c.weighted_rms_mps2}};
    if (c.cc_max.computed) j["cc_max"] = c.cc_max.value;
    else j["cc_reason"] = c.cc_max.reason;
    if (c.sperling_wz) j["sperling_wz"] = *c.sperling_wz;
    if (c.en1990_comfort_level) j["en1990_comfort_level"] = *c.en1990_comfort_level;
    return j;
}

nlohmann::json summariseVehicleComfort(const Results& r, int vehicle, ComfortWeighting vertical) {
    const double fs = r.output_rate_hz;
    nlohmann::json j;
    j["floor_points"] = nlohmann::json::object();
    double peak_vertical = 0;
    bool centre = true;  // the vehicle's first floor point is its centre (findFloorPoints)
    for (size_t p = 0; p < r.floor_point_names.size(); ++p) {
        if (r.floor_point_vehicle[p] != vehicle) continue;
        const ChannelComfort z = calcChannelComfort(ComfortAxis::Vertical, r.floor_vertical_mps2.col(p), fs, vertical);
        const ChannelComfort y = calcChannelComfort(ComfortAxis::Lateral, r.floor_lateral_mps2.col(p), fs);
        peak_vertical = std::max(peak_vertical, z.max_abs_mps2);
        j["floor_points"][r.floor_point_names[p]] = {{"vertical", describeChannelComfort(z)},
                                                     {"lateral", describeChannelComfort(y)}};
        if (!centre) continue;
        centre = false;
        // EN 12299's mean comfort where the standard measures it; no longitudinal motion here.
        const MeanComfort m = calcMeanComfort({nullptr, &y.weighted, &z.weighted}, fs);
        j["n_mv"] = m.n_mv.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.n_mv);
        if (m.n_mv.empty()) j["n_mv_reason"] = m.reason;
    }
    j["peak_floor_vertical_acceleration_mps2"] = peak_vertical;
    j["en1990_comfort_level"] = findPassengerComfortLevel(peak_vertical);
    return j;
}

nlohmann::json summariseTrainComfort(const Results& r, const nlohmann::json& vehicles) {
    if (vehicles.empty()) return nullptr;
    auto peak = [&](size_t v) { return vehicles[v]["comfort"]["peak_floor_vertical_acceleration_mps2"].get<double>(); };
    size_t worst = 0;
    for (size_t v = 1; v < vehicles.size(); ++v)
        if (peak(v) > peak(worst)) worst = v;
    const nlohmann::json& c = vehicles[worst]["comfort"];
    return {{"worst_vehicle",
             {{"index", worst + 1},
              {"type", r.vehicle_type[worst]},
              {"peak_floor_vertical_acceleration_mps2", c["peak_floor_vertical_acceleration_mps2"]},
              {"en1990_comfort_level", c["en1990_comfort_level"]}}}};
}

RecordsComfort summariseRecordsComfort(const std::vector<std::string>& names, const Eigen::MatrixXd& data, double fs,
                                       ComfortWeighting vertical, const std::string& source) {
    // The indices' blocks are 1 s and 5 s long, and EN 12299's weightings reach 100 Hz.
    if (!(fs >= 10))
        throw InputError(source, 0, "records sampled at " + formatNumber(fs) +
                                        " Hz: the comfort indices need at least 10 Hz (200 Hz keeps the weightings' band)");
    const std::vector<Channel> channels = findChannels(names, source);
    RecordsComfort out;
    nlohmann::json& j = out.summary;
    j = {{"records", source}, {"fs_hz", fs}, {"duration_s", data.cols() / fs}, {"channels", nlohmann::json::object()}};
    std::vector<Eigen::VectorXd> weighted;
    for (const Channel& c : channels) {
        ChannelComfort comfort = calcChannelComfort(c.axis, data.row(c.row).transpose(), fs, vertical);
        j["channels"][c.name] = describeChannelComfort(comfort);
        weighted.push_back(std::move(comfort.weighted));
        out.channels.push_back(c.row);
    }
    j["points"] = calcPointsJson(channels, weighted, fs);
    return out;
}

}  // namespace tb
