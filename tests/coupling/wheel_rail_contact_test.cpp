// The contact law against Hertz's closed form and its one-sidedness.
#include "coupling/wheel_rail_contact.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tb {
namespace {

TEST(WheelRailContact, StiffnessIsTheSlopeOfHertzsLawAtTheStaticLoad) {
    // delta(P) = G P^(2/3): the linearised stiffness is 1 / (d delta / dP) at P0.
    const double R = 0.46, P0 = 56.5e3, G = 3.86e-8 * std::pow(R, -0.115);
    auto delta = [&](double P) { return G * std::pow(P, 2.0 / 3.0); };
    const double h = 1.0;  // N
    const double slope = (delta(P0 + h) - delta(P0 - h)) / (2 * h);
    EXPECT_NEAR(calcHertzStiffness(P0, R) * slope, 1, 1e-8);
    // Zhai's order of magnitude for a passenger-car wheel: about 1.4e9 N/m.
    EXPECT_NEAR(calcHertzStiffness(P0, R), 1.364e9, 0.001e9);
    // Stiffer under more load (P^(1/3)) and on a larger wheel, whose contact
    // patch is larger (R^0.115).
    EXPECT_NEAR(calcHertzStiffness(8 * P0, R) / calcHertzStiffness(P0, R), 2, 1e-12);
    EXPECT_NEAR(calcHertzStiffness(P0, 2 * R) / calcHertzStiffness(P0, R), std::pow(2, 0.115), 1e-12);
}

TEST(WheelRailContact, AWheelThatLiftsCarriesNothing) {
    const double P0 = 50e3, k = 1e9;
    const NormalContact pressed = calcNormalContact(P0, k, 1e-5);
    EXPECT_TRUE(pressed.in_contact);
    EXPECT_DOUBLE_EQ(pressed.force_N, P0 + k * 1e-5);
    const NormalContact unloaded = calcNormalContact(P0, k, -4e-5);  // 50 kN - 40 kN
    EXPECT_TRUE(unloaded.in_contact);
    EXPECT_NEAR(unloaded.force_N, 10e3, 1e-6);
    const NormalContact lifted = calcNormalContact(P0, k, -6e-5);
    EXPECT_FALSE(lifted.in_contact);
    EXPECT_EQ(lifted.force_N, 0);
}

}  // namespace
}  // namespace tb
