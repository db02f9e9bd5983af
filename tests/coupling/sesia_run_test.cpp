// The default job end to end (ETR500Y at 288 km/h over the Sesia viaduct,
// 300 modes) against a reference computed here from the same modal bridge
// without any dynamics: the quasi-static deflection under the axle loads.
#include "bridge/bridge_loader.h"
#include "solvers/monolithic_solver.h"
#include "solvers/scenario.h"
#include "vehicle/consist.h"
#include "vehicle/linear_model.h"
#include "vehicle/static_equilibrium.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tb {
namespace {

TEST(SesiaDefaultJob, PeakDeflectionIsTheQuasiStaticOneAmplifiedALittle) {
    const Scenario s = readDefaultScenario();
    const ModalBridge b = loadModalBridge(s.bridge_file, s.modes, ::testing::TempDir() + "/tb_sesia_cache");
    const Train train = readTrain(s.train_file);
    const Results r = runMonolithic(train, b, s.run);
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
    const Eigen::ArrayXd omega2 = (2 * M_PI * b.frequency_hz.array()).square();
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

}  // namespace
}  // namespace tb
