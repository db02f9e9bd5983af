// A design-check campaign (EN 1991-2 Section 6.4.6): bridges, trains, a
// range of speeds, the damping and modes to use, the output points and the
// limits; every bridge x train x speed is a case. Read from TOML (keys in
// docs/campaign.md); paths are relative to the campaign file. The run
// settings (approach, free vibration, output rate, each solver's own) come
// from a base scenario, the default job's unless `scenario` names one.
#pragma once

#include "bridge/modal_solver.h"
#include "campaign/en1991_dynamics.h"
#include "scenario/scenario.h"
#include "solvers/solver_kind.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tb {

struct CampaignBridge {
    std::string name, file;  // name: the file's stem unless given
    BridgeType type = BridgeType::SteelComposite;
    double span_m = 0;       // L of Table 6.6 and eq. (6.13)
    TrackType track = TrackType::Ballasted;
    OutputSettings output;   // the base scenario's, with the bridge's points, strains and studs
    int line = 0;            // in the campaign file, for errors found on loading
    // Lines of the keys a bridge's loading can fault ("output.points",
    // "modes", ...), as Scenario::key_lines.
    std::map<std::string, int> key_lines;
};

struct CampaignTrain {
    std::string name, file;
    SolverKind solver = SolverKind::MovingLoad;
    int line = 0;
};

struct Campaign {
    std::string file, name;
    Scenario base;  // its text is part of every case's key
    std::vector<CampaignBridge> bridges;
    std::vector<CampaignTrain> trains;
    std::vector<double> speeds_kmh;  // ascending
    // Damping: Table 6.6 with eq. (6.13) by each bridge's type and span, or
    // the base scenario's damping_ratio (which `damping_ratio` sets).
    bool en1991_damping = true;
    // Modes: EN's rule (calcModeCutoff_hz), or the base scenario's request
    // (which `modes` or `fmax_hz` sets).
    bool en1991_modes = true;
    // Limits; the deck acceleration defaults to each bridge's track type's.
    std::optional<double> deck_acceleration_limit_mps2, deflection_limit_m;

    int getCaseCount() const { return bridges.size() * trains.size() * speeds_kmh.size(); }
};

// The speeds from `from` to `to` (included, to 1e-9 of a step) by `step`,
// and their count; at most kMaxSpeeds in a campaign.
inline constexpr int kMaxSpeeds = 10000;
double countSpeeds(double from_kmh, double to_kmh, double step_kmh);
std::vector<double> makeSpeeds(double from_kmh, double to_kmh, double step_kmh);

// The HSLM-A trains of EN 1991-2 (A1 ... A10) as shipped: vehicles/hslm_a1.toml ...
std::string findHslmTrainFile(int number);

// Throws InputError naming the file, the line and the key.
Campaign readCampaign(const std::string& path);

// A sweep: the scenario's train over its bridge at each speed, with its own
// modes, damping and outputs.
Campaign makeSweepCampaign(const Scenario& s, const std::vector<double>& speeds_kmh);

}  // namespace tb
