// The stiff modes' static response against the closed-form deflection of a
// simply supported beam, and the split of a bridge's modes.
#include "coupling/quasi_static_modes.h"

#include "bridge/analytic_bridge.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace tb {
namespace {

ModalBridge makeBeam(int modes) {
    SimplySupportedSpans s;
    s.length_m = 46;
    s.EI_Nm2 = 9.4e11;
    s.mass_per_length_kg_m = 30000;
    s.damping_ratio = 0.025;
    s.modes_per_span = modes;
    s.nodes_per_span = 461;  // 0.1 m
    return makeSimplySupportedBridge(s);
}

TEST(QuasiStaticModes, TheSplitPartitionsTheModesAtTheCutOff) {
    const ModalBridge beam = makeBeam(20);  // 4.15 n^2 Hz
    const std::vector<int> stiff = findQuasiStaticModes(beam, 100), dynamic = findDynamicModes(beam, 100);
    ASSERT_EQ(dynamic.size(), 4u);  // 4.2, 16.6, 37.4, 66.4 Hz
    ASSERT_EQ(stiff.size(), 16u);
    for (int k : dynamic) EXPECT_LE(beam.frequency_hz[k], 100);
    for (int k : stiff) EXPECT_GT(beam.frequency_hz[k], 100);
    std::vector<int> all = dynamic;
    all.insert(all.end(), stiff.begin(), stiff.end());
    std::sort(all.begin(), all.end());
    for (int k = 0; k < 20; ++k) EXPECT_EQ(all[k], k);
    EXPECT_TRUE(findQuasiStaticModes(beam, 1e9).empty());
}

TEST(QuasiStaticModes, APointLoadDeflectsTheBeamAsTheClosedForm) {
    // Every one of 200 modes kept quasi-statically: their static response to
    // a wheel pressing on the rail with P at a = 0.3 L (and pulled sideways,
    // which a beam without lateral shapes ignores), read at midspan, against
    // w = P a x' (L^2 - a^2 - x'^2) / (6 L EI) with x' = L - x (the series'
    // tail is below 1e-7 of it).
    const ModalBridge beam = makeBeam(200);
    const QuasiStaticModes quasi(beam, findQuasiStaticModes(beam, 0));
    ASSERT_EQ(quasi.getModeCount(), 200);
    const double L = 46, EI = 9.4e11, P = 170e3, a = 0.3 * L, x = 0.5 * L;
    const RailShapes& rail = quasi.getRail();
    const Eigen::Vector2d load(-P, 20e3);  // on the rail: z up, y left
    Eigen::VectorXd q;
    quasi.calcCoordinates({rail.findPoint(0, a)}, load, q);
    const Eigen::RowVectorXd& row = beam.findOutput("midspan").row;
    double w = 0;
    for (int k = 0; k < quasi.getModeCount(); ++k) w += row[quasi.getModes()[k]] * q[k];
    const double xp = L - x, expected = -P * a * xp * (L * L - a * a - xp * xp) / (6 * L * EI);
    EXPECT_NEAR(w / expected, 1, 1e-6) << w << " vs " << expected;

    // Off the bridge the rail is rigid track: no response.
    quasi.calcCoordinates({rail.findPoint(0, -1)}, load, q);
    EXPECT_EQ(q.norm(), 0);
}

}  // namespace
}  // namespace tb
