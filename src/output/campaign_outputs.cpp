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

// The largest value over the cases' summaries of the vehicles of one case.
double findVehiclePeak(const nlohmann::json& summary, const char* field) {
    double peak = 0;
    for (const nlohmann::json& v : summary["vehicles"]) peak = std::max(peak, v[field].get<double>());
    return peak;
}

nlohmann::json makeEnvelopeEntry(double value, const std::string& train, double speed_kmh) {
    return {{"value", value}, {"train", train}, {"speed_kmh", speed_kmh}};
}

nlohmann::json summariseBridge(const CampaignPlan& plan, int b, const std::vector<nlohmann::json>& records) {
    const Campaign& c = plan.campaign;
    const CampaignBridge& cb = c.bridges[b];
    const PlannedBridge& pb = plan.bridges[b];
    nlohmann::json j;
    j["name"] = cb.name;
    j["file"] = cb.file;
    j["type"] = getNameIn(kBridgeTypeNames, cb.type);
    j["span_m"] = cb.span_m;
    j["track"] = getNameIn(kTrackTypeNames, cb.track);
    j["modes"] = pb.modal.getModeCount();
    j["mode_rule"] = c.en1991_modes ? "EN 1990 A2.4.4.2.1(4)P: up to max(30 Hz, 1.5 n0, n3)" : "given";
    j["fmax_hz"] = c.en1991_modes ? nlohmann::json(pb.fmax_hz) : nlohmann::json();
    j["first_frequency_hz"] = pb.modal.frequency_hz[0];
    j["highest_frequency_hz"] = pb.modal.frequency_hz[pb.modal.getModeCount() - 1];
    j["damping_rule"] = c.en1991_damping ? "EN 1991-2 Table 6.6 with eq. (6.13)" : "given";
    j["damping_ratio"] = pb.modal.damping_ratio.minCoeff() == pb.modal.damping_ratio.maxCoeff()
                             ? nlohmann::json(pb.modal.damping_ratio[0])
                             : nlohmann::json(std::vector<double>(pb.modal.damping_ratio.data(),
                                                                  pb.modal.damping_ratio.data() +
                                                                      pb.modal.damping_ratio.size()));
    const double acc_limit = c.deck_acceleration_limit_mps2.value_or(getDeckAccelerationLimit_mps2(cb.track));
    const char* checked = findCheckedAcceleration(plan);
    j["limits"] = {{"deck_acceleration_mps2", acc_limit},
                   {"deck_acceleration_checked_on", checked},
                   {"deflection_m", c.deflection_limit_m ? nlohmann::json(*c.deflection_limit_m) : nlohmann::json()}};

    // EN's resonance rule, v = n0 D / i: the fundamental vertical mode
    // (the first point's dominant one) excited by loads every D / i.
    const int n0 = findDominantMode(pb.modal, pb.modal.findOutput(cb.output.points.front()));
    j["fundamental_mode"] = {{"mode", n0 + 1},
                             {"frequency_hz", pb.modal.frequency_hz[n0]},
                             {"description", n0 < static_cast<int>(pb.modal.descriptions.size())
                                                 ? pb.modal.descriptions[n0] : ""}};
    j["critical_speeds"] = nlohmann::json::array();
    for (const PlannedTrain& t : plan.trains) {
        const double spacing = findRegularSpacing(t.train);
        for (const CriticalSpeed& s : findCriticalSpeedsOfMode(spacing, pb.modal, n0, kmhToMs(c.speeds_kmh.front()),
                                                               kmhToMs(c.speeds_kmh.back())))
            j["critical_speeds"].push_back({{"train", t.name},
                                            {"regular_spacing_m", spacing},
                                            {"frequency_hz", s.frequency_hz},
                                            {"i", s.i},
                                            {"speed_kmh", msToKmh(s.speed_m_s)}});
    }

    // The static influence-line response of every train at every point.
    std::vector<const RecoveryRow*> rows;
    for (const std::string& p : cb.output.points) rows.push_back(&pb.modal.findOutput(p));
    std::vector<std::vector<double>> statics;  // [train][point]
    for (const PlannedTrain& t : plan.trains)
        statics.push_back(calcPeakStaticResponse(
            pb.modal, findMovingLoads(calcTrainLayout(t.train, pb.modal, pb.scenario.run.placement.track)), rows));

    nlohmann::json governing;
    double worst = -1;
    bool passes = true;
    j["points"] = nlohmann::json::object();
    for (size_t p = 0; p < cb.output.points.size(); ++p) {
        const std::string& point = cb.output.points[p];
        nlohmann::json pj;
        pj["envelope"] = nlohmann::json::object();
        pj["trains"] = nlohmann::json::object();
        nlohmann::json phi;
        for (size_t t = 0; t < plan.trains.size(); ++t) {
            const std::string& train = plan.trains[t].name;
            nlohmann::json tj;
            for (size_t i = 0; i < plan.cases.size(); ++i) {
                const CampaignCase& k = plan.cases[i];
                if (k.bridge != b || k.train != static_cast<int>(t) || records[i]["status"] != "ok") continue;
                const nlohmann::json& peaks = records[i]["summary"]["points"][point];
                for (const char* f : kPointFields) {
                    const double v = peaks[f].get<double>();
                    if (!tj.contains(f) || v > tj[f]["value"].get<double>())
                        tj[f] = {{"value", v}, {"speed_kmh", k.speed_kmh}};
                    if (!pj["envelope"].contains(f) || v > pj["envelope"][f]["value"].get<double>())
                        pj["envelope"][f] = makeEnvelopeEntry(v, train, k.speed_kmh);
                }
            }
            if (tj.is_null()) continue;  // every case of the train failed
            const double dynamic = tj["max_abs_displacement_m"]["value"].get<double>();
            tj["max_abs_static_displacement_m"] = statics[t][p];
            tj["phi_prime_dyn"] = calcDynamicEnhancement(dynamic, statics[t][p]);
            if (phi.is_null() || tj["phi_prime_dyn"].get<double>() > phi["value"].get<double>())
                phi = makeEnvelopeEntry(tj["phi_prime_dyn"].get<double>(), train,
                                        tj["max_abs_displacement_m"]["speed_kmh"].get<double>());
            pj["trains"][train] = tj;
        }
        pj["phi_prime_dyn"] = phi;
        pj["checks"] = nlohmann::json::array();
        auto check = [&](const char* name, const char* field, double limit) {
            if (!pj["envelope"].contains(field)) return;
            const nlohmann::json& e = pj["envelope"][field];
            const double v = e["value"].get<double>();
            nlohmann::json cj = {{"check", name},        {"field", field},
                                 {"limit", limit},       {"value", v},
                                 {"margin", limit - v},  {"utilisation", v / limit},
                                 {"passes", v <= limit}, {"train", e["train"]},
                                 {"speed_kmh", e["speed_kmh"]}};
            passes = passes && v <= limit;
            if (v / limit > worst) {
                worst = v / limit;
                governing = cj;
                governing["point"] = point;
            }
            pj["checks"].push_back(cj);
        };
        check("deck_acceleration", checked, acc_limit);
        if (c.deflection_limit_m) check("deflection", "max_abs_displacement_m", *c.deflection_limit_m);
        j["points"][point] = pj;
    }
    j["governing"] = governing;
    j["passes"] = passes && !governing.is_null();

    // The passengers: each real train's worst car body and floor over the speeds.
    j["vehicles"] = nlohmann::json::object();
    for (size_t i = 0; i < plan.cases.size(); ++i) {
        const CampaignCase& k = plan.cases[i];
        if (k.bridge != b || records[i]["status"] != "ok" || records[i]["summary"]["vehicles"].empty()) continue;
        const nlohmann::json& s = records[i]["summary"];
        nlohmann::json& vj = j["vehicles"][plan.trains[k.train].name];
        const double carbody = findVehiclePeak(s, "max_abs_carbody_vertical_acceleration_mps2");
        const double floor = s["comfort"]["worst_vehicle"]["peak_floor_vertical_acceleration_mps2"].get<double>();
        if (!vj.contains("max_abs_carbody_vertical_acceleration_mps2") ||
            carbody > vj["max_abs_carbody_vertical_acceleration_mps2"]["value"].get<double>())
            vj["max_abs_carbody_vertical_acceleration_mps2"] = {{"value", carbody}, {"speed_kmh", k.speed_kmh}};
        if (!vj.contains("peak_floor_vertical_acceleration_mps2") ||
            floor > vj["peak_floor_vertical_acceleration_mps2"]["value"].get<double>())
            vj["peak_floor_vertical_acceleration_mps2"] = {
                {"value", floor},
                {"speed_kmh", k.speed_kmh},
                {"en1990_comfort_level", s["comfort"]["worst_vehicle"]["en1990_comfort_level"]}};
    }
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
    writeFileAtomically(dir + "/campaign.json", "the campaign's summary",
                        [&](std::ostream& out) { out << summary.dump(2) << "\n"; });
}

}  // namespace tb
