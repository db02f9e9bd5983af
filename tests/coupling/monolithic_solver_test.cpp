// The monolithic Simbody solver against references that share none of its
// code: a sprung mass crossing a simply supported beam (Yang & Yau 1997)
// integrated here by fixed-step RK4 on the modal equations, the closed-form
// moving force (Fryba), step refinement and energy conservation.
#include "beam_references.h"
#include "bridge/analytic_bridge.h"
#include "coupling/train_on_bridge.h"
#include "solvers/monolithic_solver.h"
#include "test_paths.h"
#include "vehicle/consist.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tb {
namespace {

RunSettings makeSettings() {
    RunSettings r = makeCrossingSettings();
    r.integrator.accuracy = 1e-7;
    r.integrator.max_step_s = 1e-3;
    return r;
}

TEST(MonolithicSolver, SprungMassOnBeamMatchesPerfectContactReference) {
    // The default contact (Hertz, linearised at the static wheel load) in its
    // perfect-contact limit: Yang & Yau's peak midspan deflection and the
    // vehicle's peak acceleration within 1%.
    const ModalBridge beam = makeBeam();
    const Results r = runMonolithic(readTestTrain("quarter_car_train.toml"), beam, makeSettings());
    const Peaks ours = calcPeaks(r, beam), ref = integrateReference(0);
    expectPeaksNear(ours, ref, 0.01, 0.01);
    // The reference itself: above the static midspan deflection P L^3 / 48 EI
    // (2.21 mm), by the modest dynamic amplification of 100 km/h on this beam.
    const double w_static = kMv * kG * std::pow(kL, 3) / (48 * kEI);
    EXPECT_GT(ref.midspan_m / w_static, 1.0);
    EXPECT_LT(ref.midspan_m / w_static, 1.2);
}

TEST(MonolithicSolver, DampedCarOnAHeavyWheelsetMatchesTheRailFollowingReference) {
    // Hertz contact under a 1000 kg wheelset against the wheel kept on the
    // beam (beam_references.h): the perfect-contact limit with the rail's
    // velocity and the wheel's inertia in play. Rail nodes 3 cm apart: the
    // slope of eq. (12) changes at every node, and passing them at v / dx
    // near the wheelset's hop on its contact (240 Hz) drives it (with 0.125 m
    // nodes, 222 Hz: +4% on the body through the damper; docs/coupling.md).
    const ModalBridge beam = makeBeam(0, 801);
    const Results r = runMonolithic(readTestTrain("damped_quarter_car_train.toml"), beam, makeSettings());
    const Peaks ours = calcPeaks(r, beam), ref = integrateRailFollowingReference(1000, 50e3);
    expectPeaksNear(ours, ref, 0.01, 0.01);
}

TEST(MonolithicSolver, SoftContactSpringMatchesReferenceWithTheSameSpring) {
    // A contact soft enough to matter (2 x 2e6 N/m under a 5 kg wheelset):
    // the same physics integrated independently agrees to 0.5%.
    const ModalBridge beam = makeBeam();
    RunSettings s = makeSettings();
    s.contact.law = "linear";
    s.contact.stiffness_N_m = 2e6;
    const Peaks ours = calcPeaks(runMonolithic(readTestTrain("quarter_car_train.toml"), beam, s), beam);
    const Peaks ref = integrateReference(4e6, 5e-6);
    expectPeaksNear(ours, ref, 0.005, 0.005);
}

TEST(MonolithicSolver, VehicleOnSoftSuspensionIsAMovingForce) {
    // Fryba's undamped moving force (beam_references.h).
    const ModalBridge beam = makeBeam();
    const Results r = runMonolithic(readTestTrain("soft_car_train.toml"), beam, makeSettings());
    const Eigen::VectorXd w = r.q * beam.findOutput("midspan").row.transpose();
    const double P = (kMv + kMw) * kG;
    double peak_ours = 0, peak_ref = 0, worst = 0;
    for (int k = 0; k < r.time_s.size(); ++k) {
        const double t = r.time_s[k];
        const double ref = calcFrybaMidspan(P, kSpeed, t);
        peak_ours = std::max(peak_ours, std::abs(w[k]));
        peak_ref = std::max(peak_ref, std::abs(ref));
        worst = std::max(worst, std::abs(w[k] - ref));
    }
    RecordProperty("peak_ratio", std::to_string(peak_ours / peak_ref));
    RecordProperty("worst_error_of_peak", std::to_string(worst / peak_ref));
    EXPECT_NEAR(peak_ours / peak_ref, 1, 0.005) << peak_ours << " vs " << peak_ref;
    EXPECT_LT(worst / peak_ref, 0.01);  // the whole history, not only its peak
}

TEST(MonolithicSolver, RefiningTheAccuracyChangesPeaksByLessThanHalfAPercent) {
    const ModalBridge beam = makeBeam(0.025);
    RunSettings coarse = makeSettings(), fine = makeSettings();
    coarse.integrator.accuracy = 1e-4;  // the default job's
    coarse.integrator.max_step_s = 2e-3;
    fine.integrator.accuracy = 1e-8;
    const Train train = readTestTrain("quarter_car_train.toml");
    const Peaks a = calcPeaks(runMonolithic(train, beam, coarse), beam);
    const Peaks b = calcPeaks(runMonolithic(train, beam, fine), beam);
    RecordProperty("midspan_change", std::to_string(a.midspan_m / b.midspan_m - 1));
    RecordProperty("body_acceleration_change", std::to_string(a.body_mps2 / b.body_mps2 - 1));
    EXPECT_NEAR(a.midspan_m / b.midspan_m, 1, 0.005);
    EXPECT_NEAR(a.body_mps2 / b.body_mps2, 1, 0.005);
}

TEST(MonolithicSolver, UndampedVehicleStandingOnTheBridgeConservesEnergy) {
    // At rest on the undamped beam, put down on it unloaded: the static loads'
    // potential turns into bridge strain and kinetic energy, suspension and
    // contact springs, and back (the wheel never lifts: the rail's downward
    // acceleration stays below g).
    const ModalBridge beam = makeBeam(0);
    TrainPlacement p;
    p.speed_m_s = 0;
    p.front_x0_m = 0.4 * kL;
    const TrainOnBridge system(readTestTrain("quarter_car_train.toml"), beam, p, ContactSettings{});
    SimTK::State s = system.makeInitialState();
    auto energy = [&](const SimTK::State& st) {
        system.getSystem().realize(st, SimTK::Stage::Dynamics);
        return system.getSystem().calcEnergy(st) + system.getBridgeForce().calcBridgeKineticEnergy(st);
    };
    const double e0 = energy(s);
    SimTK::RungeKuttaMersonIntegrator integ(system.getSystem());
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(system.getSystem(), integ);
    ts.initialize(s);
    double drift = 0;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.1 * k);
        drift = std::max(drift, std::abs(energy(integ.getState()) - e0));
    }
    // The energy that moves: the static load's work over its static deflection, P w / 2.
    const double scale = 0.5 * (kMv + kMw) * kG * 2.2e-3;
    RecordProperty("relative_drift", std::to_string(drift / scale));
    EXPECT_LT(drift / scale, 1e-6) << "drift " << drift << " J of " << scale << " J";
}

}  // namespace
}  // namespace tb
