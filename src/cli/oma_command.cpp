#include "cli/commands.h"

#include "bridge/bridge_loader.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "oma/records_reader.h"
#include "oma/stabilisation.h"
#include "signal/lowpass.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace tb::cli {
namespace {

constexpr double kMatchBand = 0.10;  // relative frequency window of a model match

struct Options {
    std::string records, refs, orders = "2:80", out_dir = "out/oma";
    std::string model, cache_dir = "out/cache";  // a bridge to compare the modes with (MAC)
    double fs_hz = 0;
    int block_rows = 0;
    double from_s = -1, to_s = -1;  // a window of the records, on their time axis
    int decimate = 1;
};

// The samples between --from and --to, then every --decimate-th (low-passed first).
Eigen::MatrixXd selectSamples(const Records& rec, double fs, const Options& o) {
    const long n = rec.data.cols();
    long first = 0, last = n;
    if (o.from_s >= 0) first = std::max(0L, std::lround(std::ceil((o.from_s - rec.start_time_s) * fs - 1e-9)));
    if (o.to_s >= 0) last = std::min(n, std::lround(std::floor((o.to_s - rec.start_time_s) * fs + 1e-9)) + 1);
    if (last - first < 2)
        throw InputError(o.records, 0, "--from/--to: the window holds fewer than two samples (records span " +
                                           std::to_string(rec.start_time_s) + " to " +
                                           std::to_string(rec.start_time_s + (n - 1) / fs) + " s)");
    const Eigen::MatrixXd window = rec.data.middleCols(first, last - first);
    if (o.decimate == 1) return window;
    Eigen::MatrixXd out(window.rows(), (window.cols() + o.decimate - 1) / o.decimate);
    for (int ch = 0; ch < window.rows(); ++ch)
        out.row(ch) = calcDecimated(window.row(ch).transpose(), fs, o.decimate).transpose();
    return out;
}

void writeJson(const nlohmann::json& j, const std::string& path) {
    writeFileAtomically(path, "the results", [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

void runOma(const Options& o) {
    const Records rec = readRecords(o.records);
    double fs = o.fs_hz;
    if (rec.fs_from_time_hz > 0 && fs > 0 && std::abs(rec.fs_from_time_hz / fs - 1) > 1e-6)
        throw InputError(o.records, 0, "--fs " + std::to_string(fs) + " disagrees with time_s (" +
                                           std::to_string(rec.fs_from_time_hz) + " Hz)");
    if (fs <= 0) fs = rec.fs_from_time_hz;
    if (fs <= 0) throw InputError(o.records, 0, "give --fs HZ (the records have no time_s column)");

    std::vector<int> refs;
    std::stringstream names(o.refs);
    for (std::string name; std::getline(names, name, ',');) {
        const auto it = std::find(rec.channels.begin(), rec.channels.end(), name);
        if (it == rec.channels.end())
            throw InputError(o.records, 0, "--refs: no channel named '" + name + "' in the header");
        refs.push_back(it - rec.channels.begin());
    }
    if (refs.empty()) throw InputError(o.records, 0, "--refs needs at least one channel");
    if (o.decimate < 1) throw InputError(o.records, 0, "--decimate must be 1 or more");
    const Eigen::MatrixXd data = selectSamples(rec, fs, o);
    fs /= o.decimate;
    SsiOptions s;
    if (std::sscanf(o.orders.c_str(), "%d:%d", &s.min_order, &s.max_order) != 2 ||
        s.min_order < 2 || s.max_order <= s.min_order)
        throw InputError(o.records, 0, "--orders: expected MIN:MAX with 2 <= MIN < MAX, got '" +
                                           o.orders + "'");
    s.block_rows = o.block_rows;
    SsiResult result;
    try {
        result = identifySsiCov(data, fs, refs, s);
    } catch (const std::invalid_argument& e) {
        throw InputError(o.records, 0, e.what());
    }
    const StabilityCriteria c;
    const std::vector<IdentifiedMode> modes = selectModes(result, c);

    // The model's shapes at the recorded channels, for the MAC of each identified mode.
    ModalBridge bridge;
    Eigen::MatrixXd model_shapes;  // channels x model modes
    if (!o.model.empty()) {
        ModeRequest request;
        request.count = 300;
        bridge = loadModalBridge(o.model, request, o.cache_dir);
        model_shapes.resize(rec.channels.size(), bridge.getModeCount());
        for (size_t ch = 0; ch < rec.channels.size(); ++ch)
            model_shapes.row(ch) = bridge.findOutput(rec.channels[ch]).row;
    }
    struct Match {
        int mode = -1;
        double mac = 0;
    };
    // The model mode of highest MAC among those within 10% in frequency: a
    // few sensors cannot tell a low mode from a much higher one whose shape
    // aliases onto the same pattern (torsion 13 looks like torsion 1 at
    // five sections).
    std::vector<Match> matches(modes.size());
    for (size_t i = 0; i < modes.size() && model_shapes.size(); ++i)
        for (int k = 0; k < model_shapes.cols(); ++k) {
            if (std::abs(bridge.frequency_hz[k] / modes[i].frequency_hz - 1) > kMatchBand) continue;
            const double mac = calcMac(modes[i].shape, model_shapes.col(k).cast<std::complex<double>>());
            if (mac > matches[i].mac) matches[i] = {k, mac};
        }
    std::filesystem::create_directories(o.out_dir);
    nlohmann::json j;
    j["records"] = o.records;
    j["fs_hz"] = fs;
    j["modes"] = nlohmann::json::array();
    for (const IdentifiedMode& m : modes) {
        nlohmann::json shape;
        for (size_t ch = 0; ch < rec.channels.size(); ++ch)
            shape[rec.channels[ch]] = {m.shape[ch].real(), m.shape[ch].imag()};
        nlohmann::json mode = {{"frequency_hz", m.frequency_hz},
                               {"damping_ratio", m.damping_ratio},
                               {"mpc", m.mpc},
                               {"stable_poles", m.poles},
                               {"shape", shape}};
        const Match& best = matches[&m - &modes[0]];
        if (best.mode >= 0)
            mode["model"] = {{"mode", best.mode + 1},
                             {"frequency_hz", bridge.frequency_hz[best.mode]},
                             {"description", bridge.descriptions[best.mode]},
                             {"mac", best.mac}};
        j["modes"].push_back(mode);
    }
    writeJson(j, o.out_dir + "/modes.json");
    nlohmann::json diagram = nlohmann::json::array();
    for (const auto& order : calcStability(result, c))
        for (const StablePole& p : order)
            diagram.push_back({{"order", p.pole.order},
                               {"frequency_hz", p.pole.frequency_hz},
                               {"damping_ratio", p.pole.damping_ratio},
                               {"stable", p.stable}});
    writeJson({{"fs_hz", fs}, {"poles", diagram}}, o.out_dir + "/stabilisation.json");

    std::printf("%s: %zu channels, %ld samples at %g Hz; orders %d-%d; %zu modes\n\n",
                o.records.c_str(), rec.channels.size(), static_cast<long>(data.cols()), fs,
                s.min_order, s.max_order, modes.size());
    std::printf("%4s %12s %10s %8s %8s", "#", "frequency_Hz", "zeta_%", "MPC", "poles");
    if (model_shapes.size()) std::printf("   model: mode  frequency_Hz    MAC  shape");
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

}  // namespace

void addOmaCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "oma", "Operational modal analysis: reference-based covariance SSI of measured records");
    cmd->add_option("records", o->records, "Records: CSV (header of channel names, optional time_s) or UFF 58 (.uff, .unv)")
        ->required();
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz); from time_s when absent");
    cmd->add_option("--refs", o->refs, "Reference channels, comma-separated")->required();
    cmd->add_option("--orders", o->orders, "Model orders MIN:MAX (default 2:80)");
    cmd->add_option("--block-rows", o->block_rows, "Block rows of the Toeplitz matrix");
    cmd->add_option("--from", o->from_s, "Use the records from this time (s) on");
    cmd->add_option("--to", o->to_s, "Use the records up to this time (s)");
    cmd->add_option("--decimate", o->decimate, "Keep every N-th sample, low-passed first (default 1)");
    cmd->add_option("-o,--output", o->out_dir, "Output directory (default out/oma)");
    cmd->add_option("--model", o->model, "Bridge whose modes the identified ones are compared with (MAC)");
    cmd->add_option("--cache", o->cache_dir, "Modal cache directory (default out/cache)");
    cmd->callback([o] { runOma(*o); });
}

}  // namespace tb::cli
