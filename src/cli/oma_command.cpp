#include "cli/commands.h"

#include "bridge/bridge_loader.h"
#include "cli/option_checks.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_set.h"
#include "oma/model_matching.h"
#include "oma/record_window.h"
#include "oma/records_reader.h"
#include "oma/stabilisation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace tb::cli {
namespace {

struct Options {
    std::string records, refs, orders = "2:80", out_dir = "out/oma";
    std::string model, cache_dir = "out/cache";  // a bridge to compare the modes with (MAC)
    double fs_hz = 0;
    int block_rows = 0;
    double from_s = -1, to_s = -1;  // a window of the records, on their time axis
    int decimate = 1;
};

std::vector<int> findReferenceChannels(const Records& rec, const Options& o) {
    std::vector<int> refs;
    std::stringstream names(o.refs);
    for (std::string name; std::getline(names, name, ',');) {
        const auto it = std::find(rec.channels.begin(), rec.channels.end(), name);
        if (it == rec.channels.end())
            throw InputError(o.records, 0, "--refs: no channel named '" + name + "' in the header");
        if (std::find(refs.begin(), refs.end(), it - rec.channels.begin()) != refs.end())
            throw InputError(o.records, 0, "--refs: '" + name + "' given twice");
        refs.push_back(it - rec.channels.begin());
    }
    if (refs.empty()) throw InputError(o.records, 0, "--refs needs at least one channel");
    return refs;
}

SsiOptions readSsiOptions(const Options& o) {
    SsiOptions s;
    double lo = 0, hi = 0;
    if (!parseRange(o.orders, lo, hi) || lo != std::floor(lo) || hi != std::floor(hi) || lo < 2 || hi <= lo ||
        hi > 1000) {
        std::cerr << "error: --orders '" << o.orders << "': expected MIN:MAX, integers with 2 <= MIN < MAX <= 1000\n";
        throw CommandFailed{kExitBadInput};
    }
    s.min_order = static_cast<int>(lo);
    s.max_order = static_cast<int>(hi);
    s.block_rows = o.block_rows;
    return s;
}

// The samples between --from and --to, then every --decimate-th (low-passed first).
Eigen::MatrixXd selectSamples(const Records& rec, double fs, const Options& o) {
    const SampleRange window = findSamplesBetween(rec, fs, o.from_s, o.to_s);
    if (window.count < 2)
        throw InputError(o.records, 0, "--from/--to: the window holds fewer than two samples (records span " +
                                           std::to_string(rec.start_time_s) + " to " +
                                           std::to_string(rec.start_time_s + (rec.data.cols() - 1) / fs) + " s)");
    return calcDecimatedRecords(rec.data.middleCols(window.first, window.count), fs, o.decimate);
}

// The bridge of --model and the match of each identified mode in it; no
// matches (all -1) without --model.
std::vector<ModelMatch> matchModel(const Options& o, const Records& rec,
                                   const std::vector<IdentifiedMode>& modes, ModalBridge& bridge) {
    if (o.model.empty()) return std::vector<ModelMatch>(modes.size());
    ModeRequest request;
    request.count = 300;
    bridge = loadModalBridge(o.model, request, o.cache_dir);
    return findModelMatches(modes, bridge.frequency_hz, getModelShapesAt(bridge, rec.channels));
}

void writeModes(const Options& o, const Records& rec, double fs,
                const std::vector<IdentifiedMode>& modes, const std::vector<ModelMatch>& matches,
                const ModalBridge& bridge, const std::string& dir) {
    nlohmann::json j;
    j["records"] = o.records;
    j["fs_hz"] = fs;
    j["modes"] = nlohmann::json::array();
    for (size_t i = 0; i < modes.size(); ++i) {
        const IdentifiedMode& m = modes[i];
        nlohmann::json shape;
        for (size_t ch = 0; ch < rec.channels.size(); ++ch)
            shape[rec.channels[ch]] = {m.shape[ch].real(), m.shape[ch].imag()};
        nlohmann::json mode = {{"frequency_hz", m.frequency_hz},
                               {"damping_ratio", m.damping_ratio},
                               {"mpc", m.mpc},
                               {"stable_poles", m.poles},
                               {"shape", shape}};
        const ModelMatch& best = matches[i];
        if (best.mode >= 0)
            mode["model"] = {{"mode", best.mode + 1},
                             {"frequency_hz", bridge.frequency_hz[best.mode]},
                             {"description", bridge.descriptions[best.mode]},
                             {"mac", best.mac}};
        j["modes"].push_back(mode);
    }
    writeJsonAtomically(dir + "/modes.json", "the identified modes", j, 1);
}

void writeStabilisation(double fs, const SsiResult& result, const StabilityCriteria& c,
                        const std::string& dir) {
    nlohmann::json diagram = nlohmann::json::array();
    for (const auto& order : calcStability(result, c))
        for (const StablePole& p : order)
            diagram.push_back({{"order", p.pole.order},
                               {"frequency_hz", p.pole.frequency_hz},
                               {"damping_ratio", p.pole.damping_ratio},
                               {"stable", p.stable}});
    writeJsonAtomically(dir + "/stabilisation.json", "the stabilisation diagram", {{"fs_hz", fs}, {"poles", diagram}}, 1);
}

void printModes(const Options& o, const Records& rec, long samples, double fs, const SsiOptions& s,
                const std::vector<IdentifiedMode>& modes, const std::vector<ModelMatch>& matches,
                const ModalBridge& bridge) {
    std::printf("%s: %zu channels, %ld samples at %g Hz; orders %d-%d; %zu modes\n\n",
                o.records.c_str(), rec.channels.size(), samples, fs, s.min_order, s.max_order,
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
    const double fs_recorded = findRecordsSampleRate(rec, o.fs_hz, o.records);
    const std::vector<int> refs = findReferenceChannels(rec, o);
    if (o.decimate < 1) throw InputError(o.records, 0, "--decimate must be 1 or more");
    const Eigen::MatrixXd data = selectSamples(rec, fs_recorded, o);
    const double fs = fs_recorded / o.decimate;
    const SsiOptions s = readSsiOptions(o);
    SsiResult result;
    try {
        result = identifySsiCov(data, fs, refs, s);
    } catch (const UnusableSettings& e) {
        throw InputError(o.records, 0, e.what());
    }
    const StabilityCriteria c;
    const std::vector<IdentifiedMode> modes = selectModes(result, c);
    ModalBridge bridge;
    const std::vector<ModelMatch> matches = matchModel(o, rec, modes, bridge);

    OutputSet out(o.out_dir);
    writeModes(o, rec, fs, modes, matches, bridge, out.getDir());
    writeStabilisation(fs, result, c, out.getDir());
    out.commit();
    printModes(o, rec, static_cast<long>(data.cols()), fs, s, modes, matches, bridge);
}

}  // namespace

void addOmaCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "oma", "Operational modal analysis: reference-based covariance SSI of measured records");
    cmd->add_option("records", o->records, "Records: CSV (header of channel names, optional time_s) or UFF 58 (.uff, .unv)")
        ->required();
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz); from time_s when absent")->check(numberIn(0, 1e6, true));
    cmd->add_option("--refs", o->refs, "Reference channels, comma-separated")->required();
    cmd->add_option("--orders", o->orders, "Model orders MIN:MAX (default 2:80)");
    cmd->add_option("--block-rows", o->block_rows, "Block rows of the Toeplitz matrix")->check(integerIn(1, 10000));
    cmd->add_option("--from", o->from_s, "Use the records from this time (s) on")->check(numberIn(0, 1e9));
    cmd->add_option("--to", o->to_s, "Use the records up to this time (s)")->check(numberIn(0, 1e9));
    cmd->add_option("--decimate", o->decimate, "Keep every N-th sample, low-passed first (default 1)")
        ->check(integerIn(1, 1000));
    cmd->add_option("-o,--output", o->out_dir, "Output directory (default out/oma)")->check(kNonEmptyPath);
    cmd->add_option("--model", o->model, "Bridge whose modes the identified ones are compared with (MAC)");
    cmd->add_option("--cache", o->cache_dir, "Modal cache directory (default out/cache)")->check(kNonEmptyPath);
    cmd->callback([o] { runOma(*o); });
}

}  // namespace tb::cli
