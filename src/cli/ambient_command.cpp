#include "cli/commands.h"

#include "bridge/bridge_loader.h"
#include "cli/option_checks.h"
#include "common/unusable_settings.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "oma/ambient.h"
#include "oma/records_reader.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace tb::cli {
namespace {

struct Options {
    std::string bridge = "bridge/sesia/sesia.toml", channels, output = "out/ambient.csv";
    std::string cache_dir = kDefaultCacheDir;
    double duration_s = 0, fs_hz = 0, noise = 0.05;
    int modes = kDefaultModeCount;
    unsigned seed = 1;
};

void runAmbient(const Options& o) {
    ModeRequest r;
    r.count = o.modes;
    const ModalBridge b = loadModalBridge(o.bridge, r, o.cache_dir);
    AmbientOptions a;
    a.duration_s = o.duration_s;
    a.fs_hz = o.fs_hz;
    a.noise_ratio = o.noise;
    a.seed = o.seed;
    std::stringstream names(o.channels);
    for (std::string name; std::getline(names, name, ',');) {
        // An unknown channel is an error before any work; records are accelerations, of displacement rows.
        if (b.findOutput(name).quantity != "displacement")
            throw InputError(o.bridge, 0, "--channels: '" + name + "' is a " + b.findOutput(name).quantity +
                                              ", not a displacement whose acceleration a sensor records");
        if (std::find(a.channels.begin(), a.channels.end(), name) != a.channels.end())
            throw InputError(o.bridge, 0, "--channels: '" + name + "' given twice");
        a.channels.push_back(name);
    }
    if (a.channels.empty()) throw InputError(o.bridge, 0, "--channels needs at least one output");
    Eigen::MatrixXd y;
    try {
        y = simulateAmbient(b, a);
    } catch (const UnusableSettings& e) {
        throw InputError(o.bridge, 0, std::string("ambient: ") + e.what());
    }

    makeParentDirectory(o.output);
    writeFileAtomically(o.output, "the records", [&](std::ostream& out) {
        out << "time_s";
        for (const std::string& c : a.channels) out << "," << c;
        out << "\n";
        out.precision(10);
        for (int t = 0; t < y.cols(); ++t) {
            out << t / a.fs_hz;
            for (int c = 0; c < y.rows(); ++c) out << "," << y(c, t);
            out << "\n";
        }
    });
    std::printf("%s: %ld samples of %zu channels at %g Hz (acceleration) written to %s\n",
                b.name.c_str(), static_cast<long>(y.cols()), a.channels.size(), a.fs_hz,
                o.output.c_str());
}

}  // namespace

void addAmbientCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "ambient", "Synthetic ambient-vibration records of a bridge, in the layout oma reads");
    cmd->add_option("bridge", o->bridge, "Bridge (default bridge/sesia/sesia.toml)");
    cmd->add_option("--duration", o->duration_s, "Length of the records (s)")->required()->check(numberIn(0, 1e6, true));
    cmd->add_option("--fs", o->fs_hz, "Sampling frequency (Hz)")->required()->check(numberIn(0, kMaxSampleRate_hz, true));
    cmd->add_option("--channels", o->channels, "Outputs, comma-separated, e.g. 2B08Z,2C06Z")
        ->required();
    cmd->add_option("--noise", o->noise, "Measurement noise, as a share of each channel's RMS")->check(numberIn(0, 10));
    cmd->add_option("--seed", o->seed, "Random seed")->check(integerIn(0, 4294967295LL));
    cmd->add_option("--modes", o->modes, "Modes of a solved bridge (default 300)")->check(integerIn(1, kMaxModeCount));
    cmd->add_option("--cache", o->cache_dir, std::string("Modal cache directory (default ") + kDefaultCacheDir + ")")->check(kNonEmptyPath);
    cmd->add_option("-o,--output", o->output, "Records file (default out/ambient.csv)")->check(kNonEmptyPath);
    cmd->callback([o] { runAmbient(*o); });
}

}  // namespace tb::cli
