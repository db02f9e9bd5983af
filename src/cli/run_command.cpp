#include "cli/commands.h"

#include "bridge/bridge_loader.h"
#include "io/input_error.h"
#include "output/run_outputs.h"
#include "solvers/monolithic_solver.h"
#include "solvers/scenario.h"
#include "vehicle/consist.h"

#include <cstdio>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string scenario, output_dir = "out";
};

// The scenario's modes of the bridge: the first `count`, or those up to fmax,
// with its damping. Files that carry their own modes must carry enough.
ModalBridge selectModes(ModalBridge b, const Scenario& s) {
    int n = b.getModeCount();
    if (s.modes.count > 0) {
        if (s.modes.count > n)
            throw InputError(s.file, s.findLine("modes"), "modes = " + std::to_string(s.modes.count) + ", but the bridge " +
                                            s.bridge_file + " has " + std::to_string(n));
        n = s.modes.count;
    } else {
        n = 0;
        while (n < b.getModeCount() && b.frequency_hz[n] <= s.modes.fmax_hz) ++n;
        if (n == 0) throw InputError(s.file, s.findLine("fmax_hz"), "fmax_hz: the bridge has no mode below it");
    }
    b.frequency_hz.conservativeResize(n);
    b.damping_ratio.conservativeResize(n);
    if (s.damping_ratio.size() == 1) {
        b.damping_ratio.setConstant(s.damping_ratio[0]);
    } else if (!s.damping_ratio.empty()) {
        if (static_cast<int>(s.damping_ratio.size()) != n)
            throw InputError(s.file, s.findLine("damping_ratio"), "damping_ratio: " + std::to_string(s.damping_ratio.size()) +
                                            " ratios for " + std::to_string(n) + " modes");
        b.damping_ratio = Eigen::Map<const Eigen::VectorXd>(s.damping_ratio.data(), n);
    }
    b.descriptions.resize(std::min<size_t>(b.descriptions.size(), n));
    for (RailLine& l : b.rail_lines) {
        l.vertical_m.conservativeResize(Eigen::NoChange, n);
        l.lateral_m.conservativeResize(Eigen::NoChange, n);
    }
    for (RecoveryRow& r : b.outputs) r.row.conservativeResize(n);
    return b;
}

// The track and the outputs the scenario names, before the run starts.
void checkBridge(const Scenario& s, const ModalBridge& b) {
    auto check = [&](const std::vector<std::string>& names, const char* key) {
        for (const std::string& n : names) {
            bool found = false;
            for (const RecoveryRow& r : b.outputs) found = found || r.name == n;
            if (!found)
                throw InputError(s.file, s.findLine(std::string("output.") + key), std::string("[output] ") + key + ": the bridge " +
                                                s.bridge_file + " has no output '" + n + "'");
        }
    };
    const std::string t = "track" + std::to_string(s.run.placement.track);
    const bool single = b.rail_lines.size() == 1 && s.run.placement.track == 1;
    if (!single && (b.findRailLine(t + "_left") < 0 || b.findRailLine(t + "_right") < 0))
        throw InputError(s.file, s.findLine("track"), "track = " + std::to_string(s.run.placement.track) + ": the bridge " +
                                        s.bridge_file + " has no rail lines " + t + "_left/_right");
    check(s.output.points, "points");
    check(s.output.strains, "strains");
    check(s.output.studs, "studs");
}

void run(const Options& o) {
    const Scenario s = o.scenario.empty() ? readDefaultScenario() : readScenario(o.scenario);
    const Train train = readTrain(s.train_file);
    std::cerr << "trainbridge run: " << s.file << "\n  " << train.name << " at " << s.speed_kmh
              << " km/h over " << s.bridge_file << "\n";
    const ModalBridge bridge =
        selectModes(loadModalBridge(s.bridge_file, s.modes, s.cache_dir), s);
    checkBridge(s, bridge);
    std::cerr << "  " << bridge.getModeCount() << " modes, " << bridge.frequency_hz[0] << " to "
              << bridge.frequency_hz[bridge.getModeCount() - 1] << " Hz\n";
    Results r;
    try {
        r = runMonolithic(train, bridge, s.run, [](double t, double t_end) {
            std::fprintf(stderr, "\r  t = %.2f of %.2f s", t, t_end);
        });
    } catch (const SimulationDiverged& e) {
        std::cerr << "\ntrainbridge run: " << e.what() << "; nothing written\n";
        throw CommandFailed{3};
    } catch (const std::invalid_argument& e) {
        throw InputError(s.file, s.findLine("solver.integrator"), e.what());
    }
    writeRunOutputs(r, bridge, s, o.output_dir);
    std::cerr << "\r  simulated " << r.time_s[r.time_s.size() - 1] << " s in " << r.wall_time_s
              << " s of wall time; results in " << o.output_dir << "/\n";
}

}  // namespace

void addRunCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "run", "Simulate a train crossing a bridge (monolithic Simbody solver)");
    auto o = std::make_shared<Options>();
    cmd->add_option("scenario", o->scenario,
                    "Scenario file (TOML); without one, the embedded default "
                    "(ETR500Y at 288 km/h over the Sesia viaduct)");
    cmd->add_option("-o,--output", o->output_dir, "Output directory (default out)");
    cmd->callback([o] { run(*o); });
}

}  // namespace tb::cli
