// Each subcommand registers itself on the CLI11 app; its callback does the work.
#pragma once

#include "bridge/modal_bridge.h"
#include "campaign/campaign_plan.h"
#include "cli/exit_codes.h"
#include "scenario/scenario.h"
#include "solvers/results.h"
#include "vehicle/consist.h"

#include <CLI/CLI.hpp>

namespace tb::cli {

// Thrown by a command that ends with this exit code: it has said what went
// wrong, or `message` says it (printed after "error: ").
struct CommandFailed {
    int exit_code;  // cli/exit_codes.h
    std::string message = {};
};

void addRunCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addVehicleModesCommand(CLI::App& app);
void addTrainInfoCommand(CLI::App& app);
void addBridgeModesCommand(CLI::App& app);
void addOmaCommand(CLI::App& app);
void addAmbientCommand(CLI::App& app);
void addComfortCommand(CLI::App& app);
void addIrregularityCommand(CLI::App& app);
void addCampaignCommand(CLI::App& app);

// One solver on a scenario, with a progress line; a diverging run says why
// and ends the command with exit code 3.
Results runScenarioSolver(const Scenario& s, SolverKind solver, const Train& train,
                          const ModalBridge& bridge, const char* command);

// The most cases a campaign or sweep runs at once (-j, Python's jobs).
inline constexpr int kMaxJobs = 1024;

// A campaign's bridges loaded and its cases listed, with a line per bridge.
CampaignPlan prepareCampaign(const Campaign& c);
// Every case's record, those missing from DIR/cases run on `threads`
// threads (0: every core), with a progress line.
std::vector<nlohmann::json> runCampaignCases(const CampaignPlan& plan, const std::string& dir, int threads);

// A sweep's speeds, from from_kmh to to_kmh by step_kmh (each above 0 up to
// kMaxSpeed_kmh, at most kMaxSpeeds of them); CommandFailed (bad input) says
// which is wrong.
std::vector<double> planSweepSpeeds(double from_kmh, double to_kmh, double step_kmh);
// The scenario at every speed (ascending): a campaign of one train over one
// bridge, its cases run on `threads` threads (0: every core) and kept in
// DIR/cases, so that a sweep stopped halfway resumes. What sweep.json holds;
// a speed that fails or diverges ends it with CommandFailed saying which.
nlohmann::json runSweep(const Scenario& s, const std::vector<double>& speeds, const std::string& dir, int threads);

// The --solver option of run and sweep, checked against the solvers' names.
void addSolverOption(CLI::App& cmd, std::string& solver);

}  // namespace tb::cli
