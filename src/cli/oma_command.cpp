#include "cli/commands.h"

#include "bridge/bridge_loader.h"
#include "cli/option_checks.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_set.h"
#include "oma/identification.h"
#include "oma/record_window.h"
#include "oma/records_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tb::cli {
namespace {

struct Options {
    std::string records, refs, orders = "2:80", out_dir = "out/oma";
    std::string model, cache_dir = kDefaultCacheDir;  // a bridge to compare the modes with (MAC)
    double fs_hz = 0;
    int block_rows = 0;
    double from_s = -1, to_s = -1;  // a window of the records, on their time axis
    int decimate = 1;
};

SsiOptions readSsiOptions(const Options& o) {
    SsiOptions s;
    double lo = 0, hi = 0;
    if (!parseRange(o.orders, lo, hi) || lo != std::floor(lo) || hi != std::floor(hi) || lo < 2 || hi <= lo ||
        hi > kMaxModelOrder) {
        throw CommandFailed{kExitBadInput, "--orders '" + o.orders + "': expected MIN:MAX, integers with 2 <= MIN < MAX <= " +
                                               std::to_string(kMaxModelOrder)};
    }
    s.min_order = static_cast<int>(lo);
    s.max_order = static_cast<int>(hi);
    s.block_rows = o.block_rows;
    return s;
}

// The samples between --from and --to.
Eigen::MatrixXd selectSamples(const Records& rec, double fs, const Options& o) {
    const SampleRange window = findSamplesBetween(rec, fs, o.from_s, o.to_s);
    if (window.count < 2)
        throw InputError(o.records, 0, "--from/--to: the window holds fewer than two samples (records span " +
                                           std::to_string(rec.start_time_s) + " to " +
                                           std::to_string(rec.start_time_s + (rec.data.cols() - 1) / fs) + " s)");
    return rec.data.middleCols(window.first, window.count);
}

void printModes(const Options& o, const Records& rec, const OmaSettings& s, const Identification& id,
                const ModalBridge& bridge) {
    const std::vector<IdentifiedMode>& modes = id.modes;
    const std::vector<ModelMatch>& matches = id.matches;
    std::printf("%s: %zu channels, %ld samples at %g Hz; orders %d-%d; %zu modes\n\n",
                o.records.c_str(), rec.channels.size(), id.samples, id.fs_hz, s.ssi.min_order, s.ssi.max_order,
                modes.size());
    std::printf("%4s %12s %10s %8s %8s", "#", "frequency_Hz", "zeta_%", "MPC", "poles");
    if (!o.model.empty()) std::printf("   model: mode  frequency_Hz    MAC  shape");
    std::printf("\n");
    for (size_t i = 0; i < modes.size(); ++i) {
        std::printf("%4zu %12.4f %10.3f %8.3f %8d", i + 1, modes[i].frequency_hz,
                    100 * modes[i].damping_ratio, modes[i].mpc, modes[i].poles);
        if (matches[i].mode >= 0)
            std::printf("   %11d %13.4f %6.3f  %s", matches[i].mode + 1,
                        bridge.frequency_hz[matches[i].mode], matches[i].mac,
                        bridge.descriptions[matches[i].mode].c_str());
        std::printf("\n");
    }
    std::printf("\nwritten: %s/modes.json, %s/stabilisation.json\n", o.out_dir.c_str(),
                o.out_dir.c_str());
}

void runOma(const Options& o) {
    const Records rec = readRecords(o.records);
    const double fs = findRecordsSampleRate(rec, o.fs_hz, o.records);
    OmaSettings settings;
    std::stringstream names(o.refs);
    for (std::string name; std::getline(names, name, ',');) settings.refs.push_back(name);
    settings.ssi = readSsiOptions(o);
    settings.decimate = o.decimate;
    Identification id = identifyModes(rec.channels, selectSamples(rec, fs, o), fs, settings, o.records);
    ModalBridge bridge;
    if (!o.model.empty()) {
        ModeRequest request;
        request.count = kDefaultModeCount;
        bridge = loadModalBridge(o.model, request, o.cache_dir);
        matchModel(id, rec.channels, bridge);
    }
    const ModalBridge* model = o.model.empty() ? nullptr : &bridge;
    OutputSet out(o.out_dir);
    writeJsonAtomically(out.getDir() + "/modes.json", "the identified modes",
                        describeIdentifiedModes(id, rec.channels, o.records, model), 1);
    writeJsonAtomically(out.getDir() + "/stabilisation.json", "the stabilisation diagram", describeStabilisation(id), 1);
    out.commit();
    printModes(o, rec, settings, id, bridge);
}

}  // namespace

void addOmaCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "oma", "Operational modal analysis: reference-based covariance SSI of measured records");
    cmd->add_option("records", o->records, "Records: CSV (header of channel names, optional time_s) or UFF 58 (.uff, .unv)")
        ->required();
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz); from time_s when absent")->check(numberIn(0, kMaxSampleRate_hz, true));
    cmd->add_option("--refs", o->refs, "Reference channels, comma-separated")->required();
    cmd->add_option("--orders", o->orders, "Model orders MIN:MAX (default 2:80)");
    cmd->add_option("--block-rows", o->block_rows, "Block rows of the Toeplitz matrix")->check(integerIn(1, kMaxBlockRows));
    cmd->add_option("--from", o->from_s, "Use the records from this time (s) on")->check(numberIn(0, 1e9));
    cmd->add_option("--to", o->to_s, "Use the records up to this time (s)")->check(numberIn(0, 1e9));
    cmd->add_option("--decimate", o->decimate, "Keep every N-th sample, low-passed first (default 1)")
        ->check(integerIn(1, kMaxDecimation));
    cmd->add_option("-o,--output", o->out_dir, "Output directory (default out/oma)")->check(kNonEmptyPath);
    cmd->add_option("--model", o->model, "Bridge whose modes the identified ones are compared with (MAC)");
    cmd->add_option("--cache", o->cache_dir, std::string("Modal cache directory (default ") + kDefaultCacheDir + ")")->check(kNonEmptyPath);
    cmd->callback([o] { runOma(*o); });
}

}  // namespace tb::cli
