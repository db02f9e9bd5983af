#include "cli/commands.h"

#include "cli/option_checks.h"
#include "common/units.h"
#include "io/input_error.h"
#include "io/output_set.h"
#include "output/run_outputs.h"
#include "output/run_vtk_files.h"
#include "scenario/scenario_bridge.h"
#include "scenario/scenario_run.h"
#include "scenario/scenario_track.h"
#include "vehicle/consist.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string scenario, output_dir = "out", solver, vtk_dir;
    double vtk_rate_hz = 50;
};

void run(const Options& o) {
    checkSeparateOutputs("-o", o.output_dir, "--vtk", o.vtk_dir);
    Scenario s = readScenarioOrDefault(o.scenario);
    if (!o.solver.empty()) s.solver = *findNamed(kSolverNames, o.solver);  // checked by addSolverOption
    const Train train = readTrain(s.train_file);
    std::cerr << "trainbridge run: " << s.file << "\n  " << train.name << " at " << msToKmh(s.run.placement.speed_m_s)
              << " km/h over " << s.bridge_file << ", " << getSolverName(s.solver) << " solver\n";
    const ModalBridge bridge = loadScenarioBridge(s);
    std::cerr << "  " << bridge.getModeCount() << " modes, " << bridge.frequency_hz[0] << " to "
              << bridge.frequency_hz[bridge.getModeCount() - 1] << " Hz\n";
    s.run.irregularity = makeScenarioIrregularity(s, train, bridge, s.run.placement.speed_m_s);
    std::cerr << "  track: " << describeIrregularity(s.irregularity) << "\n";
    const Results r = runScenarioSolver(s, s.solver, train, bridge, "run");
    OutputSet out(o.output_dir);
    writeRunOutputs(r, bridge, s.output, out.getDir());
    if (s.run.irregularity) writeIrregularity(*s.run.irregularity, out.getDir());
    if (!o.vtk_dir.empty()) {
        OutputSet vtk(o.vtk_dir);
        writeRunVtkFiles(r, bridge, train, calcTrainLayout(train, bridge, s.run.placement.track), s.run.placement,
                         std::min(o.vtk_rate_hz, r.output_rate_hz), vtk.getDir());
        vtk.commit();
    }
    out.commit();
    std::cerr << "\r  simulated " << r.time_s[r.time_s.size() - 1] << " s in " << r.wall_time_s
              << " s of wall time; results in " << o.output_dir << "/\n";
}

}  // namespace

Results runScenarioSolver(const Scenario& s, SolverKind solver, const Train& train,
                          const ModalBridge& bridge, const char* command) {
    try {
        Results r = runScenario(s, solver, train, bridge, [](double t, double t_end) {
            std::fprintf(stderr, "\r  t = %.2f of %.2f s", t, t_end);
        });
        if (r.unconverged_steps > 0)
            std::cerr << "\n  warning: " << r.unconverged_steps << " of " << r.steps
                      << " steps reached [staggered] max_iterations unconverged (the first at t = "
                      << r.first_unconverged_time_s << " s); results written, see summary.json iterations\n";
        return r;
    } catch (const SimulationDiverged& e) {
        std::cerr << "\nerror: " << command << ", " << getSolverName(solver) << " solver: " << e.what()
                  << "; nothing written\n";
        throw CommandFailed{kExitDiverged};
    }
}

void addRunCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("run", "Simulate a train crossing a bridge");
    auto o = std::make_shared<Options>();
    cmd->add_option("scenario", o->scenario,
                    "Scenario file (TOML); without one, the embedded default "
                    "(ETR500Y at 288 km/h over the Sesia viaduct)");
    cmd->add_option("-o,--output", o->output_dir, "Output directory (default out)")->check(kNonEmptyPath);
    addSolverOption(*cmd, o->solver);
    CLI::Option* vtk = cmd->add_option("--vtk", o->vtk_dir,
                                       "Also write DIR/run.pvd for ParaView: the rails deformed, the wheels and "
                                       "the bodies over time")
                           ->check(kNonEmptyPath);
    cmd->add_option("--vtk-rate", o->vtk_rate_hz, "Frames per second of --vtk (default 50; at most the output rate)")
        ->check(numberIn(0, 1e4, true))
        ->needs(vtk);
    cmd->callback([o] { run(*o); });
}

void addSolverOption(CLI::App& cmd, std::string& solver) {
    cmd.add_option("--solver", solver, listNames(kSolverNames, "") + " (default: the scenario's)")
        ->check(CLI::IsMember(getNames(kSolverNames)));
}

}  // namespace tb::cli
