// trainbridge comfort: the ride-comfort indices of car-body acceleration
// records (EN 12299's weighted RMS, N_MV and Cc, Sperling's Wz, EN 1990's
// comfort level) and their one-third-octave spectra. Channels are told apart
// by the end of their names, so the records of a run (v1_carbody_vertical_
// acceleration_mps2) and measured ones (v3_floor_centre_vertical_mps2) both do.
#include "cli/commands.h"

#include "cli/option_checks.h"
#include "io/atomic_file.h"
#include "io/output_set.h"
#include "oma/records_reader.h"
#include "output/comfort_summary.h"
#include "output/run_outputs.h"
#include "signal/comfort_weighting.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace tb::cli {
namespace {

struct Options {
    std::string records, out_dir = "out/comfort", vertical_weighting = "Wb";
    double fs_hz = 0;
};

void runComfort(const Options& o) {
    const Records rec = readRecords(o.records);
    const double fs = findRecordsSampleRate(rec, o.fs_hz, o.records);
    const ComfortWeighting vertical = *findNamed(kVerticalWeightingNames, o.vertical_weighting);  // checked by CLI11
    const RecordsComfort comfort = summariseRecordsComfort(rec.channels, rec.data, fs, vertical, o.records);
    const nlohmann::json& j = comfort.summary;
    std::vector<Series> records;  // for the one-third-octave spectra
    for (int row : comfort.channels) records.push_back({rec.channels[row], rec.data.row(row).transpose()});
    OutputSet set(o.out_dir);
    writeJsonAtomically(set.getDir() + "/comfort.json", "the comfort indices", j, 1);
    writeThirdOctave(set.getDir() + "/third_octave.csv", fs, records);
    set.commit();

    std::printf("%s: %zu acceleration channels, %ld samples at %g Hz\n\n", o.records.c_str(),
                comfort.channels.size(), static_cast<long>(rec.data.cols()), fs);
    // A value, or "-" where the channel has none.
    auto format = [](const nlohmann::json& channel, const char* key) {
        char text[32] = "-";
        if (channel.contains(key)) std::snprintf(text, sizeof text, "%.4f", channel[key].get<double>());
        return std::string(text);
    };
    std::printf("%-44s %-12s %9s %9s %9s %9s\n", "channel", "axis", "max_m/s2", "w_rms", "Cc_max", "Wz");
    for (int row : comfort.channels) {
        const std::string& name = rec.channels[row];
        const nlohmann::json& cj = j["channels"][name];
        std::printf("%-44s %-12s %9s %9s %9s %9s\n", name.c_str(), cj["axis"].get<std::string>().c_str(),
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
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz); from time_s when absent")->check(numberIn(0, kMaxSampleRate_hz, true));
    cmd->add_option("--vertical-weighting", o->vertical_weighting,
                    "Vertical weighting: Wb (EN 12299, default) or Wb_iso2631 (ISO 2631-4)")
        ->check(CLI::IsMember(getNames(kVerticalWeightingNames)));
    cmd->add_option("-o,--output", o->out_dir, "Output directory (default out/comfort)")->check(kNonEmptyPath);
    cmd->callback([o] { runComfort(*o); });
}

}  // namespace tb::cli
