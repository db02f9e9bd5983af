// A campaign made ready to run: its bridges' modes (EN's rule or the base's
// request, with the campaign's damping), its trains, and the list of cases,
// bridge by bridge, train by train, speed by speed, each with a key that
// hashes everything its result depends on (the modes as used, the train's
// files, the solver, the speed, the run settings, the outputs), so that a
// stored result is reused exactly while its inputs are unchanged.
#pragma once

#include "bridge/modal_bridge.h"
#include "campaign/campaign.h"
#include "vehicle/consist.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tb {

class IrregularityProfile;

struct CampaignCase {
    int bridge = 0, train = 0;
    double speed_kmh = 0;
    nlohmann::json definition;  // what the result depends on
    std::string key;            // 16 hex digits, a hash of the definition
    // The simulated time: what a case costs, to hand out the longest first
    // (so that no core is left with a long case at the end).
    double simulated_s = 0;
};

struct PlannedBridge {
    ModalBridge modal;   // modes and damping as the cases with vehicles use them
    // The moving-load cases': with EN's damping on a short span, plus eq.
    // (6.13)'s interaction damping, which stands in for the vehicles they lack.
    ModalBridge moving_load_modal;
    double interaction_damping_ratio = 0;
    Scenario scenario;   // the base, with this bridge and its outputs
    double fmax_hz = 0;  // EN's cutoff, 0 when the modes were given

    const ModalBridge& getModal(SolverKind solver) const {
        return solver == SolverKind::MovingLoad ? moving_load_modal : modal;
    }
};

struct PlannedTrain {
    Train train;
    std::string name;
    SolverKind solver = SolverKind::MovingLoad;
    std::string inputs_hash;  // of its files
};

struct CampaignPlan {
    Campaign campaign;
    std::vector<PlannedBridge> bridges;
    std::vector<PlannedTrain> trains;
    // [bridge][train]: the base scenario's irregularity, made once for the
    // fastest speed as a sweep makes it; null on smooth rails.
    std::vector<std::vector<std::shared_ptr<const IrregularityProfile>>> irregularity;
    std::vector<CampaignCase> cases;
};

// The bridge's modes as the campaign asks for them (Table 6.6's damping,
// without eq. 6.13's), as a modal file's text
// (bridge/modal_bridge.h): the expensive step, done once and shared as text,
// bit for bit. InputError names the campaign's line for an output the
// bridge lacks; fmax_hz gets EN's cutoff (0 when the modes were given).
std::string loadCampaignBridgeText(const Campaign& c, int bridge, double* fmax_hz = nullptr);

// The rest from the bridges' texts: trains read and checked against their
// solvers, outputs checked, the cases listed. InputError before any case runs.
CampaignPlan planCampaign(Campaign c, const std::vector<std::string>& bridge_texts,
                          const std::vector<double>& fmax_hz);

}  // namespace tb
