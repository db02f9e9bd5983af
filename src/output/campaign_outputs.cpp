#include "output/campaign_outputs.h"

#include "coupling/train_wheels.h"
#include "io/atomic_file.h"
#include "solvers/critical_speed.h"
#include "solvers/static_response.h"
#include "common/units.h"

#include <algorithm>
#include <cmath>

namespace tb {
namespace {

// The peaks of each output point a case reports (summary.json's names).
constexpr const char* kPointFields[] = {"max_abs_displacement_m", "max_abs_acceleration_mps2",
                                        "max_abs_acceleration_filtered_mps2"};

// The deck acceleration EN's limit applies to: with EN's modes, the modes'
// own acceleration (they stop at the cutoff); with modes given, the
// acceleration low-passed at [output] lowpass_hz.
const char* findCheckedAcceleration(const CampaignPlan& plan) {
    return plan.campaign.en1991_modes ? "max_abs_acceleration_mps2" : "max_abs_acceleration_filtered_mps2";
}

// The largest value of a field over one case's vehicles.
double findVehiclePeak(const nlohmann::json& summary, const char* field) {
    double peak = 0;
    for (const nlohmann::json& v : summary["vehicles"]) peak = std::max(peak, v[field].get<double>());
    return peak;
}

// entry = {"value", "speed_kmh", extra...} when value beats the entry's (or there is none yet).
void keepLarger(nlohmann::json& entry, double value, double speed_kmh, nlohmann::json extra = nlohmann::json::object()) {
    if (!entry.is_null() && value <= entry["value"].get<double>()) return;
    entry = {{"value", value}, {"speed_kmh", speed_kmh}};
    entry.update(extra);
}

nlohmann::json describeBridge(const CampaignPlan& plan, int b) {
    const Campaign& c = plan.campaign;
    const CampaignBridge& cb = c.bridges[b];
    const PlannedBridge& pb = plan.bridges[b];
    const Eigen::VectorXd& zeta = pb.modal.damping_ratio;
    const double acc_limit = c.deck_acceleration_limit_mps2.value_or(getDeckAccelerationLimit_mps2(cb.track));
    return {{"name", cb.name},
            {"file", cb.file},
            {"type", getNameIn(kBridgeTypeNames, cb.type)},
            {"span_m", cb.span_m},
            {"track", getNameIn(kTrackTypeNames, cb.track)},
            {"modes", pb.modal.getModeCount()},
            {"mode_rule", c.en1991_modes ? "EN 1990 A2.4.4.2.1(4)P: up to max(30 Hz, 1.5 n0, n3)" : "given"},
            {"fmax_hz", c.en1991_modes ? nlohmann::json(pb.fmax_hz) : nlohmann::json()},
            {"first_frequency_hz", pb.modal.frequency_hz[0]},
            {"highest_frequency_hz", pb.modal.frequency_hz[pb.modal.getModeCount() - 1]},
            {"damping_rule", c.en1991_damping ? "EN 1991-2 Table 6.6; moving loads add eq. (6.13)" : "given"},
            {"damping_ratio", zeta.minCoeff() == zeta.maxCoeff()
                                  ? nlohmann::json(zeta[0])
                                  : nlohmann::json(std::vector<double>(zeta.data(), zeta.data() + zeta.size()))},
            {"interaction_damping_ratio", pb.interaction_damping_ratio},
            {"limits",
             {{"deck_acceleration_mps2", acc_limit},
              {"deck_acceleration_checked_on", findCheckedAcceleration(plan)},
              {"deflection_m", c.deflection_limit_m ? nlohmann::json(*c.deflection_limit_m) : nlohmann::json()}}}};
}

// EN's resonance rule, v = n0 D / i: the fundamental vertical mode (the
// first point's dominant one) excited by loads every D / i.
void addCriticalSpeeds(const CampaignPlan& plan, int b, nlohmann::json& j) {
    const PlannedBridge& pb = plan.bridges[b];
    const std::vector<double>& speeds = plan.campaign.speeds_kmh;
    const int n0 = findDominantMode(pb.modal, pb.modal.findOutput(plan.campaign.bridges[b].output.points.front()));
    j["fundamental_mode"] = {{"mode", n0 + 1},
                             {"frequency_hz", pb.modal.frequency_hz[n0]},
                             {"description", n0 < static_cast<int>(pb.modal.descriptions.size())
                                                 ? pb.modal.descriptions[n0] : ""}};
    j["critical_speeds"] = nlohmann::json::array();
    for (const PlannedTrain& t : plan.trains) {
        const double spacing = findRegularSpacing(t.train);
        for (const CriticalSpeed& s :
             findCriticalSpeedsOfMode(spacing, pb.modal, n0, kmhToMs(speeds.front()), kmhToMs(speeds.back())))
            j["critical_speeds"].push_back({{"train", t.name},
                                            {"regular_spacing_m", spacing},
                                            {"frequency_hz", s.frequency_hz},
                                            {"i", s.i},
                                            {"speed_kmh", msToKmh(s.speed_m_s)}});
    }
}

// One output point: the envelope of each peak, each train's peaks and phi'_dyn
// against its static peak (statics: [train]), and the checks against the limits.
nlohmann::json summarisePoint(const CampaignPlan& plan, int b, const std::string& point,
                              const std::vector<double>& statics, const std::vector<nlohmann::json>& records,
                              const nlohmann::json& limits) {
    nlohmann::json pj = {{"envelope", nlohmann::json::object()}, {"trains", nlohmann::json::object()}};
    nlohmann::json phi;
    for (size_t t = 0; t < plan.trains.size(); ++t) {
        const std::string& train = plan.trains[t].name;
        nlohmann::json tj;
        for (size_t i = 0; i < plan.cases.size(); ++i) {
            const CampaignCase& k = plan.cases[i];
            if (k.bridge != b || k.train != static_cast<int>(t) || records[i]["status"] != "ok") continue;
            const nlohmann::json& peaks = records[i]["summary"]["points"][point];
            for (const char* f : kPointFields) {
                keepLarger(tj[f], peaks[f].get<double>(), k.speed_kmh);
                keepLarger(pj["envelope"][f], peaks[f].get<double>(), k.speed_kmh, {{"train", train}});
            }
        }
        if (tj.is_null()) continue;  // every case of the train failed
        tj["max_abs_static_displacement_m"] = statics[t];
        // A point the train cannot deflect statically (at a support) has no factor.
        tj["phi_prime_dyn"] = nlohmann::json();
        if (statics[t] > 0) {
            tj["phi_prime_dyn"] = calcDynamicEnhancement(tj["max_abs_displacement_m"]["value"].get<double>(), statics[t]);
            keepLarger(phi, tj["phi_prime_dyn"].get<double>(), tj["max_abs_displacement_m"]["speed_kmh"].get<double>(),
                       {{"train", train}});
        }
        pj["trains"][train] = tj;
    }
    pj["phi_prime_dyn"] = phi;
    pj["checks"] = nlohmann::json::array();
    auto check = [&](const char* name, const std::string& field, double limit) {
        if (!pj["envelope"].contains(field)) return;
        const nlohmann::json& e = pj["envelope"][field];
        const double v = e["value"].get<double>();
        pj["checks"].push_back({{"check", name},        {"field", field},
                                {"limit", limit},       {"value", v},
                                {"margin", limit - v},  {"utilisation", v / limit},
                                {"passes", v <= limit}, {"train", e["train"]},
                                {"speed_kmh", e["speed_kmh"]}});
    };
    check("deck_acceleration", limits["deck_acceleration_checked_on"].get<std::string>(),
          limits["deck_acceleration_mps2"].get<double>());
    if (!limits["deflection_m"].is_null())
        check("deflection", "max_abs_displacement_m", limits["deflection_m"].get<double>());
    return pj;
}

// The passengers: each real train's worst car body and floor over the speeds.
nlohmann::json summariseVehicles(const CampaignPlan& plan, int b, const std::vector<nlohmann::json>& records) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t i = 0; i < plan.cases.size(); ++i) {
        const CampaignCase& k = plan.cases[i];
        if (k.bridge != b || records[i]["status"] != "ok" || records[i]["summary"]["vehicles"].empty()) continue;
        const nlohmann::json& s = records[i]["summary"];
        const nlohmann::json& worst = s["comfort"]["worst_vehicle"];
        nlohmann::json& vj = j[plan.trains[k.train].name];
        keepLarger(vj["max_abs_carbody_vertical_acceleration_mps2"],
                   findVehiclePeak(s, "max_abs_carbody_vertical_acceleration_mps2"), k.speed_kmh);
        keepLarger(vj["peak_floor_vertical_acceleration_mps2"],
                   worst["peak_floor_vertical_acceleration_mps2"].get<double>(), k.speed_kmh,
                   {{"en1990_comfort_level", worst["en1990_comfort_level"]}});
    }
    return j;
}

nlohmann::json summariseBridge(const CampaignPlan& plan, int b, const std::vector<nlohmann::json>& records) {
    const CampaignBridge& cb = plan.campaign.bridges[b];
    const PlannedBridge& pb = plan.bridges[b];
    nlohmann::json j = describeBridge(plan, b);
    addCriticalSpeeds(plan, b, j);

    // The static influence-line response of every train at every point.
    std::vector<const RecoveryRow*> rows;
    for (const std::string& p : cb.output.points) rows.push_back(&pb.modal.findOutput(p));
    std::vector<std::vector<double>> statics(cb.output.points.size());  // [point][train]
    for (const PlannedTrain& t : plan.trains) {
        const std::vector<double> peaks = calcPeakStaticResponse(
            pb.modal, findMovingLoads(calcTrainLayout(t.train, pb.modal, pb.scenario.run.placement.track)), rows);
        for (size_t p = 0; p < peaks.size(); ++p) statics[p].push_back(peaks[p]);
    }

    j["points"] = nlohmann::json::object();
    nlohmann::json governing;
    bool within = true;
    for (size_t p = 0; p < cb.output.points.size(); ++p) {
        const std::string& point = cb.output.points[p];
        j["points"][point] = summarisePoint(plan, b, point, statics[p], records, j["limits"]);
        for (const nlohmann::json& check : j["points"][point]["checks"]) {
            within = within && check["passes"].get<bool>();
            if (governing.is_null() || check["utilisation"].get<double>() > governing["utilisation"].get<double>()) {
                governing = check;
                governing["point"] = point;
            }
        }
    }
    j["governing"] = governing;
    // A case that did not finish may hide the worst: the check is then incomplete.
    int unfinished = 0;
    for (size_t i = 0; i < plan.cases.size(); ++i)
        unfinished += plan.cases[i].bridge == b && records[i]["status"] != "ok";
    j["unfinished_cases"] = unfinished;
    j["passes"] = within && !governing.is_null() && unfinished == 0;
    j["vehicles"] = summariseVehicles(plan, b, records);
    return j;
}

std::string formatNumber(const nlohmann::json& v) { return v.is_null() ? "" : v.dump(); }

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string formatCell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

}  // namespace

nlohmann::json summariseCampaign(const CampaignPlan& plan, const std::vector<nlohmann::json>& records) {
    nlohmann::json j;
    j["campaign"] = plan.campaign.name;
    j["file"] = plan.campaign.file;
    int ok = 0, diverged = 0, failed = 0;
    for (const nlohmann::json& r : records) {
        const std::string status = r["status"].get<std::string>();
        (status == "ok" ? ok : status == "diverged" ? diverged : failed)++;
    }
    j["cases"] = {{"total", records.size()}, {"ok", ok}, {"diverged", diverged}, {"failed", failed}};
    j["speeds_kmh"] = plan.campaign.speeds_kmh;
    j["trains"] = nlohmann::json::array();
    for (const PlannedTrain& t : plan.trains) {
        const std::vector<Axle> axles = t.train.findAxles();
        j["trains"].push_back({{"name", t.name},
                               {"file", t.train.file},
                               {"solver", getSolverName(t.solver)},
                               {"axles", axles.size()},
                               {"regular_spacing_m", findRegularSpacing(t.train)}});
    }
    j["bridges"] = nlohmann::json::array();
    bool passes = true;
    for (int b = 0; b < static_cast<int>(plan.bridges.size()); ++b) {
        j["bridges"].push_back(summariseBridge(plan, b, records));
        passes = passes && j["bridges"].back()["passes"].get<bool>();
    }
    j["passes"] = passes;
    return j;
}

void writeCampaignOutputs(const CampaignPlan& plan, const std::vector<nlohmann::json>& records,
                          const nlohmann::json& summary, const std::string& dir) {
    std::vector<std::string> points;  // every bridge's, in order, once
    for (const CampaignBridge& b : plan.campaign.bridges)
        for (const std::string& p : b.output.points)
            if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
    writeFileAtomically(dir + "/cases.csv", "the cases", [&](std::ostream& out) {
        out << "case,bridge,train,solver,speed_kmh,status";
        for (const std::string& p : points)
            for (const char* f : kPointFields) out << "," << p << "_" << f;
        out << ",max_abs_carbody_vertical_acceleration_mps2,peak_floor_vertical_acceleration_mps2,"
               "min_wheel_load_ratio,reason\n";
        for (size_t i = 0; i < plan.cases.size(); ++i) {
            const CampaignCase& k = plan.cases[i];
            const nlohmann::json& r = records[i];
            const bool ok = r["status"] == "ok";
            out << i + 1 << "," << formatCell(plan.campaign.bridges[k.bridge].name) << ","
                << formatCell(plan.trains[k.train].name) << "," << getSolverName(plan.trains[k.train].solver) << ","
                << formatNumber(k.speed_kmh) << "," << r["status"].get<std::string>();
            for (const std::string& p : points)
                for (const char* f : kPointFields)
                    out << "," << (ok && r["summary"]["points"].contains(p) ? formatNumber(r["summary"]["points"][p][f]) : "");
            const bool vehicles = ok && !r["summary"]["vehicles"].empty();
            double ratio = 0;
            if (vehicles) {
                ratio = 1e300;
                for (const nlohmann::json& v : r["summary"]["vehicles"])
                    ratio = std::min(ratio, v["min_wheel_load_ratio"].get<double>());
            }
            out << ","
                << (vehicles ? formatNumber(findVehiclePeak(r["summary"], "max_abs_carbody_vertical_acceleration_mps2"))
                             : "")
                << ","
                << (vehicles ? formatNumber(r["summary"]["comfort"]["worst_vehicle"]["peak_floor_vertical_acceleration_mps2"])
                             : "")
                << "," << (vehicles ? formatNumber(ratio) : "") << ","
                << (ok ? "" : formatCell(r.value("reason", ""))) << "\n";
        }
    });
    writeJsonAtomically(dir + "/campaign.json", "the campaign's summary", summary, 2);
}

}  // namespace tb
