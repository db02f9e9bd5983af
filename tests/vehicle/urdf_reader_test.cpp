#include "vehicle/urdf_reader.h"

#include "io/input_error.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace tb {
namespace {

using test::getSourcePath;
using test::getTestData;

TEST(UrdfReader, PassengerCarHasTable5Parameters) {
    const VehicleSpec s = readVehicleSpec(getSourcePath("vehicles/etr500y_passenger_car.urdf"));
    EXPECT_EQ(s.name, "etr500y_passenger_car");
    ASSERT_EQ(s.bodies.size(), 7u);
    EXPECT_EQ(s.springs.size(), 12u);
    EXPECT_EQ(s.findWheelsets(), (std::vector<int>{3, 4, 5, 6}));
    EXPECT_EQ(s.bodies[1].name, "car_body");
    EXPECT_DOUBLE_EQ(s.bodies[1].mass_kg, 34231);
    EXPECT_DOUBLE_EQ(s.bodies[0].mass_kg, 2760);
    EXPECT_DOUBLE_EQ(s.bodies[3].mass_kg, 1583);
    EXPECT_DOUBLE_EQ(s.bodies[3].inertia_kgm2(0, 0), 753);
    EXPECT_DOUBLE_EQ(s.calcTotalMass(), 34231 + 2 * 2760 + 4 * 1583);
    // eq. (1) order of the coordinates.
    EXPECT_EQ(s.bodies[0].dofs,
              (std::vector<Axis>{Axis::Y, Axis::RX, Axis::RZ, Axis::Z, Axis::RY}));
    EXPECT_EQ(s.bodies[3].dofs, (std::vector<Axis>{Axis::Y, Axis::Z, Axis::RX}));
    // Heights follow Table 5: h1 + h2 between car body and bogie, h3 from bogie to axle.
    EXPECT_NEAR(s.bodies[1].com_m.z() - s.bodies[0].com_m.z(), 0.7 + 0.12, 1e-12);
    EXPECT_NEAR(s.bodies[0].com_m.z() - s.bodies[3].com_m.z(), 0.13, 1e-12);
    EXPECT_NEAR(s.bodies[0].com_m.x(), 9.5, 1e-12);
    EXPECT_NEAR(s.bodies[3].com_m.x() - s.bodies[0].com_m.x(), 1.5, 1e-12);
    int primary = 0;
    for (const SpringDamperSpec& sp : s.springs) {
        if (sp.stage != "primary") continue;
        ++primary;
        EXPECT_NEAR(std::abs(sp.point_m.y()), 0.965, 1e-12);
        EXPECT_DOUBLE_EQ(sp.stiffness_N_m.y(), 266785);
        EXPECT_DOUBLE_EQ(sp.stiffness_N_m.z(), 404370);
        EXPECT_DOUBLE_EQ(sp.damping_Ns_m.z(), 3750);
    }
    EXPECT_EQ(primary, 8);
}

TEST(UrdfReader, InertialOriginShiftsTheCentreOfMass) {
    std::ifstream in(getTestData("mass_on_spring.urdf"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    auto replace = [&](const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
    };
    // Inertial frame offset and turned by 90 degrees about z.
    replace("<inertial>",
            "<inertial><origin xyz=\"0.1 0.2 0.3\" rpy=\"0 0 1.5707963267948966\"/>");
    replace("ixx=\"1\" iyy=\"1\" izz=\"1\"", "ixx=\"1\" iyy=\"2\" izz=\"2.5\"");
    const std::string path = test::getTestDir() + "/shifted.urdf";
    std::ofstream(path) << text;
    const VehicleSpec s = readVehicleSpec(path);
    EXPECT_NEAR(s.bodies[0].com_m.x(), 0.1, 1e-12);
    EXPECT_NEAR(s.bodies[0].com_m.y(), 0.2, 1e-12);
    EXPECT_NEAR(s.bodies[0].com_m.z(), 1.3, 1e-12);
    EXPECT_NEAR(s.bodies[0].inertia_kgm2(0, 0), 2, 1e-12);
    EXPECT_NEAR(s.bodies[0].inertia_kgm2(1, 1), 1, 1e-12);
    EXPECT_NEAR(s.bodies[0].inertia_kgm2(2, 2), 2.5, 1e-12);
}

struct BadInput {
    const char* file;
    const char* marker;    // text on the offending line
    const char* expected;  // part of the message
};

class UrdfReaderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(UrdfReaderBadInput, NamesFileLineAndExpectation) {
    const BadInput b = GetParam();
    const std::string path = getTestData(b.file);
    try {
        readVehicleSpec(path);
        FAIL() << "no error for " << b.file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.getFile(), path);
        EXPECT_EQ(e.getLine(), test::findLine(path, b.marker)) << e.what();
        EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, UrdfReaderBadInput,
    ::testing::Values(
        BadInput{"bad_missing_link.urdf", "ghost", "link 'ghost' is not defined"},
        BadInput{"bad_spring_unknown_link.urdf", "chassis", "\"chassis\": no such body"},
        BadInput{"bad_negative_mass.urdf", "-100", "mass must be positive"},
        BadInput{"bad_inertia_not_pd.urdf", "iyy=\"-2\"", "not positive definite"},
        BadInput{"bad_inertia_triangle.urdf", "izz=\"3\"", "triangle inequality"},
        BadInput{"bad_malformed_number.urdf", "1e5x", "expected a finite number"},
        BadInput{"bad_malformed_mass.urdf", "1OO", "expected a finite number"},
        BadInput{"bad_no_dofs.urdf", "<joint", "needs a <dofs> element"},
        BadInput{"bad_unknown_dof.urdf", "pitch", "unknown coordinate 'pitch'"},
        BadInput{"bad_not_xml.urdf", "<mass value=\"100\"/", "not valid XML"},
        BadInput{"bad_unknown_attribute.urdf", "z_Nm", "<stiffness>: unknown attribute 'z_Nm' (expected x_N_m, y_N_m, z_N_m)"},
        BadInput{"bad_unknown_element.urdf", "<limit", "unknown element <limit> in <joint>"}),
    [](const ::testing::TestParamInfo<BadInput>& i) {
        const std::string n = i.param.file;
        return n.substr(4, n.size() - 9);  // bad_NAME.urdf -> NAME
    });

TEST(UrdfReader, MissingFileIsNamed) {
    try {
        readVehicleSpec("/nonexistent/car.urdf");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/car.urdf: cannot open the vehicle file: No such file or directory");
    }
}

}  // namespace
}  // namespace tb
