// The shipped HSLM-A trains against EN 1991-2:2003 Table 6.3 (N, D, d, P)
// and Figure 6.12 (the power car, the end coach, the shared bogies), and A1
// axle by axle against the UPM group's published list (caldintav, a01.def),
// which shares nothing with tools/hslm_trains.
#include "vehicle/consist.h"

#include "io/input_error.h"
#include "solvers/critical_speed.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace tb {
namespace {

struct Hslm {
    int number, coaches;
    double coach_m, bogie_m, load_kN;
};
constexpr Hslm kTable63[] = {{1, 18, 18, 2.0, 170}, {2, 17, 19, 3.5, 200}, {3, 16, 20, 2.0, 180},
                             {4, 15, 21, 3.0, 190}, {5, 14, 22, 2.0, 170}, {6, 13, 23, 2.0, 180},
                             {7, 13, 24, 2.0, 190}, {8, 12, 25, 2.5, 190}, {9, 11, 26, 2.0, 210},
                             {10, 11, 27, 2.0, 210}};

Train readHslm(int number) {
    return readTrain(test::getSourcePath("vehicles/hslm_a" + std::to_string(number) + ".toml"));
}

TEST(HslmTrains, FollowTable63AndFigure612) {
    for (const Hslm& h : kTable63) {
        SCOPED_TRACE("HSLM-A" + std::to_string(h.number));
        const Train t = readHslm(h.number);
        EXPECT_EQ(t.name, "HSLM-A" + std::to_string(h.number));
        EXPECT_FALSE(t.hasVehicles());
        const std::vector<AxleLoad>& a = t.axle_loads;
        // Two power cars of 4 axles, the end coaches' own bogies of 2, N + 1 shared bogies of 2.
        ASSERT_EQ(static_cast<int>(a.size()), 2 * h.coaches + 14);
        const double length = 2 * (17 + 3.525 / 2) + (h.coaches + 2) * h.coach_m;
        EXPECT_NEAR(t.calcLength(), length, 1e-9);
        EXPECT_LE(t.calcLength(), 400.0);  // Annex E's limit for a train the HSLM covers
        double total = 0;
        for (const AxleLoad& x : a) {
            EXPECT_EQ(x.static_load_N, 1e3 * h.load_kN);
            total += x.static_load_N;
        }
        EXPECT_NEAR(total, 1e3 * h.load_kN * (2 * h.coaches + 14), 1e-6);
        // Figure 6.12: the power car, then the end coach's bogie (d) 3.525 m behind it.
        const double power_car[] = {0, 3, 14, 17, 20.525, 20.525 + h.bogie_m};
        for (int k = 0; k < 6; ++k) {
            EXPECT_NEAR(a[k].distance_from_front_m, power_car[k], 1e-9) << "axle " << k + 1;
            EXPECT_NEAR(a[a.size() - 1 - k].distance_from_front_m, length - power_car[k], 1e-9) << "axle from the rear";
        }
        // The shared bogies: d between their axles, D between their centres.
        for (int b = 0; b <= h.coaches; ++b) {
            const AxleLoad &first = a[6 + 2 * b], &second = a[7 + 2 * b];
            EXPECT_NEAR(second.distance_from_front_m - first.distance_from_front_m, h.bogie_m, 1e-9);
            EXPECT_NEAR(first.distance_from_front_m + h.bogie_m / 2, 17 + 3.525 / 2 + (b + 1) * h.coach_m, 1e-9);
        }
        // EN's critical speeds v = n0 D / i use the coach length.
        EXPECT_NEAR(findRegularSpacing(t), h.coach_m, 1e-9);
    }
}

TEST(HslmTrains, A1IsThePublishedAxleList) {
    const double upm_a01[] = {0,        3,        14,       17,       20.525,   22.525,   35.7625,  37.7625,
                              53.7625,  55.7625,  71.7625,  73.7625,  89.7625,  91.7625,  107.7625, 109.7625,
                              125.7625, 127.7625, 143.7625, 145.7625, 161.7625, 163.7625, 179.7625, 181.7625,
                              197.7625, 199.7625, 215.7625, 217.7625, 233.7625, 235.7625, 251.7625, 253.7625,
                              269.7625, 271.7625, 287.7625, 289.7625, 305.7625, 307.7625, 323.7625, 325.7625,
                              341.7625, 343.7625, 359.7625, 361.7625, 375,      377,      380.525,  383.525,
                              394.525,  397.525};
    const Train t = readHslm(1);
    ASSERT_EQ(t.axle_loads.size(), std::size(upm_a01));
    for (size_t k = 0; k < t.axle_loads.size(); ++k)
        EXPECT_NEAR(t.axle_loads[k].distance_from_front_m, upm_a01[k], 1e-9) << "axle " << k + 1;
}

struct BadAxles {
    const char* name;
    const char* text;
    int line;
    const char* expected;
};

class AxleLoadTrainBadInput : public ::testing::TestWithParam<BadAxles> {};

TEST_P(AxleLoadTrainBadInput, NamesFileLineAndKey) {
    const BadAxles b = GetParam();
    const std::string path = test::getTestDir() + "/train.toml";
    std::ofstream(path) << b.text;
    try {
        readTrain(path);
        FAIL() << b.name;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
        EXPECT_EQ(e.getLine(), b.line) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, AxleLoadTrainBadInput,
    ::testing::Values(
        BadAxles{"out_of_order",
                 "name = \"t\"\naxles = [\n { distance_from_front_m = 0, static_load_kN = 100 },\n"
                 " { distance_from_front_m = 0, static_load_kN = 100 },\n]\n",
                 4, "axles[2]: expected a distance beyond the axle before it"},
        BadAxles{"front_not_at_zero", "name = \"t\"\naxles = [\n { distance_from_front_m = 2, static_load_kN = 100 },\n]\n",
                 3, "the first axle is the train's front, at 0 m"},
        BadAxles{"zero_load", "name = \"t\"\naxles = [\n { distance_from_front_m = 0, static_load_kN = 0 },\n]\n", 3,
                 "axles[1].static_load_kN: expected a number above 0 up to 10000, not 0"},
        BadAxles{"unknown_key",
                 "name = \"t\"\naxles = [\n { distance_from_front_m = 0, load_kN = 100 },\n]\n", 3,
                 "unknown key 'load_kN' in axles[1]"},
        BadAxles{"empty", "name = \"t\"\naxles = []\n", 2, "expected axles = [{ distance_from_front_m"},
        BadAxles{"vehicles_too", "name = \"t\"\nconsist = [\"a\"]\naxles = [\n { distance_from_front_m = 0, static_load_kN = 1 },\n]\n",
                 2, "unknown key 'consist' in the train of axle loads"}),
    [](const ::testing::TestParamInfo<BadAxles>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace tb
