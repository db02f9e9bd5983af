#include "cli/commands.h"

#include "cli/option_checks.h"
#include "common/units.h"
#include "io/output_set.h"
#include "output/compare_outputs.h"
#include "output/run_outputs.h"
#include "scenario/scenario_bridge.h"
#include "scenario/scenario_run.h"
#include "scenario/scenario_track.h"
#include "vehicle/consist.h"

#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string scenario, output_dir = "out/compare";
};

void compare(const Options& o) {
    Scenario s = readScenarioOrDefault(o.scenario);
    const Train train = readTrain(s.train_file);
    std::cerr << "trainbridge compare: " << s.file << "\n  " << train.name << " at " << msToKmh(s.run.placement.speed_m_s)
              << " km/h over " << s.bridge_file << "\n";
    const ModalBridge bridge = loadScenarioBridge(s);
    // One profile for every solver with vehicles.
    s.run.irregularity = makeScenarioIrregularity(s, train, bridge, s.run.placement.speed_m_s);
    std::cerr << "  track: " << describeIrregularity(s.irregularity) << "\n";
    std::vector<Results> runs;
    for (const NamedValue<SolverKind>& solver : kSolverNames) {
        const Scenario run = makeSolverScenario(s, solver.value);
        std::cerr << "  " << solver.name << (s.run.irregularity && !run.run.irregularity ? " (smooth rails: no vehicles)" : "")
                  << "\n";
        runs.push_back(runScenarioSolver(run, solver.value, train, bridge, "compare"));
        std::cerr << "\r  " << solver.name << ": " << runs.back().wall_time_s << " s of wall time\n";
    }
    OutputSet out(o.output_dir);
    writeCompareOutputs(runs, bridge, s.output, s.file, out.getDir());
    if (s.run.irregularity) writeIrregularity(*s.run.irregularity, out.getDir());
    out.commit();
    std::cerr << "  results in " << o.output_dir << "/compare.json\n";
}

}  // namespace

void addCompareCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "compare", "Run the " + listNames(kSolverNames, "", " and ") + " solvers on one scenario and compare them");
    auto o = std::make_shared<Options>();
    cmd->add_option("scenario", o->scenario, "Scenario file (TOML); without one, the embedded default");
    cmd->add_option("-o,--output", o->output_dir, "Output directory (default out/compare)")->check(kNonEmptyPath);
    cmd->callback([o] { compare(*o); });
}

}  // namespace tb::cli
