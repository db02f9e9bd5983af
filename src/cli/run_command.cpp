#include "cli/commands.h"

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

void run(const Options& o) {
    const Scenario s = o.scenario.empty() ? readDefaultScenario() : readScenario(o.scenario);
    const Train train = readTrain(s.train_file);
    std::cerr << "trainbridge run: " << s.file << "\n  " << train.name << " at " << s.speed_kmh
              << " km/h over " << s.bridge_file << "\n";
    const ModalBridge bridge = loadScenarioBridge(s);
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
