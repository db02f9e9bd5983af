// The seven-span viaduct end to end (ETR500Y at 288 km/h over the Sesia
// viaduct as measured, 300 modes: bridge/sesia/viaduct-etr500y-288kmh.toml)
// against a reference computed here from the same modal bridge without any dynamics (the quasi-static deflection under the axle loads),
// and the three solvers against each other on it (the study's Sections 4.3
// and 5: interaction effects are small on this stiff bridge).
#include "bridge/bridge_loader.h"
#include "common/units.h"
#include "output/compare_outputs.h"
#include "output/run_outputs.h"
#include "solvers/monolithic_solver.h"
#include "solvers/moving_load_solver.h"
#include "scenario/scenario.h"
#include "scenario/scenario_bridge.h"
#include "solvers/staggered_solver.h"
#include "vehicle/consist.h"
#include "vehicle/linear_model.h"
#include "test_paths.h"
#include "vehicle/static_equilibrium.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace tb {
namespace {

class SesiaViaductJob : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scenario_ = new Scenario(readScenario(test::getSourcePath("bridge/sesia/viaduct-etr500y-288kmh.toml")));
        bridge_ = new ModalBridge(loadModalBridge(scenario_->bridge_file, scenario_->modes,
                                                  test::getModalCacheDir()));
        train_ = new Train(readTrain(scenario_->train_file));
        monolithic_ = new Results(runMonolithic(*train_, *bridge_, scenario_->run));
        RunSettings hertz = scenario_->run;
        hertz.contact.law = ContactLaw::Hertz;
        hertz.integrator.method = IntegratorMethod::RkMerson;  // RK3's stability stops short of the wheelset's hop
        hertz.integrator.accuracy = 1e-4;
        hertz_ = new Results(runMonolithic(*train_, *bridge_, hertz));
        staggered_ = new Results(runStaggered(*train_, *bridge_, scenario_->run));
        moving_load_ = new Results(runMovingLoad(*train_, *bridge_, scenario_->run));
    }
    static void TearDownTestSuite() {
        delete moving_load_;
        delete staggered_;
        delete hertz_;
        delete monolithic_;
        delete train_;
        delete bridge_;
        delete scenario_;
    }
    static Scenario* scenario_;
    static ModalBridge* bridge_;
    static Train* train_;
    static Results *monolithic_, *hertz_, *staggered_, *moving_load_;  // hertz_: monolithic on contact springs
};
Scenario* SesiaViaductJob::scenario_ = nullptr;
ModalBridge* SesiaViaductJob::bridge_ = nullptr;
Train* SesiaViaductJob::train_ = nullptr;
Results* SesiaViaductJob::monolithic_ = nullptr;
Results* SesiaViaductJob::hertz_ = nullptr;
Results* SesiaViaductJob::staggered_ = nullptr;
Results* SesiaViaductJob::moving_load_ = nullptr;

// Peak values of every bridge output named in the scenario, and of the car bodies.
struct Peaks {
    std::map<std::string, double> values;
};
Peaks calcPeaks(const Results& r, const ModalBridge& b, const Scenario& s) {
    const BridgeHistories h = calcBridgeHistories(r, b, s.output);
    Peaks p;
    for (const BridgeHistories::Point& q : h.points) {
        p.values[q.name + " displacement"] = q.displacement.cwiseAbs().maxCoeff();
        p.values[q.name + " filtered acceleration"] = q.filtered.cwiseAbs().maxCoeff();
    }
    for (const Series& e : h.strains) p.values[e.column + " strain"] = e.values.cwiseAbs().maxCoeff();
    for (const Series& f : h.studs) p.values[f.column + " force"] = f.values.cwiseAbs().maxCoeff();
    if (r.carbody_vertical_mps2.cols() > 0)
        p.values["car body vertical"] = r.carbody_vertical_mps2.cwiseAbs().maxCoeff();
    return p;
}

// Every peak of `b` within `tolerance` of `a`'s, those whose name contains
// `only` if given; a peak `b` lacks fails, except the car bodies of a moving load.
void expectClose(const Peaks& a, const Peaks& b, double tolerance, const std::string& what,
                 const std::string& only = "") {
    int compared = 0;
    for (const auto& [name, value] : a.values) {
        if (!only.empty() && name.find(only) == std::string::npos) continue;
        if (!b.values.count(name)) {
            EXPECT_EQ(name, "car body vertical") << what << ": no " << name;
            continue;
        }
        const double change = b.values.at(name) / value - 1;
        ::testing::Test::RecordProperty(what + " " + name, std::to_string(change));
        EXPECT_LT(std::abs(change), tolerance) << what << ": " << name << " " << b.values.at(name) << " vs " << value;
        ++compared;
    }
    EXPECT_GT(compared, 0) << what << ": nothing named " << only;
}

TEST_F(SesiaViaductJob, PeakDeflectionIsTheQuasiStaticOneAmplifiedALittle) {
    const Scenario& s = *scenario_;
    const ModalBridge& b = *bridge_;
    const Train& train = *train_;
    const Results& r = *monolithic_;
    const Eigen::RowVectorXd row = b.findOutput("2B08Z").row;
    const double dynamic = (r.q * row.transpose()).cwiseAbs().maxCoeff();

    // Each axle's static load, half on each rail of track 1, as a modal static
    // response q_i = -phi_i(x) P / omega_i^2, summed over the axles at every sample.
    struct Load {
        double behind_m, load_N;
    };
    std::vector<Load> loads;
    const std::vector<Axle> axles = train.findAxles();
    for (const Axle& a : axles) {
        const VehicleSpec& spec = train.types[train.vehicles[a.vehicle].type].spec;
        const std::vector<int> ws = spec.findWheelsets();
        const StaticEquilibrium eq = calcStaticEquilibrium(spec, assembleLinearModel(spec));
        const int k = std::find(ws.begin(), ws.end(), a.wheelset) - ws.begin();
        loads.push_back({a.distance_from_front_m - axles.front().distance_from_front_m, eq.axle_load_N[k]});
    }
    const int left = b.findRailLine("track1_left"), right = b.findRailLine("track1_right");
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    const Eigen::ArrayXd omega2 = (kTwoPi * b.frequency_hz.array()).square();
    double quasi_static = 0;
    for (int k = 0; k < r.time_s.size(); ++k) {
        const double lead = s.run.placement.front_x0_m + r.speed_m_s * r.time_s[k];
        Eigen::RowVectorXd phi_p = Eigen::RowVectorXd::Zero(b.getModeCount());
        for (const Load& l : loads)
            phi_p += 0.5 * l.load_N * (b.calcVerticalShapesAt(left, lead - l.behind_m) +
                                       b.calcVerticalShapesAt(right, lead - l.behind_m));
        const Eigen::RowVectorXd q = -(phi_p.array() / omega2.transpose()).matrix();
        quasi_static = std::max(quasi_static, std::abs(q.dot(row)));
    }
    RecordProperty("dynamic_mm", std::to_string(1e3 * dynamic));
    RecordProperty("quasi_static_mm", std::to_string(1e3 * quasi_static));
    // 288 km/h is 74% of the first resonance (l0 f1 = 26.1 m x 4.14 Hz = 389 km/h):
    // amplified, but far from resonant.
    EXPECT_GT(dynamic / quasi_static, 1.0);
    EXPECT_LT(dynamic / quasi_static, 1.15);
    // The car bodies barely feel it (Fig. 18) and no wheel lifts.
    EXPECT_LT(r.carbody_vertical_mps2.cwiseAbs().maxCoeff(), 0.1);
    EXPECT_EQ(r.lost_contact_samples, 0);
}

TEST_F(SesiaViaductJob, StaggeredAgreesWithMonolithic) {
    // The acceptance: 1% on the displacement at 2B08Z, 3% on the filtered
    // accelerations at 2C06Z and 2C12Z and on the car bodies.
    const Peaks a = calcPeaks(*monolithic_, *bridge_, *scenario_), b = calcPeaks(*staggered_, *bridge_, *scenario_);
    expectClose(a, b, 0.01, "staggered vs monolithic", "2B08Z displacement");
    expectClose(a, b, 0.03, "staggered vs monolithic", "2C06Z filtered");
    expectClose(a, b, 0.03, "staggered vs monolithic", "2C12Z filtered");
    expectClose(a, b, 0.03, "staggered vs monolithic", "car body");
    EXPECT_EQ(staggered_->unconverged_steps, 0);
    EXPECT_EQ(staggered_->lost_contact_samples, 0);
}

// The smallest wheel load over the run, as a fraction of the wheel's static load.
double calcMinWheelLoadRatio(const Results& r) {
    double lowest = INFINITY;
    for (int w = 0; w < r.wheel_normal_N.cols(); ++w)
        lowest = std::min(lowest, r.wheel_normal_N.col(w).minCoeff() / r.wheel_static_N[w]);
    return lowest;
}

TEST_F(SesiaViaductJob, PerfectContactTwoWaysAgree) {
    // The default monolithic run (the rail holding the wheelsets) and the
    // staggered scheme make the same assumption by different means (one
    // state vector with the wheelsets' inertia as a moving mass on the modes;
    // Newmark iterations between subsystems): they agree far inside the
    // staggered acceptance, and on the wheel loads.
    const Peaks a = calcPeaks(*monolithic_, *bridge_, *scenario_), b = calcPeaks(*staggered_, *bridge_, *scenario_);
    expectClose(a, b, 0.001, "staggered vs perfect-contact monolithic", "displacement");
    expectClose(a, b, 0.015, "staggered vs perfect-contact monolithic", "filtered");
    expectClose(a, b, 0.002, "staggered vs perfect-contact monolithic", "car body");
    const double rigid = calcMinWheelLoadRatio(*monolithic_), staggered = calcMinWheelLoadRatio(*staggered_);
    RecordProperty("min_wheel_load_ratio perfect-contact monolithic", std::to_string(rigid));
    RecordProperty("min_wheel_load_ratio staggered", std::to_string(staggered));
    // The deepest unloading, 0.9% of the static load, within 5% of itself.
    EXPECT_NEAR((1 - rigid) / (1 - staggered), 1, 0.05);
}

TEST_F(SesiaViaductJob, HertzContactReproducesPerfectContactOnBridgeAndCarBodies) {
    // The 1% on the default contact's perfect-contact limit, on every
    // bridge peak and the car bodies (the wheel loads differ: the wheelset
    // hops on its Hertz spring, driven by the slope kinks of eq. (12) at the
    // rail nodes; docs/coupling.md).
    const Peaks hertz = calcPeaks(*hertz_, *bridge_, *scenario_), rigid = calcPeaks(*monolithic_, *bridge_, *scenario_);
    expectClose(rigid, hertz, 0.01, "hertz vs perfect contact");
    RecordProperty("min_wheel_load_ratio hertz", std::to_string(calcMinWheelLoadRatio(*hertz_)));
    EXPECT_EQ(hertz_->lost_contact_samples, 0);
}

TEST_F(SesiaViaductJob, MovingLoadAgreesWithBothOnTheBridge) {
    const Peaks m = calcPeaks(*monolithic_, *bridge_, *scenario_), s = calcPeaks(*staggered_, *bridge_, *scenario_);
    const Peaks l = calcPeaks(*moving_load_, *bridge_, *scenario_);
    EXPECT_EQ(l.values.count("car body vertical"), 0u);  // no vehicles, no car bodies
    expectClose(m, l, 0.05, "moving load vs monolithic");
    expectClose(s, l, 0.05, "moving load vs staggered");
}

TEST_F(SesiaViaductJob, InteractionShowsInTheFirstBendingBandAsInFig23) {
    // The study's Fig. 23: the interaction model and the moving load differ
    // at 2C12Z by little, at about 4 Hz. Here the first bending family spans
    // 3.43-4.14 Hz; the two interaction solvers differ by much less.
    const nlohmann::json j = compareRuns({*monolithic_, *staggered_, *moving_load_}, *bridge_, scenario_->output, scenario_->file);
    const nlohmann::json& sd = j["spectral_difference"];
    EXPECT_EQ(sd["point"], "2C12Z");
    for (const char* pair : {"moving-load_vs_monolithic", "moving-load_vs_staggered"}) {
        const double f = sd[pair]["peak_frequency_hz"].get<double>();
        RecordProperty(std::string(pair) + " peak_frequency_hz", std::to_string(f));
        RecordProperty(std::string(pair) + " rms_ratio", std::to_string(sd[pair]["rms_ratio"].get<double>()));
        EXPECT_GT(f, 3.3) << pair;
        EXPECT_LT(f, 4.3) << pair;
        EXPECT_LT(sd[pair]["rms_ratio"].get<double>(), 0.15) << pair;
    }
    EXPECT_LT(sd["staggered_vs_monolithic"]["rms_ratio"].get<double>(),
              0.3 * sd["moving-load_vs_monolithic"]["rms_ratio"].get<double>());
}

TEST_F(SesiaViaductJob, StaggeredHalfStepAndTightToleranceChangePeaksLittle) {
    RunSettings half = scenario_->run, tight = scenario_->run;
    half.staggered.step_s = 5e-4;
    tight.staggered.tolerance = 1e-6;
    const Peaks a = calcPeaks(*staggered_, *bridge_, *scenario_);
    const Results h = runStaggered(*train_, *bridge_, half), t = runStaggered(*train_, *bridge_, tight);
    expectClose(a, calcPeaks(h, *bridge_, *scenario_), 0.005, "half step");
    // The default tolerance (1e-3 on the accelerations) is met: tightening it
    // a thousandfold moves no peak by more than 1e-4 (measured 1e-6).
    expectClose(a, calcPeaks(t, *bridge_, *scenario_), 1e-4, "tolerance 1e-6");
    EXPECT_GT(t.iterations, staggered_->iterations);
    EXPECT_EQ(t.unconverged_steps, 0);
}

// The largest relative difference between the peaks of b and a.
double calcWorstChange(const Peaks& a, const Peaks& b) {
    double worst = 0;
    for (const auto& [name, value] : a.values) worst = std::max(worst, std::abs(b.values.at(name) / value - 1));
    return worst;
}

TEST_F(SesiaViaductJob, MovingLoadStepErrorIsSmallAndFallsAsTheSquareOfTheStep) {
    // The loads are linear in time between rail nodes (1 m apart, 12.5 ms at
    // 80 m/s); the kink at a node that falls inside a step is the only error.
    // Against loads sampled every 0.25 ms: the default 2 ms within 1%, 1 ms
    // within a third of that (second order).
    auto runAt = [&](double fraction) {
        RunSettings s = scenario_->run;
        s.moving_load.step_s = fraction / scenario_->run.output_rate_hz;
        return calcPeaks(runMovingLoad(*train_, *bridge_, s), *bridge_, *scenario_);
    };
    const Peaks converged = runAt(0.125), half = runAt(0.5);
    const Peaks defaults = calcPeaks(*moving_load_, *bridge_, *scenario_);
    const double error = calcWorstChange(converged, defaults), error_half = calcWorstChange(converged, half);
    RecordProperty("worst_peak_error_default_step", std::to_string(error));
    RecordProperty("worst_peak_error_half_step", std::to_string(error_half));
    EXPECT_LT(error, 0.01);
    EXPECT_LT(error_half, error / 3);
}

}  // namespace
}  // namespace tb
