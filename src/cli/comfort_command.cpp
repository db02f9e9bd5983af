// trainbridge comfort: the ride-comfort indices of car-body acceleration
// records (EN 12299's weighted RMS, N_MV and Cc, Sperling's Wz, EN 1990's
// comfort level) and their one-third-octave spectra. Channels are told apart
// by the end of their names, so the records of a run (v1_carbody_vertical_
// acceleration_mps2) and measured ones (v3_floor_centre_vertical_mps2) both do.
#include "cli/commands.h"

#include "cli/option_checks.h"
#include "common/named_enum.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_set.h"
#include "oma/records_reader.h"
#include "output/comfort_summary.h"
#include "output/run_outputs.h"
#include "signal/comfort_indices.h"
#include "signal/comfort_weighting.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <map>
#include <optional>

namespace tb::cli {
namespace {

struct Options {
    std::string records, out_dir = "out/comfort", vertical_weighting = "Wb";
    double fs_hz = 0;
};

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

std::vector<Channel> findChannels(const Records& rec, const std::string& path) {
    std::vector<Channel> channels;
    for (size_t i = 0; i < rec.channels.size(); ++i)
        if (const std::optional<Channel> c = findChannel(rec.channels[i], i)) channels.push_back(*c);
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

void runComfort(const Options& o) {
    const Records rec = readRecords(o.records);
    const double fs = findRecordsSampleRate(rec, o.fs_hz, o.records);
    // The indices' blocks are 1 s and 5 s long, and EN 12299's weightings reach 100 Hz.
    if (!(fs >= 10))
        throw InputError(o.records, 0, "records sampled at " + std::to_string(fs) +
                                           " Hz: the comfort indices need at least 10 Hz (200 Hz keeps the weightings' band)");
    const std::vector<Channel> channels = findChannels(rec, o.records);
    const ComfortWeighting vertical = *findNamed(kVerticalWeightingNames, o.vertical_weighting);  // checked by CLI11

    nlohmann::json j = {{"records", o.records},
                        {"fs_hz", fs},
                        {"duration_s", rec.data.cols() / fs},
                        {"channels", nlohmann::json::object()}};
    std::vector<Eigen::VectorXd> weighted;
    std::vector<Series> records;  // for the one-third-octave spectra
    for (const Channel& c : channels) {
        const Eigen::VectorXd a = rec.data.row(c.row).transpose();
        ChannelComfort comfort = calcChannelComfort(c.axis, a, fs, vertical);
        j["channels"][c.name] = describeChannelComfort(comfort);
        weighted.push_back(std::move(comfort.weighted));
        records.push_back({c.name, a});
    }
    j["points"] = calcPointsJson(channels, weighted, fs);

    OutputSet set(o.out_dir);
    writeJsonAtomically(set.getDir() + "/comfort.json", "the comfort indices", j, 1);
    writeThirdOctave(set.getDir() + "/third_octave.csv", fs, records);
    set.commit();

    std::printf("%s: %zu acceleration channels, %ld samples at %g Hz\n\n", o.records.c_str(),
                channels.size(), static_cast<long>(rec.data.cols()), fs);
    // A value, or "-" where the channel has none.
    auto format = [](const nlohmann::json& channel, const char* key) {
        char text[32] = "-";
        if (channel.contains(key)) std::snprintf(text, sizeof text, "%.4f", channel[key].get<double>());
        return std::string(text);
    };
    std::printf("%-44s %-12s %9s %9s %9s %9s\n", "channel", "axis", "max_m/s2", "w_rms", "Cc_max", "Wz");
    for (const Channel& c : channels) {
        const nlohmann::json& cj = j["channels"][c.name];
        std::printf("%-44s %-12s %9s %9s %9s %9s\n", c.name.c_str(), getNameIn(kComfortAxisNames, c.axis).c_str(),
                    format(cj, "max_abs_mps2").c_str(), format(cj, "weighted_rms_mps2").c_str(),
                    format(cj, "cc_max").c_str(), format(cj, "sperling_wz").c_str());
    }
    for (const auto& [point, p] : j["points"].items()) {
        const std::string n_mv = !p["n_mv"].is_null() ? p["n_mv"].dump() : "none: " + p["n_mv_reason"].get<std::string>();
        std::printf("%s: N_MV %s\n", point.c_str(), n_mv.c_str());
    }
    std::printf("\nwritten: %s/comfort.json, %s/third_octave.csv\n", o.out_dir.c_str(), o.out_dir.c_str());
}

}  // namespace

void addComfortCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "comfort", "Ride comfort of acceleration records: EN 12299 weighted RMS, N_MV and Cc, Sperling's Wz, "
                   "one-third-octave spectra");
    cmd->add_option("records", o->records,
                    "Records: CSV (time_s, then channels named ..._vertical_mps2, _lateral_mps2, "
                    "_longitudinal_mps2) or UFF 58")
        ->required();
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz); from time_s when absent")->check(numberIn(0, 1e6, true));
    cmd->add_option("--vertical-weighting", o->vertical_weighting,
                    "Vertical weighting: Wb (EN 12299, default) or Wb_iso2631 (ISO 2631-4)")
        ->check(CLI::IsMember(getNames(kVerticalWeightingNames)));
    cmd->add_option("-o,--output", o->out_dir, "Output directory (default out/comfort)")->check(kNonEmptyPath);
    cmd->callback([o] { runComfort(*o); });
}

}  // namespace tb::cli
