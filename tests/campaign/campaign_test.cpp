// Campaigns through the library: EN's resonance rule (v = n0 D / i) found
// by a sweep of HSLM trains over a 5 Hz beam, the static influence-line
// response of a whole HSLM train against the beam's closed form, and the
// reader's errors.
#include "campaign/campaign.h"
#include "campaign/campaign_runner.h"
#include "io/input_error.h"
#include "output/campaign_outputs.h"
#include "test_paths.h"
#include "vehicle/consist.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <fstream>

namespace tb {
namespace {

constexpr double kSpan = 20, kEI = 2.4317e10;  // beam_5hz.toml

struct Ran {
    CampaignPlan plan;
    nlohmann::json summary;
    std::vector<nlohmann::json> records;
};

CampaignPlan planTestCampaign(const std::string& file) {
    const Campaign c = readCampaign(test::getTestData("campaign/" + file));
    std::vector<std::string> texts;
    std::vector<double> fmax;
    for (size_t b = 0; b < c.bridges.size(); ++b) {
        fmax.push_back(0);
        texts.push_back(loadCampaignBridgeText(c, b, &fmax.back()));
    }
    return planCampaign(c, texts, fmax);
}

// `spoil` may break the plan before the cases run.
Ran runTestCampaign(const std::string& file, const std::function<void(CampaignPlan&)>& spoil = {}) {
    Ran r;
    r.plan = planTestCampaign(file);
    if (spoil) spoil(r.plan);
    r.records = runCampaign(r.plan, CaseStore(test::getTestDir()), 2, {});
    r.summary = summariseCampaign(r.plan, r.records);
    return r;
}

TEST(Campaign, HslmResonanceIsWhereTheStandardsRulePutsIt) {
    const Ran r = runTestCampaign("hslm_beam.toml");
    const nlohmann::json& b = r.summary["bridges"][0];
    EXPECT_EQ(r.summary["cases"]["ok"], r.plan.cases.size());
    EXPECT_NEAR(b["fundamental_mode"]["frequency_hz"].get<double>(), 5.0, 1e-3);
    EXPECT_EQ(b["modes"], 3);  // 5, 20 and 45 Hz: up to n3 = 45 Hz
    // Table 6.6 for every case; eq. (6.13)'s interaction damping for the moving loads alone,
    // which lack the vehicles it stands in for.
    EXPECT_NEAR(b["damping_ratio"].get<double>(), 0.005, 1e-12);
    EXPECT_NEAR(b["interaction_damping_ratio"].get<double>(), calcInteractionDampingRatio(kSpan), 1e-12);
    EXPECT_GT(calcInteractionDampingRatio(kSpan), 0.002);
    const PlannedBridge& pb = r.plan.bridges[0];
    EXPECT_NEAR(pb.getModal(SolverKind::MovingLoad).damping_ratio.minCoeff(), 0.005 + calcInteractionDampingRatio(kSpan), 1e-12);
    EXPECT_NEAR(pb.getModal(SolverKind::Monolithic).damping_ratio.maxCoeff(), 0.005, 1e-12);
    const std::vector<double>& speeds = r.plan.campaign.speeds_kmh;
    const double step = speeds[1] - speeds[0];
    int checked = 0;
    for (const nlohmann::json& c : b["critical_speeds"]) {
        const double v = c["speed_kmh"].get<double>();
        EXPECT_NEAR(v, 3.6 * 5.0 * c["regular_spacing_m"].get<double>() / c["i"].get<int>(), 0.01);
        if (v < speeds.front() + 3 * step || v > speeds.back() - 3 * step) continue;
        // The peak acceleration within three steps either side lies at the nearest speed to v.
        double best = -1, best_speed = 0;
        for (size_t i = 0; i < r.plan.cases.size(); ++i) {
            const CampaignCase& k = r.plan.cases[i];
            if (r.plan.trains[k.train].name != c["train"] || std::abs(k.speed_kmh - v) > 3 * step) continue;
            const double a = r.records[i]["summary"]["points"]["midspan"]["max_abs_acceleration_mps2"].get<double>();
            if (a > best) best = a, best_speed = k.speed_kmh;
        }
        EXPECT_LE(std::abs(best_speed - v), step) << c.dump();
        ++checked;
    }
    EXPECT_GE(checked, 3);  // A1 at 324 km/h, A5 at 396, A10 at 243 (i = 2)
    // The first-order resonances govern their trains.
    for (const char* train : {"HSLM-A1", "HSLM-A5"}) {
        const double critical = 3.6 * 5.0 * (std::string(train) == "HSLM-A1" ? 18 : 22);
        EXPECT_NEAR(b["points"]["midspan"]["trains"][train]["max_abs_acceleration_mps2"]["speed_kmh"].get<double>(),
                    critical, step) << train;
    }
}

// Midspan deflection of the beam under a load P at b from a support.
double calcMidspanDeflection(double P, double b) {
    if (b <= 0 || b >= kSpan) return 0;
    const double a = std::min(b, kSpan - b);
    return P * a * (3 * kSpan * kSpan - 4 * a * a) / (48 * kEI);
}

TEST(Campaign, StaticResponseIsTheBeamsInfluenceLine) {
    const Ran r = runTestCampaign("hslm_beam.toml");
    for (const PlannedTrain& t : r.plan.trains) {
        // The whole train at every centimetre, by the closed form.
        double peak = 0;
        for (double front = 0; front < kSpan + t.train.calcLength(); front += 0.01) {
            double w = 0;
            for (const AxleLoad& a : t.train.axle_loads)
                w += calcMidspanDeflection(a.static_load_N, front - a.distance_from_front_m);
            peak = std::max(peak, w);
        }
        const nlohmann::json& tj = r.summary["bridges"][0]["points"]["midspan"]["trains"][t.name];
        // Three modes (5, 20, 45 Hz) miss 0.2% of a point load's deflection.
        EXPECT_NEAR(tj["max_abs_static_displacement_m"].get<double>() / peak, 1, 5e-3) << t.name;
        EXPECT_DOUBLE_EQ(tj["phi_prime_dyn"].get<double>(),
                         tj["max_abs_displacement_m"]["value"].get<double>() /
                                 tj["max_abs_static_displacement_m"].get<double>() - 1);
    }
}

TEST(Campaign, ACaseThatFailsIsCountedAndTheOthersGoOn) {
    // One train's cases given to a solver that cannot run a train of axle
    // loads (the reader refuses this; here the plan is broken after it).
    const Ran r = runTestCampaign("hslm_beam.toml", [](CampaignPlan& p) { p.trains[1].solver = SolverKind::Staggered; });
    const int per_train = r.plan.campaign.speeds_kmh.size();
    EXPECT_EQ(r.summary["cases"]["failed"], per_train);
    EXPECT_EQ(r.summary["cases"]["ok"], 2 * per_train);
    for (size_t i = 0; i < r.plan.cases.size(); ++i)
        if (r.plan.cases[i].train == 1) {
            EXPECT_EQ(r.records[i]["status"], "failed");
            EXPECT_NE(r.records[i]["reason"].get<std::string>().find("only the moving-load solver runs it"),
                      std::string::npos) << r.records[i]["reason"];
        }
    const nlohmann::json& b = r.summary["bridges"][0];
    EXPECT_EQ(b["unfinished_cases"], per_train);
    EXPECT_FALSE(b["passes"].get<bool>());  // the check is incomplete
    EXPECT_FALSE(b["points"]["midspan"]["trains"].contains("HSLM-A5"));
    EXPECT_TRUE(b["points"]["midspan"]["trains"].contains("HSLM-A10"));
}

TEST(Campaign, AVehicleTrainRunsWithItsSolverAndReportsItsCarBodies) {
    const Ran r = runTestCampaign("etr500y_beam.toml");
    ASSERT_EQ(r.summary["cases"]["ok"], 3) << r.summary["cases"];
    const nlohmann::json& v = r.summary["bridges"][0]["vehicles"]["ETR500Y"];
    EXPECT_GT(v["max_abs_carbody_vertical_acceleration_mps2"]["value"].get<double>(), 0);
    EXPECT_TRUE(v["peak_floor_vertical_acceleration_mps2"].contains("en1990_comfort_level"));
    EXPECT_EQ(r.summary["bridges"][0]["limits"]["deck_acceleration_checked_on"], "max_abs_acceleration_filtered_mps2");
}

}  // namespace
}  // namespace tb
