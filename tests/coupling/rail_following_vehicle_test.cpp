// The staggered solver's vehicle on rails that move as a rigid body would
// carry it: raised on one side (heave and roll about the rail level) or
// shifted sideways. The suspension then ends unstretched, so the rails'
// forces die away; the wheelset fit and the force sharing decide whether
// they do. An ETR500Y passenger car: 27 coordinates, wheels 1.5 m apart.
#include "io/input_error.h"
#include "solvers/rail_following_vehicle.h"
#include "vehicle/urdf_reader.h"

#include <gtest/gtest.h>

namespace tb {
namespace {

struct Car {
    VehicleSpec spec = readVehicleSpec(std::string(TRAINBRIDGE_SOURCE_DIR) + "/vehicles/etr500y_passenger_car.urdf");
    LinearVehicleModel model = assembleLinearModel(spec);
    std::vector<int> wheelsets;
    std::vector<double> y;
    Car() {
        for (int ws : spec.findWheelsets())
            for (double side : {0.75, -0.75}) {
                wheelsets.push_back(ws);
                y.push_back(side);
            }
    }
};

// Holds the rails at `rail` (two rows per wheel: z, y) from t = 0 and runs
// `seconds`; returns the largest contact force over the last second and the
// largest left-right lateral imbalance of any wheelset over the whole run.
struct Settled {
    double late_N = 0, imbalance_N = 0;
    Eigen::VectorXd first_N;  // the contact forces of the first step
};
Settled settle(const Eigen::VectorXd& rail, double seconds) {
    const Car car;
    const Newmark scheme{1e-3};
    RailFollowingVehicle v(car.spec, car.model, car.wheelsets, car.y, scheme);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(rail.size());
    Eigen::VectorXd f;
    Settled out;
    const int steps = static_cast<int>(seconds / scheme.dt_s);
    for (int k = 0; k < steps; ++k) {
        v.beginStep();
        v.solve(rail, zero, zero, f);
        v.acceptStep();
        if (k == 0) out.first_N = f;
        for (int j = 0; j + 1 < v.getWheelCount(); j += 2)
            out.imbalance_N = std::max(out.imbalance_N, std::abs(f[2 * j + 1] - f[2 * j + 3]));
        if (k * scheme.dt_s > seconds - 1) out.late_N = std::max(out.late_N, f.cwiseAbs().maxCoeff());
    }
    return out;
}

TEST(RailFollowingVehicle, RaisedOnOneSideTheCarEndsCarriedWithoutForce) {
    // Left rails 1 mm up, right rails still: 0.5 mm of heave and 1/1500 rad of
    // roll about the rail level, which stretch no spring once the car follows.
    const int wheels = 8;
    Eigen::VectorXd rail = Eigen::VectorXd::Zero(2 * wheels);
    for (int j = 0; j < wheels; j += 2) rail[2 * j] = 1e-3;
    const Settled s = settle(rail, 30);
    // The step on the primary springs (~1 MN/m per wheel) starts near 1 kN.
    RecordProperty("largest_force_after_29_s_N", std::to_string(s.late_N));
    EXPECT_LT(s.late_N, 1.0);
    // At first the wheelsets roll with the rails under the still bogies: the
    // left primary springs take the step, the right ones open (a wheelset
    // only heaved would load both sides alike).
    for (int j = 0; j < wheels; j += 2) {
        EXPECT_GT(s.first_N[2 * j], 0) << "left wheel " << j;
        EXPECT_LT(s.first_N[2 * j + 2], 0.1 * s.first_N[2 * j]) << "right wheel " << j + 1;
    }
}

TEST(RailFollowingVehicle, ShiftedSidewaysTheRailsShareTheLateralForceAndEndWithout) {
    const int wheels = 8;
    Eigen::VectorXd rail = Eigen::VectorXd::Zero(2 * wheels);
    for (int j = 0; j < wheels; ++j) rail[2 * j + 1] = 1e-3;
    const Settled s = settle(rail, 30);
    RecordProperty("largest_force_after_29_s_N", std::to_string(s.late_N));
    EXPECT_LT(s.late_N, 1.0);
    // Least-norm sharing: a wheelset's two wheels take equal lateral forces.
    EXPECT_LT(s.imbalance_N, 1e-6);
}

TEST(RailFollowingVehicle, RefusesAWheelsetCoordinateTheRailCannotHold) {
    Car car;
    for (RigidBodySpec& b : car.spec.bodies)
        if (b.is_wheelset) b.dofs.push_back(Axis::RZ);  // yaw: moves the contacts along x only
    const LinearVehicleModel model = assembleLinearModel(car.spec);
    EXPECT_THROW(RailFollowingVehicle(car.spec, model, car.wheelsets, car.y, Newmark{1e-3}), InputError);
}

}  // namespace
}  // namespace tb
