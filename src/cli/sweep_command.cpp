#include "cli/commands.h"

#include "cli/option_checks.h"
#include "common/format_number.h"
#include "common/units.h"
#include "io/output_set.h"
#include "output/sweep_outputs.h"
#include "scenario/scenario_track.h"
#include "solvers/critical_speed.h"
#include "solvers/run_settings.h"
#include "vehicle/consist.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string scenario, output_dir = "out/sweep", solver;
    int threads = 0;                                    // 0: every core
    double from_kmh = 250, to_kmh = 400, step_kmh = 5;  // the study's Fig. 21
};

void sweep(const Options& o) {
    Scenario s = readScenarioOrDefault(o.scenario);
    if (!o.solver.empty()) s.solver = *findNamed(kSolverNames, o.solver);  // checked by addSolverOption
    const std::vector<double> speeds = planSweepSpeeds(o.from_kmh, o.to_kmh, o.step_kmh);
    std::cerr << "trainbridge sweep: " << s.file << "\n  " << s.train_file << " over " << s.bridge_file << ", "
              << getSolverName(s.solver) << " solver, " << speeds.size() << " speeds from " << speeds.front() << " to "
              << speeds.back() << " km/h\n";
    std::cerr << "  track: " << describeIrregularity(s.irregularity) << "\n";
    const nlohmann::json j = runSweep(s, speeds, o.output_dir, o.threads);
    OutputSet out(o.output_dir);
    writeSweepOutputs(j, out.getDir());
    out.commit();
    std::cerr << "  largest " << j["resonance"]["point"].get<std::string>() << " displacement at "
              << j["resonance"]["speed_kmh"].get<double>() << " km/h; results in " << o.output_dir << "/sweep.json\n";
    // The study's eq. (14) beside the sweep's own resonance.
    std::fprintf(stderr, "  critical speeds v = l0 f / i (eq. 14, l0 = %.4g m) in the range:\n",
                 j["regular_spacing_m"].get<double>());
    for (const nlohmann::json& c : j["critical_speeds"])
        std::fprintf(stderr, "    %6.1f km/h: mode %d (%s) at %.3f Hz, i = %d\n", c["speed_kmh"].get<double>(),
                     c["mode"].get<int>(), c["description"].get<std::string>().c_str(), c["frequency_hz"].get<double>(),
                     c["i"].get<int>());
}

}  // namespace

std::vector<double> planSweepSpeeds(double from_kmh, double to_kmh, double step_kmh) {
    for (const auto& [name, v] : {std::pair{"from_kmh", from_kmh}, {"to_kmh", to_kmh}, {"step_kmh", step_kmh}})
        if (!(v > 0 && v <= kMaxSpeed_kmh))
            throw CommandFailed{kExitBadInput, std::string(name) + " " + formatNumber(v) +
                                                   ": expected a speed above 0 up to " +
                                                   formatNumber(kMaxSpeed_kmh) + " km/h"};
    if (to_kmh < from_kmh)
        throw CommandFailed{kExitBadInput, "the last speed " + formatNumber(to_kmh) + " km/h is below the first, " +
                                               formatNumber(from_kmh) + " km/h"};
    const double count = countSpeeds(from_kmh, to_kmh, step_kmh);
    if (count > kMaxSpeeds)
        throw CommandFailed{kExitBadInput, std::to_string(static_cast<long>(count)) + " speeds; at most " +
                                               std::to_string(kMaxSpeeds)};
    return makeSpeeds(from_kmh, to_kmh, step_kmh);
}

nlohmann::json runSweep(const Scenario& s, const std::vector<double>& speeds, const std::string& dir, int threads) {
    const CampaignPlan plan = prepareCampaign(makeSweepCampaign(s, speeds));
    const std::vector<nlohmann::json> records = runCampaignCases(plan, dir, threads);
    std::vector<nlohmann::json> summaries;
    const std::string& point = s.output.points.front();
    for (size_t k = 0; k < records.size(); ++k) {
        // A speed the scenario cannot run is bad input, a run that diverged exit 3, a fault a bug.
        const std::string status = records[k]["status"];
        if (status != "ok")
            throw CommandFailed{status == "failed" ? kExitBadInput : status == "diverged" ? kExitDiverged : kExitInternalError,
                                "sweep at " + formatNumber(speeds[k]) + " km/h " + status + ": " +
                                    records[k]["reason"].get<std::string>() +
                                    "; sweep.json not written (the speeds that ran are kept in " + dir + "/cases)"};
        summaries.push_back(records[k]["summary"]);
        std::fprintf(stderr, "  %6.1f km/h: %s %.4g mm (%.2f s)\n", speeds[k], point.c_str(),
                     1e3 * summaries.back()["points"][point]["max_abs_displacement_m"].get<double>(),
                     summaries.back()["wall_time_s"].get<double>());
    }
    const Train& train = plan.trains.front().train;
    const ModalBridge& bridge = plan.bridges.front().modal;
    const double l0 = findRegularSpacing(train);
    return summariseSweep(summaries, point, bridge, l0,
                          findCriticalSpeeds(l0, bridge, kmhToMs(speeds.front()), kmhToMs(speeds.back())));
}

void addSweepCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("sweep",
                                       "Run a scenario over a range of speeds: peak responses and the "
                                       "resonance speed (Fig. 21)");
    auto o = std::make_shared<Options>();
    cmd->add_option("scenario", o->scenario, "Scenario file (TOML); without one, the embedded default");
    cmd->add_option("--from-kmh", o->from_kmh, "First speed (default 250)")->check(numberIn(0, kMaxSpeed_kmh, true));
    cmd->add_option("--to-kmh", o->to_kmh, "Last speed (default 400)")->check(numberIn(0, kMaxSpeed_kmh, true));
    cmd->add_option("--step-kmh", o->step_kmh, "Speed step (default 5)")->check(numberIn(0, kMaxSpeed_kmh, true));
    addSolverOption(*cmd, o->solver);
    cmd->add_option("-j,--jobs", o->threads,
                    "Speeds run at once (default: every core); finished speeds are kept "
                    "in DIR/cases and reused by the same sweep")
        ->check(CLI::Range(1, kMaxJobs));
    cmd->add_option("-o,--output", o->output_dir, "Output directory (default out/sweep)")->check(kNonEmptyPath);
    cmd->callback([o] { sweep(*o); });
}

}  // namespace tb::cli
