// A train on one of the Sesia viaduct's two tracks (y = +2.25 m and -2.25 m):
// off the deck's centreline it twists the deck and rolls its car bodies.
// References: the static solution (the bridge's modal static deflection under
// the wheel loads, the vehicle's linear springs on wheelsets fitted to the
// rails), and the bridge's mirror symmetry about its centreline, which makes
// a run on track 2 the mirror image of the same run on track 1.
#include "bridge/bridge_loader.h"
#include "common/units.h"
#include "coupling/train_on_bridge.h"
#include "solvers/monolithic_solver.h"
#include "test_paths.h"
#include "vehicle/consist.h"
#include "vehicle/linear_model.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tb {
namespace {

// Enough digits for a recorded error.
std::string formatNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

// Midspan of span 2: spans of 46 m, 0.57 m between deck ends.
constexpr double kSpan2Midspan_m = 46 + 0.57 + 23;

class EccentricTrack : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // 20 modes: the first bending family (3.4-4.3 Hz), the first torsion
        // family (8.7 Hz) and what lies between; cheap once cached.
        ModeRequest r;
        r.count = 20;
        bridge_ = new ModalBridge(loadModalBridge(test::getSourcePath("bridge/sesia/sesia.toml"), r,
                                                  test::getModalCacheDir()));
        train_ = new Train(readTrain(test::getTestData("coupling/locomotive_train.toml")));
    }
    static void TearDownTestSuite() {
        delete train_;
        delete bridge_;
    }
    static ModalBridge* bridge_;
    static Train* train_;
};
ModalBridge* EccentricTrack::bridge_ = nullptr;
Train* EccentricTrack::train_ = nullptr;

// The rail's vertical and lateral displacement under each wheel of a layout.
struct RailUnderWheels {
    Eigen::VectorXd z, y;
};
RailUnderWheels findRailUnderWheels(const ModalBridge& b, const TrainLayout& layout, double front_x0_m,
                                    const Eigen::VectorXd& q) {
    RailUnderWheels r{Eigen::VectorXd(layout.wheels.size()), Eigen::VectorXd(layout.wheels.size())};
    for (size_t i = 0; i < layout.wheels.size(); ++i) {
        const TrainWheel& w = layout.wheels[i];
        r.z[i] = b.calcVerticalShapesAt(w.rail_line, front_x0_m + w.x_ref_m).dot(q);
        r.y[i] = b.calcLateralShapesAt(w.rail_line, front_x0_m + w.x_ref_m).dot(q);
    }
    return r;
}

TEST_F(EccentricTrack, StandingLocomotiveTwistsTheDeckAndRollsItsCarBodyAsTheStaticSolutionSays) {
    // A locomotive standing on track 1 at midspan of span 2, let settle for
    // 20 s. Damping does not change the static state, so it is raised to
    // settle fast: the modes at 30%, and every spring of the locomotive given
    // 5e4 N s/m laterally (its own car-body sway, 0.3 Hz and lightly damped,
    // still rings by 1.5% after 55 s). References:
    // - the deck: the modal static deflection under the static wheel loads,
    //   w = -sum_i phi_i phi_i^T P / omega_i^2. The outer rail (y = 3.0 m)
    //   goes down more than the inner one (1.5 m): the deck twists towards
    //   the loaded side;
    // - the car body: the linear vehicle's static solution on wheelsets that
    //   sit where the rails put them (each wheelset's y, z, rx the least-squares
    //   fit to the rail under its two wheels, computed here), x_f = -K_ff^-1 K_fh x_h.
    ModalBridge b = *bridge_;
    b.damping_ratio.setConstant(0.3);
    Train train = *train_;
    for (SpringDamperSpec& spring : train.types[0].spec.springs)
        spring.damping_Ns_m = spring.damping_Ns_m.cwiseMax(Eigen::Vector3d(0, 5e4, 0));
    TrainPlacement p;
    p.speed_m_s = 0;
    p.front_x0_m = kSpan2Midspan_m + 7.225;  // the leading axle 7.225 m ahead of the car body's centre
    ContactSettings rigid;
    const TrainOnBridge system(train, b, p, rigid);
    const TrainLayout& layout = system.getLayout();
    SimTK::State s = system.makeInitialState();
    SimTK::RungeKuttaMersonIntegrator integ(system.getSystem());
    integ.setAccuracy(1e-7);
    SimTK::TimeStepper ts(system.getSystem(), integ);
    ts.initialize(s);
    const double t_end = 20;
    auto findRoll = [&] { return system.getCarBody(0).getBodyRotation(integ.getState()).convertRotationToBodyFixedXYZ()[0]; };
    // The roll averaged over the last period of the car body's sway (0.3 Hz),
    // whose last ring of ~1e-6 would otherwise decide the comparison below.
    const double sway_period_s = 1 / 0.3;
    const int samples = 64;
    ts.stepTo(t_end - sway_period_s);
    double roll = 0, roll_before = 0;
    for (int k = 1; k <= samples; ++k) {
        const double t = t_end - sway_period_s * (1 - double(k) / samples);
        ts.stepTo(t);
        roll += findRoll() / samples;
        if (roll_before == 0 && t >= t_end - 1) roll_before = findRoll();
    }
    const SimTK::State& st = integ.getState();
    const Eigen::VectorXd q = system.getBridgeForce().getModalCoordinates(st);
    const RailUnderWheels ours = findRailUnderWheels(b, layout, p.front_x0_m, q);

    // The modal static deflection under the static wheel loads (down: negative).
    const Eigen::ArrayXd omega2 = (kTwoPi * b.frequency_hz.array()).square();
    Eigen::VectorXd modal_load = Eigen::VectorXd::Zero(b.getModeCount());
    for (const TrainWheel& w : layout.wheels)
        modal_load -= w.static_load_N * b.calcVerticalShapesAt(w.rail_line, p.front_x0_m + w.x_ref_m).transpose();
    const Eigen::VectorXd q_static = (modal_load.array() / omega2).matrix();
    const RailUnderWheels ref = findRailUnderWheels(b, layout, p.front_x0_m, q_static);

    // Per wheelset (wheels left, right): the twist, left minus right.
    const int wheelsets = layout.wheels.size() / 2;
    double twist_error = 0, twist_peak = 0;
    for (int k = 0; k < wheelsets; ++k) {
        const double ours_twist = ours.z[2 * k] - ours.z[2 * k + 1], ref_twist = ref.z[2 * k] - ref.z[2 * k + 1];
        EXPECT_LT(ref.z[2 * k], ref.z[2 * k + 1]) << "the outer rail lower, wheelset " << k;
        EXPECT_LT(ours.z[2 * k], ours.z[2 * k + 1]) << "wheelset " << k;
        EXPECT_LT(ours.z[2 * k + 1], 0) << "wheelset " << k;
        twist_error = std::max(twist_error, std::abs(ours_twist - ref_twist));
        twist_peak = std::max(twist_peak, std::abs(ref_twist));
    }
    const double deflection_error = (ours.z - ref.z).cwiseAbs().maxCoeff() / ref.z.cwiseAbs().maxCoeff();
    RecordProperty("outer_rail_mm", formatNumber(1e3 * ours.z[0]));
    RecordProperty("inner_rail_mm", formatNumber(1e3 * ours.z[1]));
    RecordProperty("twist_error", formatNumber(twist_error / twist_peak));
    RecordProperty("deflection_error", formatNumber(deflection_error));
    // Measured 4.1e-7 of the twist (0.058 mm) and 3.6e-8 of the deflection
    // (1.57 mm): the suspension's forces on the wheelsets change a little
    // when the four wheelsets are not in one plane, and the settling left.
    EXPECT_LT(twist_error / twist_peak, 1.5e-6);
    EXPECT_LT(deflection_error, 1.5e-7);

    // The car body's static roll on its wheelsets.
    const VehicleSpec& spec = train.types[0].spec;
    const LinearVehicleModel& m = layout.models[0];
    const std::vector<int> ws = spec.findWheelsets();
    Eigen::VectorXd x_h(m.held.size());
    for (size_t h = 0; h < m.held.size(); ++h) {
        const Dof& d = m.dofs[m.held[h]];
        const int k = std::find(ws.begin(), ws.end(), d.body) - ws.begin();
        // Contact points at y = +-b, rail level, R below the wheelset's centre:
        // z_rail = z +- b rx, y_rail = y + R rx; least squares over the two wheels.
        const double half = layout.wheels[2 * k].y_m, R = spec.bodies[d.body].com_m.z();
        Eigen::Matrix<double, 4, 3> J;  // rows z_left, y_left, z_right, y_right; columns y, z, rx
        J << 0, 1, half, 1, 0, R, 0, 1, -half, 1, 0, R;
        const Eigen::Vector4d rail(ours.z[2 * k], ours.y[2 * k], ours.z[2 * k + 1], ours.y[2 * k + 1]);
        const Eigen::Vector3d fit = J.colPivHouseholderQr().solve(rail);
        x_h[h] = d.axis == Axis::Y ? fit[0] : d.axis == Axis::Z ? fit[1] : fit[2];
    }
    const Eigen::MatrixXd Kff = selectBlock(m.K, m.free, m.free), Kfh = selectBlock(m.K, m.free, m.held);
    const Eigen::VectorXd x_f = -Kff.ldlt().solve(Kfh * x_h);
    double roll_ref = NAN;
    for (size_t f = 0; f < m.free.size(); ++f) {
        const Dof& d = m.dofs[m.free[f]];
        if (d.body == spec.findCarBody() && d.axis == Axis::RX) roll_ref = x_f[f];
    }
    RecordProperty("car_body_roll_urad", formatNumber(1e6 * roll));
    RecordProperty("car_body_roll_reference_urad", formatNumber(1e6 * roll_ref));
    RecordProperty("car_body_roll_change_last_second", formatNumber(findRoll() / roll_before - 1));
    RecordProperty("car_body_roll_error", formatNumber(roll / roll_ref - 1));
    // Left side down (rx < 0: y left, z up), by the rails' mean roll under
    // the four wheelsets, (w_left - w_right) / 1.5 m: the reference above
    // comes out as that mean (to round-off; the locomotive is symmetric fore
    // and aft), so the car body rolls as the wheelsets' plane.
    double rail_roll = 0;
    for (int k = 0; k < wheelsets; ++k)
        rail_roll += (ours.z[2 * k] - ours.z[2 * k + 1]) / (2 * layout.wheels[2 * k].y_m) / wheelsets;
    RecordProperty("car_body_roll_over_rail_roll_error", formatNumber(roll / rail_roll - 1));
    EXPECT_LT(roll, 0);
    EXPECT_NEAR(roll / rail_roll, 1, 6e-7);
    // Measured 1.5e-7 for the roll averaged over the last sway period (the
    // instantaneous roll still rings by ~1e-6 after 20 s of settling).
    EXPECT_NEAR(roll / roll_ref, 1, 6e-7);
}

// How far each mode of the bridge is from being symmetric or antisymmetric
// about the centreline, on the rails: the mirror of track1_left (y = 3.0 m)
// is track2_right (-3.0 m), of track1_right (1.5 m) track2_left (-1.5 m);
// vertical shapes keep their sign in a symmetric mode, lateral ones change it.
// The sign of each mode (+1 symmetric) and the worst relative residual.
std::pair<std::vector<int>, double> findMirrorSigns(const ModalBridge& b) {
    const std::pair<const char*, const char*> mirrors[] = {{"track1_left", "track2_right"},
                                                           {"track1_right", "track2_left"}};
    std::vector<int> sign(b.getModeCount());
    double worst = 0;
    for (int i = 0; i < b.getModeCount(); ++i) {
        Eigen::VectorXd a, m;  // a line's z and y shapes, and its mirror's, stacked
        for (const auto& [one, other] : mirrors) {
            const RailLine& l = b.rail_lines[b.findRailLine(one)];
            const RailLine& r = b.rail_lines[b.findRailLine(other)];
            EXPECT_EQ(l.x_m, r.x_m);
            EXPECT_DOUBLE_EQ(l.y_m, -r.y_m);
            const Eigen::Index n = a.size(), k = l.x_m.size();
            a.conservativeResize(n + 2 * k);
            m.conservativeResize(n + 2 * k);
            a.segment(n, k) = l.vertical_m.col(i);
            a.segment(n + k, k) = l.lateral_m.col(i);
            m.segment(n, k) = r.vertical_m.col(i);
            m.segment(n + k, k) = -r.lateral_m.col(i);
        }
        sign[i] = a.dot(m) >= 0 ? 1 : -1;
        worst = std::max(worst, (a - sign[i] * m).norm() / a.norm());
    }
    return {sign, worst};
}

TEST_F(EccentricTrack, RunningOnTrackTwoIsTheMirrorImageOfTrackOne) {
    // The model first: its rails' shapes, mode by mode, are symmetric or
    // antisymmetric about the centreline to round-off (measured 2.7e-14: the
    // viaduct is built symmetric, webs at 0 and +-3 m, tracks at +-2.25 m,
    // bearings in pairs).
    const ModalBridge& b = *bridge_;
    const auto [sign, asymmetry] = findMirrorSigns(b);
    RecordProperty("rail_shape_asymmetry", formatNumber(asymmetry));
    EXPECT_LT(asymmetry, 1e-13);
    int symmetric = 0;
    for (int s : sign) symmetric += s > 0;
    EXPECT_GT(symmetric, 0);
    EXPECT_LT(symmetric, b.getModeCount());  // the torsion family is antisymmetric

    // One locomotive at 288 km/h on each track; track 2 uses its own rails.
    const TrainLayout on2 = calcTrainLayout(*train_, b, 2);
    EXPECT_EQ(on2.wheels[0].rail_line, b.findRailLine("track2_left"));
    EXPECT_EQ(on2.wheels[1].rail_line, b.findRailLine("track2_right"));
    RunSettings r;
    r.placement.speed_m_s = 80;
    r.placement.front_x0_m = -2;
    r.free_vibration_s = 0.5;
    const Results one = runMonolithic(*train_, b, r);
    r.placement.track = 2;
    const Results two = runMonolithic(*train_, b, r);
    ASSERT_EQ(one.time_s.size(), two.time_s.size());

    // The modes: symmetric ones the same, antisymmetric ones of opposite sign.
    const Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXi>(sign.data(), sign.size()).cast<double>();
    const Eigen::MatrixXd mirrored = two.q * s.asDiagonal();
    const double q_error = (one.q - mirrored).cwiseAbs().maxCoeff() / one.q.cwiseAbs().maxCoeff();
    // The rails at midspan of span 2: track 1's outer rail under track 1's
    // train moves as track 2's outer rail under track 2's, and it twists: the
    // loaded side's outer rail goes down more than the far side's.
    auto history = [&](const Results& res, const char* line) {
        return Eigen::VectorXd(res.q * b.calcVerticalShapesAt(b.findRailLine(line), kSpan2Midspan_m).transpose());
    };
    const Eigen::VectorXd outer1 = history(one, "track1_left"), outer2 = history(two, "track2_right");
    const double rail_error = (outer1 - outer2).cwiseAbs().maxCoeff() / outer1.cwiseAbs().maxCoeff();
    // The loaded track's outer rail against the far track's outer rail, 6 m
    // apart: 1.168 (the static twist of the standing locomotive above, 0.058 mm
    // over 1.5 m, makes 0.23 mm over 6 m on 1.57 mm: 1.17).
    const double far_ratio = outer1.cwiseAbs().maxCoeff() / history(one, "track2_right").cwiseAbs().maxCoeff();
    RecordProperty("outer_over_far_outer_rail", formatNumber(far_ratio));
    EXPECT_NEAR(far_ratio, 1.17, 0.03);

    // The car body sways the other way; wheel loads swap sides; lateral forces swap side and sign.
    const double sway_peak = one.carbody_lateral_mps2.cwiseAbs().maxCoeff();
    const double sway_error = (one.carbody_lateral_mps2 + two.carbody_lateral_mps2).cwiseAbs().maxCoeff() / sway_peak;
    const double bounce_error = (one.carbody_vertical_mps2 - two.carbody_vertical_mps2).cwiseAbs().maxCoeff() /
                                one.carbody_vertical_mps2.cwiseAbs().maxCoeff();
    double load_error = 0, lateral_error = 0;
    double load_swing = 0;  // the largest dynamic wheel load
    for (int w = 0; w < one.wheel_normal_N.cols(); ++w) {
        load_swing = std::max(load_swing, (one.wheel_normal_N.col(w).array() - one.wheel_static_N[w]).abs().maxCoeff());
        const int mirror = w ^ 1;  // left <-> right of the same wheelset
        load_error = std::max(load_error, (one.wheel_normal_N.col(w) - two.wheel_normal_N.col(mirror)).cwiseAbs().maxCoeff());
        lateral_error = std::max(lateral_error, (one.wheel_lateral_N.col(w) + two.wheel_lateral_N.col(mirror)).cwiseAbs().maxCoeff());
    }
    const double lateral_peak = one.wheel_lateral_N.cwiseAbs().maxCoeff();
    RecordProperty("modal_error", formatNumber(q_error));
    RecordProperty("outer_rail_error", formatNumber(rail_error));
    RecordProperty("car_body_lateral_peak_mps2", formatNumber(sway_peak));
    RecordProperty("car_body_lateral_error", formatNumber(sway_error));
    RecordProperty("car_body_vertical_error", formatNumber(bounce_error));
    RecordProperty("wheel_load_error", formatNumber(load_error / load_swing));
    RecordProperty("wheel_lateral_error", formatNumber(lateral_error / lateral_peak));
    // The eccentric track sways the car body: 0.93 mm/s^2 (the default job's
    // 10 vehicles: 1 mm/s^2, docs/coupling.md).
    EXPECT_GT(sway_peak, 3e-4);
    // The mirror image to round-off: the integrator sees mirrored states, so
    // it takes the same steps. Measured, relative to each quantity's peak:
    // modes 2.5e-15, outer rail 2.9e-15, car body lateral 1.9e-12 (of a small
    // peak) and vertical 1.6e-13, wheel loads 9.7e-13 of their largest
    // dynamic change, lateral wheel forces 1.6e-12.
    EXPECT_LT(q_error, 1e-14);
    EXPECT_LT(rail_error, 1e-14);
    EXPECT_LT(sway_error, 6e-12);
    EXPECT_LT(bounce_error, 5e-13);
    EXPECT_LT(load_error, 3e-12 * load_swing);
    EXPECT_LT(lateral_error, 5e-12 * lateral_peak);
}

}  // namespace
}  // namespace tb
