#include "vehicle/consist.h"

#include "io/input_error.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace tb {
namespace {

TEST(Consist, Etr500yAxlePositions) {
    const Train t = readTrain(test::getSourcePath("vehicles/etr500y.toml"));
    EXPECT_EQ(t.name, "ETR500Y");
    ASSERT_EQ(t.vehicles.size(), 10u);
    EXPECT_EQ(t.types[t.vehicles[0].type].name, "locomotive");
    EXPECT_EQ(t.types[t.vehicles[9].type].name, "locomotive");
    for (int i = 1; i <= 8; ++i) EXPECT_EQ(t.types[t.vehicles[i].type].name, "passenger_car");
    EXPECT_NEAR(t.calcLength(), 2 * 19.7 + 8 * 26.1, 1e-9);
    const std::vector<Axle> axles = t.findAxles();
    ASSERT_EQ(axles.size(), 40u);
    // Locomotive: bogie centres 11.45 m apart, axles 3 m apart, centred in 19.7 m.
    EXPECT_NEAR(axles[0].distance_from_front_m, 19.7 / 2 - 5.725 - 1.5, 1e-9);
    EXPECT_NEAR(axles[1].distance_from_front_m - axles[0].distance_from_front_m, 3.0, 1e-9);
    // Passenger cars repeat every l0 = 26.1 m (eq. 14's regular spacing).
    for (int car = 1; car < 8; ++car)
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(axles[4 + 4 * car + k].distance_from_front_m -
                            axles[4 * car + k].distance_from_front_m,
                        26.1, 1e-9);
    EXPECT_NEAR(axles[6].distance_from_front_m - axles[5].distance_from_front_m, 19.0 - 3.0,
                1e-9);
    EXPECT_NEAR(axles[39].distance_from_front_m, t.calcLength() - axles[0].distance_from_front_m,
                1e-9);
}

struct BadConsist {
    const char* file;
    int line;
    const char* expected;
};

class ConsistBadInput : public ::testing::TestWithParam<BadConsist> {};

TEST_P(ConsistBadInput, NamesFileLineAndKey) {
    const BadConsist b = GetParam();
    try {
        readTrain(test::getTestData(b.file));
        FAIL() << b.file;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
        EXPECT_EQ(e.getLine(), b.line) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, ConsistBadInput,
    ::testing::Values(
        BadConsist{"bad_consist_unknown_type.toml", 2, "no vehicle type 'wagon'"},
        BadConsist{"bad_consist_negative_length.toml", 6, "length_m: expected a number above 0 up to 1000, not -5"},
        BadConsist{"bad_consist_missing_file.toml", 0, "no_such_vehicle.urdf: cannot open"},
        BadConsist{"bad_consist_unknown_key.toml", 7, "unknown key 'width_m' in types.beam"},
        BadConsist{"bad_consist_syntax.toml", 4, "bad_consist_syntax.toml:4"},
        BadConsist{"bad_consist_short_vehicle.toml", 6, "lies outside the vehicle's length"}),
    [](const ::testing::TestParamInfo<BadConsist>& i) {
        const std::string n = i.param.file;
        return n.substr(12, n.size() - 17);  // bad_consist_NAME.toml -> NAME
    });

}  // namespace
}  // namespace tb
