// EN 1991-2's damping, mode and limit rules against the standard's own
// figures (Table 6.6 at the worked spans, eq. 6.13 at 10 m as CEDYPIA's
// tests give it) and their limits and breaks.
#include "campaign/en1991_dynamics.h"

#include <gtest/gtest.h>

namespace tb {
namespace {

TEST(En1991Dynamics, Table66DampingRatios) {
    EXPECT_NEAR(calcTable66DampingRatio(BridgeType::SteelComposite, 10), 0.0175, 1e-12);
    EXPECT_NEAR(calcTable66DampingRatio(BridgeType::PrestressedConcrete, 10), 0.017, 1e-12);
    EXPECT_NEAR(calcTable66DampingRatio(BridgeType::ReinforcedConcrete, 12), 0.0206, 1e-12);
    // From 20 m the bounds are flat: 0.5%, 1.0%, 1.5%.
    for (double span : {20.0, 46.0, 120.0}) {
        EXPECT_NEAR(calcTable66DampingRatio(BridgeType::SteelComposite, span), 0.005, 1e-12);
        EXPECT_NEAR(calcTable66DampingRatio(BridgeType::PrestressedConcrete, span), 0.010, 1e-12);
        EXPECT_NEAR(calcTable66DampingRatio(BridgeType::ReinforcedConcrete, span), 0.015, 1e-12);
    }
}

TEST(En1991Dynamics, InteractionDampingOfEq613) {
    EXPECT_NEAR(calcInteractionDampingRatio(10), 0.01 * 0.123 / 0.374, 1e-12);
    // Positive below 29.2 m (where the numerator 0.0187 L - 0.00064 L^2 vanishes), none from it.
    for (double span = 1; span < 29.2; span += 0.5) EXPECT_GT(calcInteractionDampingRatio(span), 0) << span;
    EXPECT_EQ(calcInteractionDampingRatio(29.5), 0);
    EXPECT_EQ(calcInteractionDampingRatio(30), 0);
    EXPECT_EQ(calcInteractionDampingRatio(46), 0);
}

TEST(En1991Dynamics, ModeCutoffIsTheGreatestOfItsThree) {
    EXPECT_EQ(calcModeCutoff_hz((Eigen::VectorXd(3) << 4, 8, 12).finished()), 30);    // 30 Hz
    EXPECT_EQ(calcModeCutoff_hz((Eigen::VectorXd(3) << 25, 30, 36).finished()), 37.5);  // 1.5 n0
    EXPECT_EQ(calcModeCutoff_hz((Eigen::VectorXd(3) << 21, 30, 45).finished()), 45);   // n3
    EXPECT_EQ(calcModeCutoff_hz((Eigen::VectorXd(1) << 24).finished()), 36);
}

TEST(En1991Dynamics, DeckAccelerationLimits) {
    EXPECT_EQ(getDeckAccelerationLimit_mps2(TrackType::Ballasted), 3.5);
    EXPECT_EQ(getDeckAccelerationLimit_mps2(TrackType::DirectFastening), 5.0);
}

TEST(En1991Dynamics, DynamicEnhancementOfEq614) {
    EXPECT_DOUBLE_EQ(calcDynamicEnhancement(1.25, 1.0), 0.25);
    EXPECT_DOUBLE_EQ(calcDynamicEnhancement(2.0, 2.0), 0.0);
}

}  // namespace
}  // namespace tb
