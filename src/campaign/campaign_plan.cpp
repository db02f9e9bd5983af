#include "campaign/campaign_plan.h"

#include "bridge/bridge_file.h"
#include "bridge/bridge_loader.h"
#include "common/hash.h"
#include "common/units.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "scenario/default_scenario.h"
#include "scenario/scenario_bridge.h"
#include "scenario/scenario_track.h"
#include "solvers/critical_speed.h"

#include <algorithm>
#include <cstdio>

namespace tb {
namespace {

// The record format of a stored case: part of every key, so that a new
// format recomputes rather than misreads.
constexpr int kCaseFormat = 1;

// The base scenario as one bridge's cases use it: errors name the campaign's lines.
Scenario makeBridgeScenario(const Campaign& c, const CampaignBridge& b) {
    Scenario s = c.base;
    s.file = c.file;
    s.bridge_file = b.file;
    s.output = b.output;
    s.key_lines = b.key_lines;
    return s;
}

}  // namespace

std::string loadCampaignBridgeText(const Campaign& c, int index, double* fmax_hz) {
    const CampaignBridge& cb = c.bridges[index];
    Scenario s = makeBridgeScenario(c, cb);
    double cutoff = 0;
    if (c.en1991_modes) {
        // n0 is the fundamental vertical mode (the first point's dominant
        // one), found among the modes up to at least 30 Hz; n3 the third.
        auto findCutoff = [&](const ModalBridge& b) {
            const int n0 = findDominantMode(b, b.findOutput(cb.output.points.front()));
            Eigen::VectorXd f = b.frequency_hz.head(std::min(3, b.getModeCount()));
            f[0] = b.frequency_hz[n0];
            return calcModeCutoff_hz(f);
        };
        ModeRequest first;
        first.count = 3;
        s.modes = ModeRequest{};
        s.modes.fmax_hz = calcModeCutoff_hz(loadModalBridge(cb.file, first, s.cache_dir).frequency_hz);
        ModalBridge b = loadModalBridge(cb.file, s.modes, s.cache_dir);
        const std::string& name = cb.output.points.front();
        const RecoveryRow* point = b.lookupOutput(name);
        if (!point)
            throw InputError(c.file, s.findLine("output.points"),
                             "[[bridges]] points: the bridge " + cb.file + " has no output '" + name + "'");
        if (point->quantity != "displacement")
            throw InputError(c.file, s.findLine("output.points"), "[[bridges]] points: '" + name + "' of " + cb.file +
                                                                      " is a " + point->quantity + ", not a displacement");
        cutoff = std::max(s.modes.fmax_hz, findCutoff(b));
        s.modes.fmax_hz = cutoff;
        // A file that carries its own modes must reach the cutoff: a model is solved up to it.
        const double highest = b.frequency_hz[b.getModeCount() - 1];
        if (findBridgeFileKind(cb.file) != BridgeFileKind::CompositeViaduct && highest < cutoff) {
            char what[200];
            std::snprintf(what, sizeof what, ": its modes stop at %.4g Hz, below EN's %.4g Hz (max(30 Hz, 1.5 n0, n3))",
                          highest, cutoff);
            throw InputError(c.file, cb.line,
                             "[[bridges]] " + cb.name + what + ": give the file more modes, or modes = N");
        }
    }
    if (c.en1991_damping) s.damping_ratio = {calcTable66DampingRatio(cb.type, cb.span_m)};
    if (fmax_hz) *fmax_hz = cutoff;
    return formatModalText(loadScenarioBridge(s));
}

CampaignPlan planCampaign(Campaign c, const std::vector<std::string>& bridge_texts,
                          const std::vector<double>& fmax_hz) {
    CampaignPlan plan;
    const double fastest_m_s = kmhToMs(c.speeds_kmh.back());
    for (size_t b = 0; b < c.bridges.size(); ++b) {
        PlannedBridge p;
        p.modal = parseModalText(bridge_texts[b], c.bridges[b].file);
        p.scenario = makeBridgeScenario(c, c.bridges[b]);
        p.fmax_hz = fmax_hz[b];
        p.interaction_damping_ratio = c.en1991_damping ? calcInteractionDampingRatio(c.bridges[b].span_m) : 0;
        p.moving_load_modal = p.modal;
        p.moving_load_modal.damping_ratio.array() += p.interaction_damping_ratio;
        if (p.scenario.irregularity.isOn() && c.base.findLine("approach_m") == 0)
            p.scenario.run.placement.front_x0_m = -calcDefaultApproach_m(p.scenario.irregularity, fastest_m_s);
        plan.bridges.push_back(std::move(p));
    }
    for (const CampaignTrain& ct : c.trains) {
        PlannedTrain t;
        t.train = readTrain(ct.file);
        t.name = ct.name.empty() ? t.train.name : ct.name;
        t.solver = ct.solver;
        if (!t.train.hasVehicles() && t.solver != SolverKind::MovingLoad)
            throw InputError(c.file, ct.line, t.name + " is a train of axle loads, without vehicles: only the "
                                                       "moving-load solver runs it (solver = \"moving-load\")");
        if (t.solver == SolverKind::MovingLoad && c.base.irregularity.isOn())
            throw InputError(c.file, ct.line, t.name + ": the moving-load model has no vehicles to feel the base "
                                                       "scenario's [irregularity]");
        for (const PlannedTrain& other : plan.trains)
            if (other.name == t.name)
                throw InputError(c.file, ct.line, "a second train named '" + t.name + "' (give each a name)");
        std::string inputs = readInputText(ct.file, "the train");
        for (const VehicleType& type : t.train.types) inputs += readInputText(type.file, "the vehicle");
        t.inputs_hash = hashText(inputs);
        plan.trains.push_back(std::move(t));
    }
    plan.irregularity.resize(c.bridges.size());
    for (size_t b = 0; b < c.bridges.size(); ++b)
        for (const PlannedTrain& t : plan.trains)
            plan.irregularity[b].push_back(
                t.solver == SolverKind::MovingLoad
                    ? nullptr
                    : makeScenarioIrregularity(plan.bridges[b].scenario, t.train, plan.bridges[b].modal, fastest_m_s));

    // A measured profile's samples, and the fastest speed the profiles and the approach are made for.
    const std::string settings_hash =
        hashText(c.base.text + (c.base.irregularity.profile_file.empty() ? "" : readInputText(c.base.irregularity.profile_file, "the irregularity profile")));
    const bool irregular = c.base.irregularity.isOn();
    for (size_t b = 0; b < c.bridges.size(); ++b) {
        const std::string modes_hash = hashText(bridge_texts[b]);
        const OutputSettings& o = c.bridges[b].output;
        const nlohmann::json outputs = {{"points", o.points},
                                        {"strains", o.strains},
                                        {"studs", o.studs},
                                        {"lowpass_hz", o.lowpass_hz},
                                        {"vertical_weighting", static_cast<int>(o.vertical_weighting)}};
        for (size_t t = 0; t < plan.trains.size(); ++t)
            for (double v : c.speeds_kmh) {
                CampaignCase k;
                k.bridge = b;
                k.train = t;
                k.speed_kmh = v;
                k.definition = {{"format", kCaseFormat},
                                {"bridge", c.bridges[b].name},
                                {"bridge_modes", modes_hash},
                                {"train", plan.trains[t].name},
                                {"train_inputs", plan.trains[t].inputs_hash},
                                {"solver", getSolverName(plan.trains[t].solver)},
                                {"speed_kmh", v},
                                {"interaction_damping_ratio",
                                 plan.trains[t].solver == SolverKind::MovingLoad
                                     ? plan.bridges[b].interaction_damping_ratio : 0.0},
                                {"run_settings", settings_hash},
                                {"fastest_kmh", irregular ? nlohmann::json(c.speeds_kmh.back()) : nlohmann::json()},
                                {"program", kProgramVersion},
                                {"outputs", outputs}};
                k.key = hashText(k.definition.dump());
                RunSettings run = plan.bridges[b].scenario.run;
                run.placement.speed_m_s = kmhToMs(v);
                k.simulated_s = calcEndTime(run, plan.trains[t].train.calcLastAxleOffset(), plan.bridges[b].modal.length_m);
                plan.cases.push_back(std::move(k));
            }
    }
    plan.campaign = std::move(c);
    return plan;
}

}  // namespace tb
