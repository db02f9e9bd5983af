// The staggered Newmark-beta solver against references that share none of
// its code (beam_references.h: Yang & Yau's sprung mass integrated by RK4),
// against the monolithic Simbody solver on the same run, under step halving,
// and with its convergence tolerance.
#include "beam_references.h"
#include "solvers/monolithic_solver.h"
#include "solvers/staggered_solver.h"

#include <gtest/gtest.h>

namespace tb {
namespace {

RunSettings makeSettings() {
    RunSettings r = makeCrossingSettings();
    r.staggered.step_s = 5e-4;
    return r;
}

TEST(StaggeredSolver, SprungMassOnBeamMatchesPerfectContactReference) {
    // The study's assumption, wheels on the rail, is the reference's massless
    // wheel (ours weighs 5 kg against the body's 5750): 1%.
    const ModalBridge beam = makeBeam();
    const Results r = runStaggered(readTestTrain("quarter_car_train.toml"), beam, makeSettings());
    const Peaks ours = calcPeaks(r, beam), ref = integrateReference(0);
    // The acceptance is 1%; measured 0.09% and 0.06%.
    expectPeaksNear(ours, ref, 0.003, 0.003);
    EXPECT_EQ(r.unconverged_steps, 0);
    EXPECT_EQ(r.lost_contact_samples, 0);
}

TEST(StaggeredSolver, DampedCarOnAHeavyWheelsetMatchesTheRailFollowingReference) {
    // The damper feels the rail's velocity under the moving wheel (v phi_x q
    // included) and the 1000 kg wheelset's inertia loads the beam: against
    // the same physics with exact sine shapes, integrated independently.
    // (Dropping v phi_x q from the reference moves its body peak by 3%.)
    const ModalBridge beam = makeBeam();
    const Results r = runStaggered(readTestTrain("damped_quarter_car_train.toml"), beam, makeSettings());
    const Peaks ours = calcPeaks(r, beam), ref = integrateRailFollowingReference(1000, 50e3);
    expectPeaksNear(ours, ref, 0.002, 0.005);
}

TEST(StaggeredSolver, AgreesWithTheMonolithicSolverOverTheWholeHistory) {
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("quarter_car_train.toml");
    RunSettings s = makeSettings();
    s.free_vibration_s = 0.5;
    s.integrator.method = IntegratorMethod::RkMerson;
    s.integrator.accuracy = 1e-7;
    s.integrator.max_step_s = 1e-3;
    s.integrator.quasi_static_above_hz = 1e9;  // every mode integrated, as the staggered solver does
    const Results a = runMonolithic(train, beam, s), b = runStaggered(train, beam, s);
    ASSERT_EQ(a.time_s.size(), b.time_s.size());
    const Eigen::VectorXd row = beam.findOutput("midspan").row.transpose();
    const Eigen::VectorXd wa = a.q * row, wb = b.q * row;
    const double worst = (wa - wb).cwiseAbs().maxCoeff() / wa.cwiseAbs().maxCoeff();
    const double body = (a.carbody_vertical_mps2 - b.carbody_vertical_mps2).cwiseAbs().maxCoeff() /
                        a.carbody_vertical_mps2.cwiseAbs().maxCoeff();
    RecordProperty("worst_deflection_difference_of_peak", std::to_string(worst));
    RecordProperty("worst_body_acceleration_difference_of_peak", std::to_string(body));
    EXPECT_LT(worst, 0.0005);  // measured 0.004%
    EXPECT_LT(body, 0.001);    // measured 0.02% (perfect contact in both; 0.6% on a Hertz contact, whose hop the rail nodes' kinks drive)
    // Wheel loads: static plus the rail's reaction, the same in both.
    const double load = (a.wheel_normal_N - b.wheel_normal_N).cwiseAbs().maxCoeff() / a.wheel_static_N[0];
    EXPECT_LT(load, 1e-5);  // measured 3.6e-6 of the static load
}

TEST(StaggeredSolver, HeavyWheelsetLoadsAgreeWithTheMonolithicSolverHoldingIt) {
    // A 1000 kg wheelset under a damped car, held to the rail by both
    // solvers: its inertia under the rail's acceleration, convective part
    // 2 v phi_x q' included, is in the wheel loads of each, computed two ways
    // (Newmark's predicted rail motion; the monolithic carried-mass solve).
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("damped_quarter_car_train.toml");
    RunSettings s = makeSettings();
    s.integrator.method = IntegratorMethod::RkMerson;
    s.integrator.accuracy = 1e-7;
    s.integrator.max_step_s = 5e-4;
    s.integrator.quasi_static_above_hz = 1e9;  // every mode integrated, as the staggered solver does
    s.staggered.step_s = 1e-4;
    const Results a = runMonolithic(train, beam, s), b = runStaggered(train, beam, s);
    const Eigen::MatrixXd da = a.wheel_normal_N.rowwise() - a.wheel_normal_N.row(0);  // dynamic part
    const double difference = (a.wheel_normal_N - b.wheel_normal_N).cwiseAbs().maxCoeff() / da.cwiseAbs().maxCoeff();
    RecordProperty("worst_load_difference_of_dynamic_peak", std::to_string(difference));
    RecordProperty("dynamic_peak_of_static", std::to_string(da.cwiseAbs().maxCoeff() / a.wheel_static_N[0]));
    EXPECT_LT(difference, 0.01);
}

TEST(StaggeredSolver, HalvingTheStepChangesPeaksByLessThanHalfAPercent) {
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("quarter_car_train.toml");
    RunSettings coarse = makeSettings(), fine = makeSettings();
    coarse.output_rate_hz = fine.output_rate_hz = 1000;
    coarse.staggered.step_s = 1e-3;
    fine.staggered.step_s = 5e-4;
    const Peaks a = calcPeaks(runStaggered(train, beam, coarse), beam);
    const Peaks b = calcPeaks(runStaggered(train, beam, fine), beam);
    RecordProperty("midspan_change", std::to_string(a.midspan_m / b.midspan_m - 1));
    RecordProperty("body_acceleration_change", std::to_string(a.body_mps2 / b.body_mps2 - 1));
    EXPECT_NEAR(a.midspan_m / b.midspan_m, 1, 0.0005);  // the acceptance 0.5%; measured 0.001%
    EXPECT_NEAR(a.body_mps2 / b.body_mps2, 1, 0.0005);
}

TEST(StaggeredSolver, ConvergesToItsToleranceAndSaysWhenItCannot) {
    const ModalBridge beam = makeBeam(0.025);
    const Train train = readTestTrain("quarter_car_train.toml");
    RunSettings loose = makeSettings(), tight = makeSettings(), capped = makeSettings();
    loose.staggered.tolerance = 1e-3;
    tight.staggered.tolerance = 1e-10;
    capped.staggered.tolerance = 1e-10;
    capped.staggered.max_iterations = 1;
    const Results a = runStaggered(train, beam, loose), b = runStaggered(train, beam, tight);
    EXPECT_EQ(a.unconverged_steps, 0);
    EXPECT_EQ(b.unconverged_steps, 0);
    EXPECT_GT(b.iterations, a.iterations);  // a tighter tolerance costs iterations
    // The accepted accelerations are within the tolerance of the converged ones.
    const Eigen::VectorXd row = beam.findOutput("midspan").row.transpose();
    const Eigen::VectorXd aa = a.qddot * row, ab = b.qddot * row;
    const double change = (aa - ab).cwiseAbs().maxCoeff() / ab.cwiseAbs().maxCoeff();
    RecordProperty("acceleration_change_at_1e-3", std::to_string(change));
    EXPECT_LT(change, 1e-3);
    // One pass per step cannot meet 1e-10: every step where the train loads the beam says so.
    const Results c = runStaggered(train, beam, capped);
    EXPECT_GT(c.unconverged_steps, c.steps / 2);
    EXPECT_EQ(c.max_step_iterations, 1);
    EXPECT_GT(c.first_unconverged_time_s, 0);  // the first step on the beam
    EXPECT_LT(c.first_unconverged_time_s, 0.01);
    EXPECT_LT(a.first_unconverged_time_s, 0);
}

}  // namespace
}  // namespace tb
