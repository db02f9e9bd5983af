#include "bridge/fe_model_reader.h"

#include "bridge/fe_assembly.h"
#include "bridge/modal_solver.h"
#include "common/units.h"
#include "io/input_error.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace tb {
namespace {

TEST(FeModelReader, ReadsTheBeam) {
    const FeModel m = readFeModel(test::getTestData("bridge/beam.toml"));
    EXPECT_EQ(m.nodes_m.size(), 11u);
    EXPECT_EQ(m.beams.size(), 10u);
    EXPECT_EQ(m.masses.size(), 1u);
    EXPECT_EQ(m.supports.size(), 11u);
    EXPECT_DOUBLE_EQ(m.sections[0].Iy_m4, 0.025);
    const FeSystem sys = assembleFeSystem(m);
    ModeRequest r;
    r.count = 1;
    const double f = std::sqrt(solveModes(sys.K, sys.M, r, m.source).omega2[0]) / kTwoPi;
    // Rayleigh quotient of sin(pi x / L) with the midspan mass, rotary inertia included.
    const double L = 10, k = kPi / L, mu = 7850 * 0.3;
    const double stiffness = 2.1e11 * 0.025 * std::pow(k, 4) * L / 2;
    const double mass = mu * L / 2 + 7850 * 0.025 * k * k * L / 2 + 290;
    EXPECT_NEAR(f / (std::sqrt(stiffness / mass) / kTwoPi), 1, 2e-3);
}

TEST(FeModelReader, ReadsAndSolvesTwoSolids) {
    const FeModel m = readFeModel(test::getTestData("bridge/solid_bar.toml"));
    ASSERT_EQ(m.solids.size(), 2u);
    ASSERT_EQ(m.solid_materials.size(), 1u);
    EXPECT_EQ(m.solids[1].nodes[6], 11);
    const SolidMaterial& s = m.solid_materials[0];
    EXPECT_DOUBLE_EQ(s.poisson, 0.3);
    const FeSystem sys = assembleFeSystem(m);
    EXPECT_EQ(sys.K.rows(), 8);  // the free nodes' ux: no rotations, nothing else free
    ModeRequest r;
    r.count = 1;
    const double omega2 = solveModes(sys.K, sys.M, r, m.source).omega2[0];
    // The first mode of two linear bar elements with consistent mass, fixed-free.
    const double E = 2.1e11, nu = 0.3, rho = 7850, L = 2, h = 1;
    const double c2 = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho);
    const double kh = kPi / (2 * L) * h;
    EXPECT_NEAR(omega2 / (6 * c2 / (h * h) * (1 - std::cos(kh)) / (2 + std::cos(kh))), 1, 1e-9);
}

TEST(FeModelReader, ReadsShellsWithTheirMaterial) {
    const FeModel m = readFeModel(test::getTestData("bridge/shells.toml"));
    ASSERT_EQ(m.shells.size(), 2u);
    ASSERT_EQ(m.shell_sections.size(), 1u);  // one material, one thickness
    const ShellSection& s = m.shell_sections[0];
    EXPECT_EQ(s.name, "steel");
    EXPECT_DOUBLE_EQ(s.E_Pa, 2.1e11);
    EXPECT_DOUBLE_EQ(s.poisson, 0.3);
    EXPECT_DOUBLE_EQ(s.density_kg_m3, 7850);
    EXPECT_DOUBLE_EQ(s.thickness_m, 0.02);
    EXPECT_EQ(m.shells[1].nodes, (std::array<int, 4>{1, 2, 5, 4}));
    EXPECT_EQ(assembleFeSystem(m).K.rows(), 6 * 5);
}

struct BadModel {
    const char* file;
    const char* marker;
    const char* expected;
};

class FeModelReaderBadInput : public ::testing::TestWithParam<BadModel> {};

TEST_P(FeModelReaderBadInput, NamesFileLineAndExpectation) {
    const BadModel b = GetParam();
    const std::string path = test::getTestData(std::string("bridge/") + b.file);
    try {
        readFeModel(path);
        FAIL() << b.file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.getLine(), test::findLine(path, b.marker)) << e.what();
        EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, FeModelReaderBadInput,
    ::testing::Values(
        BadModel{"bad_unknown_element.toml", "\"plate\"", "unknown element type 'plate'"},
        BadModel{"bad_node_out_of_range.toml", "[0, 11]", "node 11 out of range"},
        BadModel{"bad_negative_mass.toml", "-290", "mass_kg must be positive"},
        BadModel{"bad_zero_stiffness.toml", "E_Pa = 0.0", "E_Pa must be positive"},
        BadModel{"bad_unknown_section.toml", "stringer", "no section named 'stringer'"},
        BadModel{"bad_zero_spring.toml", "stiffness_N_m = [0.0", "zero stiffness in every direction"},
        BadModel{"bad_solid_unknown_material.toml", "\"concrete\"",
                 "elements[1]: no material named 'concrete'"},
        BadModel{"bad_solid_node_count.toml", "[1, 2, 5, 4, 7, 8, 11]",
                 "elements[1] needs nodes = [8 node numbers]"},
        BadModel{"bad_solid_inverted.toml", "[7, 8, 11, 10, 1, 2, 5, 4]",
                 "elements[1] (solid): its volume is negative"},
        BadModel{"bad_solid_degenerate.toml", "[1, 2, 5, 4, 7, 8, 8, 10]",
                 "elements[1] (solid): two of its nodes coincide"},
        BadModel{"bad_solid_unknown_key.toml", "section", "unknown key 'section' in elements[1]"},
        BadModel{"bad_material_zero_E.toml", "E_Pa = 0.0", "materials[0].E_Pa must be positive"},
        BadModel{"bad_material_poisson.toml", "poisson = 0.5",
                 "materials[0].poisson must lie in (-1, 0.5)"},
        BadModel{"bad_material_unknown_key.toml", "young", "unknown key 'young' in materials[0]"}),
    [](const ::testing::TestParamInfo<BadModel>& i) {
        const std::string n = i.param.file;
        return n.substr(4, n.size() - 9);
    });

TEST(FeModelReader, UnsupportedModelIsSingular) {
    const FeModel m = readFeModel(test::getTestData("bridge/bad_no_supports.toml"));
    const FeSystem sys = assembleFeSystem(m);
    ModeRequest r;
    r.count = 3;
    EXPECT_THROW(solveModes(sys.K, sys.M, r, m.source), InputError);
}

}  // namespace
}  // namespace tb
