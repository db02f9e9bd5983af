// The monolithic Simbody solver against references that share none of its
// code: a sprung mass crossing a simply supported beam (Yang & Yau 1997)
// integrated here by fixed-step RK4 on the modal equations, the closed-form
// moving force (Fryba), step refinement and energy conservation.
#include "beam_references.h"
#include "bridge/analytic_bridge.h"
#include "coupling/train_on_bridge.h"
#include "signal/lowpass.h"
#include "solvers/monolithic_solver.h"
#include "test_paths.h"
#include "vehicle/consist.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tb {
namespace {

// Tight integration, to compare physics; the contact law each test's own.
// Every mode integrated, as in the references (the quasi-static modes have
// their own test below).
RunSettings makeSettings(ContactLaw law = ContactLaw::Rigid) {
    RunSettings r = makeCrossingSettings();
    r.contact.law = law;
    r.integrator.method = IntegratorMethod::RkMerson;
    r.integrator.accuracy = 1e-7;
    r.integrator.max_step_s = 1e-3;
    r.integrator.quasi_static_above_hz = 1e9;
    return r;
}

TEST(MonolithicSolver, SprungMassOnBeamMatchesPerfectContactReference) {
    // Perfect contact (the default) and the Hertz contact, linearised at the
    // static wheel load, in its perfect-contact limit: Yang & Yau's peak
    // midspan deflection and the vehicle's peak acceleration within 1%.
    const ModalBridge beam = makeBeam();
    const Peaks ref = integrateReference(0);
    for (const ContactLaw law : {ContactLaw::Rigid, ContactLaw::Hertz}) {
        const Results r = runMonolithic(readTestTrain("quarter_car_train.toml"), beam, makeSettings(law));
        const std::string name = getNameIn(kContactLawNames, law);
        SCOPED_TRACE(name);
        // The acceptance is 1%; measured 0.09% and 0.08% (perfect), 0.09% and 0.15% (Hertz).
        expectPeaksNear(calcPeaks(r, beam), ref, 0.005, 0.005, name + "_");
    }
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
    const Results r = runMonolithic(readTestTrain("damped_quarter_car_train.toml"), beam, makeSettings(ContactLaw::Hertz));
    const Peaks ours = calcPeaks(r, beam), ref = integrateRailFollowingReference(1000, 50e3);
    // Measured -9.1e-6 (midspan) and +0.22% (body); about 3x each.
    expectPeaksNear(ours, ref, 3e-5, 0.007);
}

TEST(MonolithicSolver, RailHeldWheelsetMatchesTheRailFollowingReference) {
    // Perfect contact (law "rigid"): the wheelset is no body of the Simbody
    // system, the rail carries its inertia. Against the same reference as
    // above, on the coarse rail nodes (0.125 m) where the Hertz contact's hop
    // costs 4%: with no contact spring there is no hop.
    const ModalBridge beam = makeBeam(0, 201);
    const RunSettings s = makeSettings(ContactLaw::Rigid);
    const Results r = runMonolithic(readTestTrain("damped_quarter_car_train.toml"), beam, s);
    const Peaks ours = calcPeaks(r, beam), ref = integrateRailFollowingReference(1000, 50e3);
    expectPeaksNear(ours, ref, 0.005, 0.005);
    EXPECT_EQ(r.lost_contact_samples, 0);
}

TEST(MonolithicSolver, RailHeldWheelsetIsAMassTheBridgeCarries) {
    // At rest at 0.4 L, the bridge still, the suspension unstretched: the
    // only force is the static wheel load P, and the rail under the wheel
    // accelerates as a point of effective mass 1 / (phi . phi) carrying the
    // wheelset: a = -P / (1 / (phi . phi) + m_w), phi the mass-normalised
    // shapes there (each mode's q'' alone would be -phi_i P).
    const ModalBridge beam = makeBeam(0);
    TrainPlacement p;
    p.speed_m_s = 0;
    p.front_x0_m = 0.4 * kL;
    ContactSettings rigid;
    rigid.law = ContactLaw::Rigid;
    const TrainOnBridge system(readTestTrain("damped_quarter_car_train.toml"), beam, p, rigid);
    const SimTK::State s = system.makeInitialState();
    system.getSystem().realize(s, SimTK::Stage::Acceleration);
    const Eigen::RowVectorXd phi = beam.calcVerticalShapesAt(0, p.front_x0_m);
    const double a = phi.dot(system.getBridgeForce().getModalAccelerations(s));
    double P = 0;
    for (const TrainWheel& w : system.getLayout().wheels) P += w.static_load_N;
    const double m_w = 1000, phi2 = phi.squaredNorm();  // damped_quarter_car.urdf's wheelset
    EXPECT_NEAR(a / (-P / (1 / phi2 + m_w)), 1, 1e-8);
    // The carried mass matters here: a is more than 1% below the bare -P phi.phi.
    EXPECT_LT(a / (-P * phi2), 0.99);
}

TEST(MonolithicSolver, SoftContactSpringMatchesReferenceWithTheSameSpring) {
    // A contact soft enough to matter (2 x 2e6 N/m under a 5 kg wheelset):
    // the same physics integrated independently agrees to 0.5%.
    const ModalBridge beam = makeBeam();
    RunSettings s = makeSettings(ContactLaw::Linear);
    s.contact.stiffness_N_m = 2e6;
    const Peaks ours = calcPeaks(runMonolithic(readTestTrain("quarter_car_train.toml"), beam, s), beam);
    const Peaks ref = integrateReference(4e6, 5e-6);
    // Measured -2.3e-5 (midspan) and -2.5e-6 (body); about 3x each.
    expectPeaksNear(ours, ref, 7e-5, 7.5e-6);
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
    // Measured: peak ratio 1.000048, worst error 0.0174% of the peak; about 3x each.
    EXPECT_NEAR(peak_ours / peak_ref, 1, 1.5e-4) << peak_ours << " vs " << peak_ref;
    EXPECT_LT(worst / peak_ref, 5e-4);  // the whole history, not only its peak
}

TEST(MonolithicSolver, RefiningTheAccuracyChangesPeaksByLessThanAMillionth) {
    // The default integration (RK3, accuracy 1e-3, steps up to 2 ms) against RK-Merson at 1e-8.
    const ModalBridge beam = makeBeam(0.025);
    RunSettings coarse = makeCrossingSettings(), fine = makeSettings();
    fine.integrator.accuracy = 1e-8;
    // The same model, the default quasi-static modes: this test is about the integration.
    fine.integrator.quasi_static_above_hz = coarse.integrator.quasi_static_above_hz;
    const Train train = readTestTrain("quarter_car_train.toml");
    const Peaks a = calcPeaks(runMonolithic(train, beam, coarse), beam);
    const Peaks b = calcPeaks(runMonolithic(train, beam, fine), beam);
    RecordProperty("midspan_change", std::to_string(a.midspan_m / b.midspan_m - 1));
    RecordProperty("body_acceleration_change", std::to_string(a.body_mps2 / b.body_mps2 - 1));
    // The acceptance is 0.5%; measured -2.4e-7 and 1.1e-8, about 3x each.
    EXPECT_NEAR(a.midspan_m / b.midspan_m, 1, 7.5e-7);
    EXPECT_NEAR(a.body_mps2 / b.body_mps2, 1, 3.5e-8);
}

TEST(MonolithicSolver, StiffModesKeptQuasiStaticallyFreeTheStepAndChangeNoPeak) {
    // The damped beam's modes 5-10 (119-478 Hz) lie above the default
    // cut-off of 100 Hz: kept quasi-statically, out of the integrated state,
    // they no longer hold RK3's step to their period. Against every mode
    // integrated by RK-Merson at 1e-7: the peaks of midspan displacement, its
    // 30 Hz acceleration, the body's acceleration and the wheel load.
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("damped_quarter_car_train.toml");
    RunSettings split = makeCrossingSettings();
    split.output_rate_hz = 500;
    RunSettings integrated = split, reference = makeSettings();
    integrated.integrator.quasi_static_above_hz = 1e9;
    reference.output_rate_hz = 500;
    const Results a = runMonolithic(train, beam, split), b = runMonolithic(train, beam, integrated);
    const Results ref = runMonolithic(train, beam, reference);
    ASSERT_EQ(a.quasi_static_modes, 6);
    ASSERT_EQ(b.quasi_static_modes, 0);
    const Eigen::VectorXd row = beam.findOutput("midspan").row.transpose();
    auto peaks = [&](const Results& r) {
        const Eigen::VectorXd filtered = calcLowPass(r.qddot * row, r.output_rate_hz, 30);
        return std::vector<double>{(r.q * row).cwiseAbs().maxCoeff(), filtered.cwiseAbs().maxCoeff(),
                                   r.carbody_vertical_mps2.cwiseAbs().maxCoeff(),
                                   r.wheel_normal_N.col(0).maxCoeff() - r.wheel_static_N[0]};
    };
    const std::vector<double> pa = peaks(a), pref = peaks(ref);
    const char* names[] = {"midspan_displacement", "midspan_acceleration_30hz", "body_acceleration", "wheel_load_change"};
    // Measured +4.7e-5, -8.6e-5, -0.025%, -0.13%: about 3x each (the stiff
    // modes carry 0.2% of the midspan deflection: leaving them out fails the first).
    const double tolerance[] = {1.5e-4, 3e-4, 1e-3, 4e-3};
    for (int i = 0; i < 4; ++i) {
        RecordProperty(std::string(names[i]) + "_ratio", std::to_string(pa[i] / pref[i]));
        EXPECT_NEAR(pa[i] / pref[i], 1, tolerance[i]) << names[i];
    }
    // Mode 5 (119 Hz) itself: its quasi-static coordinate against its integrated history.
    const double mode5 = (a.q.col(4) - ref.q.col(4)).cwiseAbs().maxCoeff() / ref.q.col(4).cwiseAbs().maxCoeff();
    RecordProperty("mode5_worst_difference_of_peak", std::to_string(mode5));
    EXPECT_LT(mode5, 0.07);  // measured 2.3%
    RecordProperty("steps_split", std::to_string(a.steps));
    RecordProperty("steps_integrated", std::to_string(b.steps));
    EXPECT_LT(3 * a.steps, b.steps);
}

TEST(MonolithicSolver, StiffModesUnderAContactSpringChangeNoPeak) {
    // The same split under the Hertz contact (5 kg wheelset): the stiff
    // modes' response and the spring's compression solved together by the
    // fixed point, against every mode integrated.
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("quarter_car_train.toml");
    RunSettings split = makeSettings(ContactLaw::Hertz), integrated = split;
    split.integrator.quasi_static_above_hz = 100;
    const Results a = runMonolithic(train, beam, split), b = runMonolithic(train, beam, integrated);
    ASSERT_EQ(a.quasi_static_modes, 6);
    const Peaks pa = calcPeaks(a, beam), pb = calcPeaks(b, beam);
    RecordProperty("midspan_ratio", std::to_string(pa.midspan_m / pb.midspan_m));
    RecordProperty("body_acceleration_ratio", std::to_string(pa.body_mps2 / pb.body_mps2));
    // Measured +3e-6 and +1.3e-4.
    EXPECT_NEAR(pa.midspan_m / pb.midspan_m, 1, 2e-5);
    EXPECT_NEAR(pa.body_mps2 / pb.body_mps2, 1, 5e-4);
}

// At rest on the undamped beam, put down on it unloaded: the static loads'
// potential turns into bridge strain and kinetic energy, suspension and
// contact springs, and back. The largest drift of the total from its start,
// relative to the energy that moves (the static load's work over its static
// deflection, P w / 2).
double calcEnergyDrift(ContactLaw law) {
    ContactSettings contact;
    contact.law = law;
    const ModalBridge beam = makeBeam(0);
    TrainPlacement p;
    p.speed_m_s = 0;
    p.front_x0_m = 0.4 * kL;
    const TrainOnBridge system(readTestTrain("quarter_car_train.toml"), beam, p, contact);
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
    return drift / (0.5 * (kMv + kMw) * kG * 2.2e-3);
}

TEST(MonolithicSolver, UndampedVehicleStandingOnTheBridgeConservesEnergy) {
    // On its Hertz contact. The wheel never lifts: the rail's downward acceleration stays below g.
    const double drift = calcEnergyDrift(ContactLaw::Hertz);
    RecordProperty("relative_drift", std::to_string(drift));
    EXPECT_LT(drift, 1e-10);  // measured 2.6e-11
}

TEST(MonolithicSolver, UndampedVehicleHeldByTheRailConservesEnergy) {
    // The same with the wheelset held: its kinetic energy rides with the bridge's.
    const double drift = calcEnergyDrift(ContactLaw::Rigid);
    RecordProperty("relative_drift", std::to_string(drift));
    EXPECT_LT(drift, 1e-8);  // measured 2.8e-9
}

}  // namespace
}  // namespace tb
