// The static influence-line response against the closed form: a load P at
// midspan of a simply supported beam deflects it by P L^3 / (48 EI), and two
// loads a apart straddling midspan by P a' (3 L^2 - 4 a'^2) / (48 EI) each
// (a' their distance to the nearer support); a crawling moving-load run
// reaches the same peak (its dynamic factor goes to 1).
#include "beam_references.h"

#include "solvers/moving_load_solver.h"
#include "solvers/static_response.h"

#include <gtest/gtest.h>

namespace tb {
namespace {

constexpr double kP = 100e3;

TEST(StaticResponse, OneLoadIsTheBeamFormula) {
    const ModalBridge beam = makeBeam(0, 201);
    const std::vector<double> peak = calcPeakStaticResponse(beam, {{0, 0.0, kP}}, {&beam.findOutput("midspan")});
    // Ten modes: the deflection is the series sum_(n odd) 1/n^4 up to n = 9
    // over its limit pi^4 / 96 (1.6e-4 short of the formula).
    double series = 0;
    for (int n = 1; n <= kModes; n += 2) series += 1 / std::pow(n, 4);
    EXPECT_NEAR(peak[0] / (kP * kL * kL * kL / (48 * kEI)), series / (std::pow(kPi, 4) / 96), 1e-9);
}

TEST(StaticResponse, TwoLoadsTakeTheirWorstPosition) {
    const ModalBridge beam = makeBeam(0, 201);
    const double a = 3.0;  // apart; the worst midspan deflection straddles midspan symmetrically
    const double near = (kL - a) / 2;
    const double expected = 2 * kP * near * (3 * kL * kL - 4 * near * near) / (48 * kEI);
    const std::vector<double> peak =
        calcPeakStaticResponse(beam, {{0, 0.0, kP}, {0, -a, kP}}, {&beam.findOutput("midspan")});
    EXPECT_NEAR(peak[0] / expected, 1, 3e-4);  // ten modes' truncation, as above
}

TEST(StaticResponse, ACrawlingTrainReachesIt) {
    const ModalBridge beam = makeBeam(0.02, 201);
    const std::vector<MovingLoad> loads = {{0, 0.0, kP}, {0, -3.0, kP}, {0, -17.0, kP}};
    const double stat = calcPeakStaticResponse(beam, loads, {&beam.findOutput("midspan")})[0];
    RunSettings s;
    s.placement.speed_m_s = 0.5;
    s.placement.front_x0_m = 0;
    s.free_vibration_s = 0;
    s.output_rate_hz = 200;
    const Results r = calcMovingLoadResponse(beam, loads, s, (kL + 17) / 0.5);
    const double dyn = (r.q * beam.findOutput("midspan").row.transpose()).cwiseAbs().maxCoeff();
    EXPECT_NEAR(dyn / stat, 1, 2e-3);
}

}  // namespace
}  // namespace tb
