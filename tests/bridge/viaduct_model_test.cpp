// The Sesia model: its mass, the reading of mode shapes, and the frequencies
// of Table 1 that the model reproduces (docs/bridge.md says which it does not).
#include "bridge/viaduct_model.h"

#include "bridge/fe_assembly.h"
#include "bridge/modal_solver.h"
#include "bridge/mode_checks.h"
#include "bridge/viaduct_mode_shapes.h"
#include "bridge/viaduct_table1.h"
#include "common/units.h"
#include "io/input_error.h"
#include "test_paths.h"

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <tuple>

namespace tb {
namespace {

const std::string kSesia = test::getSourcePath("bridge/sesia/sesia.toml");
// The same viaduct with its steel box in shells.
const std::string kSesiaShell = test::getSourcePath("bridge/sesia/sesia-shell.toml");
// Modes of the shell model solved for its eigen-check.
constexpr int kShellModes = 10;
// docs/bridge.md gives the shell model's frequencies to 0.01 Hz; measured
// 3.7816 and 3.2638 Hz, 0.0016 and 0.0038 Hz from the figures it states.
constexpr double kShellFrequencyTolerance_hz = 0.013;

// Independent dofs q that best reproduce full nodal displacements u = T q.
Eigen::VectorXd solveLeastSquares(const Eigen::SparseMatrix<double>& T, const Eigen::VectorXd& u) {
    const Eigen::SparseMatrix<double> TtT = T.transpose() * T;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(TtT);
    return ldlt.solve(T.transpose() * u);
}

// The kinetic mass of a rigid vertical translation of the whole model, from
// its assembled mass matrix (supports released): an account of its mass
// independent of the per-span bookkeeping.
double calcRigidVerticalMass(const ViaductModel& v) {
    const int n = v.fe.getDofCount();
    Eigen::VectorXd uz = Eigen::VectorXd::Zero(n);
    for (int i = 2; i < n; i += 6) uz[i] = 1;
    FeModel free = v.fe;
    free.supports.clear();
    const FeSystem all = assembleFeSystem(free);
    // Independent dofs of the unsupported model: map the rigid translation through T.
    const Eigen::VectorXd q = solveLeastSquares(all.T, uz);
    EXPECT_NEAR((all.T * q - uz).norm(), 0, 1e-9);  // links and supports let it through whole
    return q.dot(all.M * q);
}

// The first `count` modes, with the proof of the solve: residuals and
// M-orthonormality of what came out.
ModalSolution solveCheckedModes(const FeSystem& sys, int count, const std::string& source) {
    ModeRequest r;
    r.count = count;
    const ModalSolution sol = solveModes(sys.K, sys.M, r, source);
    EXPECT_LT(calcMaxRelativeResidual(sys.K, sys.M, sol.omega2, sol.shapes), 1e-8);
    EXPECT_LT(calcMaxOrthonormalityError(sys.M, sol.shapes), 1e-9);
    return sol;
}

// A description's text with `from` replaced by `to`, read as a viaduct: an
// InputError naming the line where `at_line_of` (default: `from`) stood,
// its message containing `what`.
void expectViaductError(const std::string& text, const std::string& from, const std::string& to,
                        const std::string& what, const std::string& at_line_of = "") {
    const size_t at = text.find(from), line_at = text.find(at_line_of.empty() ? from : at_line_of);
    ASSERT_NE(at, std::string::npos) << from;
    ASSERT_NE(line_at, std::string::npos) << at_line_of;
    const std::string path = test::getTestDir() + "/bad_viaduct.toml";
    std::ofstream(path) << text.substr(0, at) + to + text.substr(at + from.size());
    try {
        readViaductModel(path);
        ADD_FAILURE() << "no error for " << from << " -> " << to;
    } catch (const InputError& e) {
        EXPECT_EQ(e.getLine(), 1 + std::count(text.begin(), text.begin() + line_at, '\n')) << e.what();
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

// The whole line of `text` that starts with `start`, its newline included.
std::string findLine(const std::string& text, const std::string& start) {
    const size_t at = text.find(start);
    return at == std::string::npos ? start : text.substr(at, text.find('\n', at) + 1 - at);
}

TEST(ViaductModel, MassPerSpanIsTheStudys) {
    for (const std::string& file : {kSesia, kSesiaShell}) {
        SCOPED_TRACE(file);
        const ViaductModel v = readViaductModel(file);
        ASSERT_EQ(v.span_mass_kg.size(), 7u);
        for (double m : v.span_mass_kg) EXPECT_NEAR(m / 1380e3, 1, 0.01) << m;  // "about 1380 t"
        // The FE mass matrix carries the same mass: rigid vertical translation of everything.
        double total = 0;
        for (double m : v.span_mass_kg) total += m;
        EXPECT_NEAR(calcRigidVerticalMass(v) / total, 1, 1e-9);
    }
}

// Builds a shape in which every section moves as a rigid body, per span
// order n half-waves of amplitude a_s in one motion (0 deflection, 1 twist,
// 2 lateral at the centre of mass), and reads it back.
ViaductModeShape readSyntheticShape(const ViaductModel& v, const FeSystem& sys, int order,
                                    const std::vector<double>& a, int motion) {
    const int per_span = v.stations.size() / v.spans;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(v.fe.getDofCount());
    for (size_t node = 0; node < v.fe.nodes_m.size(); ++node) {
        const Eigen::Vector3d& x = v.fe.nodes_m[node];
        // The station at this node's x, if any (every node of the viaduct stands on one).
        size_t k = 0;
        while (k + 1 < v.stations.size() && std::abs(v.stations[k].x_m - x.x()) > 1e-9) ++k;
        EXPECT_NEAR(v.stations[k].x_m, x.x(), 1e-9);
        const double xi = double(k % per_span) / (per_span - 1);
        const double c = a[v.stations[k].span] * std::sin(order * kPi * xi);
        if (motion == 0) u[6 * node + 2] = c;
        if (motion == 1) {
            u[6 * node + 1] = -c * (x.z() - v.mass_centre_z_m);
            u[6 * node + 2] = c * x.y();
            u[6 * node + 3] = c;
        }
        if (motion == 2) u[6 * node + 1] = c;
    }
    return classifyViaductMode(v, sys, solveLeastSquares(sys.T, u));
}

TEST(ViaductModeShapes, SymmetryIsMirrorImageAboutThePiers) {
    for (const std::string& file : {kSesia, kSesiaShell}) {
        SCOPED_TRACE(file);
        const ViaductModel v = readViaductModel(file);
        const FeSystem sys = assembleFeSystem(v.fe);
        const std::vector<double> same{1, 1, 1, 1, 1, 1, 1}, alternating{1, -1, 1, -1, 1, -1, 1};
        ViaductModeShape s = readSyntheticShape(v, sys, 1, same, 0);
        EXPECT_EQ(s.kind, "vertical bending");
        EXPECT_EQ(s.order, 1);
        EXPECT_NEAR(calcSpans123Phase(s), 1, 1e-6);  // first bending, spans in phase: symmetrical
        s = readSyntheticShape(v, sys, 1, alternating, 0);
        EXPECT_NEAR(calcSpans123Phase(s), -1, 1e-6);
        s = readSyntheticShape(v, sys, 2, alternating, 0);
        EXPECT_EQ(s.order, 2);
        EXPECT_NEAR(calcSpans123Phase(s), 1, 1e-6);  // second bending: mirror images alternate in sign
        s = readSyntheticShape(v, sys, 1, same, 1);
        EXPECT_EQ(s.kind, "torsion");
        s = readSyntheticShape(v, sys, 3, same, 2);
        EXPECT_EQ(s.kind, "lateral bending");
        EXPECT_EQ(s.order, 3);
    }
}

TEST(ViaductModel, Table1FrequenciesThatTheBeamModelReproduces) {
    const ViaductModel v = readViaductModel(kSesia);
    const FeSystem sys = assembleFeSystem(v.fe);
    ModeRequest r;
    r.count = 40;
    const ModalSolution sol = solveModes(sys.K, sys.M, r, kSesia);
    struct Family {
        const char* kind;
        int order;
        double symmetric_hz, antisymmetric_hz;
        double symmetric_tol, antisymmetric_tol;  // relative
    };
    // Table 1; of the torsion families this beam model reproduces only the
    // first's symmetrical member (docs/bridge.md). Tolerances about 3x the
    // measured errors: first bending +0.09% / -0.49%, second +0.40% / -1.20%
    // (held at 3%, 2.5x, rather than loosened), first torsion -2.84% (held at
    // the 3% it always had).
    for (const Family& fam : {Family{"vertical bending", 1, 4.14, 3.62, 0.003, 0.015},
                              Family{"vertical bending", 2, 10.44, 10.00, 0.012, 0.03},
                              Family{"torsion", 1, 9.00, 0, 0.03, 0}}) {
        double best = -2, worst = 2, f_sym = 0, f_anti = 0;
        for (int i = 0; i < sol.omega2.size(); ++i) {
            const ViaductModeShape s = classifyViaductMode(v, sys, sol.shapes.col(i));
            if (s.kind != fam.kind || s.order != fam.order) continue;
            const double p = calcSpans123Phase(s), f = std::sqrt(sol.omega2[i]) / kTwoPi;
            if (p > best) best = p, f_sym = f;
            if (p < worst) worst = p, f_anti = f;
        }
        EXPECT_NEAR(f_sym / fam.symmetric_hz, 1, fam.symmetric_tol) << fam.kind << " " << fam.order;
        if (fam.antisymmetric_hz > 0) {
            EXPECT_NEAR(f_anti / fam.antisymmetric_hz, 1, fam.antisymmetric_tol)
                << fam.kind << " " << fam.order;
        }
    }
}


TEST(ViaductModel, ShellModelModesAreAccurateAndItsFirstBendingIsTheDocumentedOne) {
    // The box in shells (27 145 dofs): an eigen-solve check as deal.II's
    // tests do it, on the first modes. The shapes are M-orthonormal and each
    // satisfies K phi = omega^2 M phi to a small residual. The first vertical
    // bending family is where docs/bridge.md says the model (not calibrated:
    // the beam model's dimensions) puts it, 3.79 / 3.27 Hz, Table 1's
    // 4.14 / 3.62 Hz less 8.5% / 9.7%.
    const ViaductModel v = readViaductModel(kSesiaShell);
    const FeSystem sys = assembleFeSystem(v.fe);
    ModeRequest r;
    r.count = kShellModes;
    const auto t0 = std::chrono::steady_clock::now();
    const ModalSolution sol = solveModes(sys.K, sys.M, r, kSesiaShell);
    RecordProperty("solve_s", std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    ASSERT_EQ(sol.omega2.size(), kShellModes);
    EXPECT_GE(sol.sturm_count, kShellModes);
    const double orthonormality = calcMaxOrthonormalityError(sys.M, sol.shapes);
    const double residual = calcMaxRelativeResidual(sys.K, sys.M, sol.omega2, sol.shapes);
    auto text = [](double x) {
        std::ostringstream o;
        o << x;
        return o.str();
    };
    RecordProperty("orthonormality_error", text(orthonormality));
    RecordProperty("relative_residual", text(residual));
    // deal.II's bounds for its eigen-solver tests; measured 2e-15 and 4e-12.
    EXPECT_LT(orthonormality, 1e-8);
    EXPECT_LT(residual, 1e-8);

    double best = -2, worst = 2, f_sym = 0, f_anti = 0;
    for (int i = 0; i < kShellModes; ++i) {
        const ViaductModeShape s = classifyViaductMode(v, sys, sol.shapes.col(i));
        if (s.kind != "vertical bending" || s.order != 1) continue;
        const double p = calcSpans123Phase(s), f = std::sqrt(sol.omega2[i]) / kTwoPi;
        if (p > best) best = p, f_sym = f;
        if (p < worst) worst = p, f_anti = f;
    }
    RecordProperty("first_bending_symmetric_hz", std::to_string(f_sym));
    RecordProperty("first_bending_antisymmetric_hz", std::to_string(f_anti));
    // The symmetrical member is the 7th mode, the anti-symmetrical the 1st.
    EXPECT_NEAR(f_sym, 3.78, kShellFrequencyTolerance_hz);
    EXPECT_NEAR(f_anti, 3.26, kShellFrequencyTolerance_hz);
    // Not calibrated: short of Table 1 by what docs/bridge.md says.
    EXPECT_NEAR(f_sym / 4.14 - 1, -0.085, 0.005);
    EXPECT_NEAR(f_anti / 3.62 - 1, -0.097, 0.005);
}

}  // namespace
}  // namespace tb

namespace tb {
namespace {

TEST(ViaductModel, TheBeamSpanModelHasTable4sBendingAndFirstTorsion) {
    // bridge/sesia/span2-beam.toml, span 2 alone with its rails and ballast
    // held at both ends (Fig. 11), its box one beam, against Table 4's
    // calculated column (2%) and the span's "about 1380 t" (3%). A beam has
    // no distortion: its second torsion (17.8 Hz) is not Table 4's 14.56 Hz
    // (docs/bridge.md), and this test does not claim it.
    const std::string file = test::getSourcePath("bridge/sesia/span2-beam.toml");
    const ViaductModel v = readViaductModel(file);
    ASSERT_EQ(v.spans, 1);
    EXPECT_NEAR(v.span_mass_kg[0] / 1380e3, 1, 0.03);
    const FeSystem sys = assembleFeSystem(v.fe);
    const ModalSolution sol = solveCheckedModes(sys, 8, file);
    std::map<std::pair<std::string, int>, double> lowest;  // per (kind, order)
    for (int i = 0; i < sol.omega2.size(); ++i) {
        const ViaductModeShape s = classifyViaductMode(v, sys, sol.shapes.col(i));
        lowest.emplace(std::pair{s.kind, s.order}, std::sqrt(sol.omega2[i]) / kTwoPi);
        EXPECT_EQ(s.description.find(", span 2"), s.description.size() - 8) << s.description;
    }
    for (const auto& [kind, order, hz] : {std::tuple{"vertical bending", 1, 4.15}, std::tuple{"torsion", 1, 9.01},
                                          std::tuple{"vertical bending", 2, 10.27}}) {
        ASSERT_TRUE(lowest.count({kind, order})) << kind << " " << order;
        EXPECT_NEAR(lowest.at({kind, order}) / hz, 1, 0.02) << kind << " " << order;
    }
}

// Table 4's four families of a one-span model, in its order: each family's
// key and frequency (Hz; NAN where none is among the modes).
std::vector<std::pair<std::string, double>> findTable4Hz(const ViaductModel& v, const FeSystem& sys,
                                                         const ModalSolution& sol) {
    std::vector<ViaductModeShape> shapes;
    for (int i = 0; i < sol.omega2.size(); ++i) shapes.push_back(classifyViaductMode(v, sys, sol.shapes.col(i)));
    std::vector<std::pair<std::string, double>> hz;
    for (const Table1Family& f : findTable1Families(shapes))
        hz.emplace_back(f.key, f.symmetric_mode >= 0 ? std::sqrt(sol.omega2[f.symmetric_mode]) / kTwoPi : NAN);
    return hz;
}

// The study's span model, span2.toml (shells and solids), solved for the modes up to its second torsion.
constexpr int kSpanModes = 16;
const std::string kStudySpan = test::getSourcePath("bridge/sesia/span2.toml");

TEST(ViaductModel, TheStudysElementsMakeAConsistentSpan) {
    // bridge/sesia/span2.toml: shells, solids, beams, springs and masses in
    // one span. Its mass bookkeeping (per node, from each element) against
    // the assembled mass matrix (a rigid vertical translation's kinetic
    // mass); the solve's residuals and M-orthonormality; Table 4's four
    // families (the acceptance: 2%), each from its shape; a description naming span 2.
    const ViaductModel v = readViaductModel(kStudySpan);
    ASSERT_EQ(v.spans, 1);
    EXPECT_FALSE(v.fe.solids.empty());
    EXPECT_NEAR(v.span_mass_kg[0] / 1380e3, 1, 0.01);
    EXPECT_NEAR(calcRigidVerticalMass(v) / v.span_mass_kg[0], 1, 1e-9);

    const FeSystem sys = assembleFeSystem(v.fe);
    const ModalSolution sol = solveCheckedModes(sys, kSpanModes, kStudySpan);
    const double table4_hz[] = {4.15, 9.01, 10.27, 14.56};
    const std::vector<std::pair<std::string, double>> hz = findTable4Hz(v, sys, sol);
    for (size_t k = 0; k < hz.size(); ++k) EXPECT_NEAR(hz[k].second / table4_hz[k], 1, 0.02) << hz[k].first;
    // The far end sliding laterally: the lowest mode is lateral, below the
    // first bending, as the study's 300 modes begin at 2.78 Hz.
    EXPECT_EQ(classifyViaductMode(v, sys, sol.shapes.col(0)).description, "lateral bending 1, span 2");
    EXPECT_LT(std::sqrt(sol.omega2[0]) / kTwoPi, 4.15);
}

TEST(ViaductModel, TheStudysSpanModelIsConvergedAcrossItsSection) {
    // span2.toml's mesh lines, at most 0.5 m apart across the section and
    // over the webs' height, halved once: Table 4's bending families and first
    // torsion move by less than 1% (measured -0.7%, -0.4%, -0.6%: the
    // section's mesh is where the span model's discretisation error sits;
    // along the span, docs/bridge.md). Not the second torsion: it shares its
    // twist with lateral and local modes within 14-15.1 Hz, and which of them
    // carries most of it changes with the mesh (docs/bridge.md).
    std::ifstream in(kStudySpan);
    std::string text{std::istreambuf_iterator<char>(in), {}};
    const std::string from = "max_shell_width_m = 0.5 ";
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    const std::string fine = test::getTestDir() + "/span2_fine_section.toml";
    std::ofstream(fine) << text.replace(at, from.size(), "max_shell_width_m = 0.25");
    std::vector<std::vector<std::pair<std::string, double>>> hz;
    for (const std::string& file : {kStudySpan, fine}) {
        const ViaductModel v = readViaductModel(file);
        const FeSystem sys = assembleFeSystem(v.fe);
        hz.push_back(findTable4Hz(v, sys, solveCheckedModes(sys, 8, file)));  // up to the second bending
    }
    for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(hz[1][k].second / hz[0][k].second, 1, 0.01) << hz[0][k].first;
}

TEST(ViaductModel, ASolidBallastRunsOnOverThePiers) {
    // The seven-span model with solid decks (sesia-solid.toml), cut to two
    // coarse spans: each span's mass is the other's (the gap's bricks shared
    // half and half), the bookkeeping is the assembled mass matrix's, and
    // the first bending comes as two patterns, in phase and against each
    // other, that the ballast over the pier tells apart (it strains in one).
    std::ifstream in(test::getSourcePath("bridge/sesia/sesia-solid.toml"));
    std::string text{std::istreambuf_iterator<char>(in), {}};
    for (const auto& [from, to] : {std::pair{"spans = 7", "spans = 2"},
                                   std::pair{"elements_per_span = 24", "elements_per_span = 8"},
                                   std::pair{"max_shell_width_m = 1.0", "max_shell_width_m = 3.0"}}) {
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, std::string(from).size(), to);
    }
    const std::string path = test::getTestDir() + "/two_solid_spans.toml";
    std::ofstream(path) << text;
    const ViaductModel v = readViaductModel(path);
    ASSERT_EQ(v.spans, 2);
    EXPECT_NEAR(v.span_mass_kg[0] / v.span_mass_kg[1], 1, 1e-9);
    EXPECT_NEAR(calcRigidVerticalMass(v) / (v.span_mass_kg[0] + v.span_mass_kg[1]), 1, 1e-9);

    const FeSystem sys = assembleFeSystem(v.fe);
    ModeRequest r;
    r.count = 6;
    const ModalSolution sol = solveModes(sys.K, sys.M, r, path);
    EXPECT_LT(calcMaxRelativeResidual(sys.K, sys.M, sol.omega2, sol.shapes), 1e-8);
    std::vector<double> phases, hz;
    for (int i = 0; i < sol.omega2.size(); ++i) {
        const ViaductModeShape m = classifyViaductMode(v, sys, sol.shapes.col(i));
        if (m.kind == "vertical bending" && m.order == 1) {
            phases.push_back(calcSpans123Phase(m));
            hz.push_back(std::sqrt(sol.omega2[i]) / kTwoPi);
        }
    }
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_LT(phases[0] * phases[1], -0.8);  // one in phase, one against
    EXPECT_GT(std::abs(hz[1] / hz[0] - 1), 0.02) << hz[0] << " " << hz[1];
}

TEST(ViaductModel, SolidDecksRefuseOverlappingBricks) {
    // The ballast's bricks may not reach the panels', the top flanges may
    // not stand out of the slab: each named at its line.
    std::ifstream in(kStudySpan);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    for (const auto& [from, to, what] :
         {std::tuple{"width_m = 11.0", "width_m = 13.2", "room for the lateral panels"},
          std::tuple{"top_flange_width_m = 0.8", "top_flange_width_m = 4.5", "must lie under the slab"}})
        expectViaductError(text, from, to, what);
}

TEST(ViaductModel, ACrossFrameStrutNeedsBothItsDimensions) {
    // span2.toml with one of its strut's two dimensions left out: the other
    // is refused at its line (the removal moves the thickness up to the depth's).
    std::ifstream in(kStudySpan);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    for (const auto& [removed, left] : {std::pair{"strut_depth_m = ", "strut_thickness_m"},
                                        std::pair{"strut_thickness_m = ", "strut_depth_m"}})
        expectViaductError(text, findLine(text, removed), "", std::string(left) + " needs", "strut_depth_m = ");
}

TEST(ViaductModel, BadDescriptionsNameTheLine) {
    std::ifstream in(kSesia);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    const std::string bearings = "fixed_bearings = \"paired\"";
    const std::string shell_only = "applies to girder_model = \"shell\" only";
    expectViaductError(text, bearings, "girder_model = \"solid\"", "girder_model must be");
    expectViaductError(text, bearings, "max_shell_width_m = 1.0", shell_only);
    expectViaductError(text, bearings, "deck_model = \"solid\"", shell_only);
    expectViaductError(text, "torsion_factor = 0.27", "web_stiffeners = 2", shell_only);
    expectViaductError(text, bearings, "lateral_bearings = \"none\"", "lateral_bearings must be");
    expectViaductError(text, "torsion_factor = 0.27", "torsion_factor = 1.5", "torsion_factor must lie in (0, 1]");
    expectViaductError(text, "web_thickness_m = 0.0101", "web_thickness_m = -0.0101", "web_thickness_m");
    expectViaductError(text, "width_m = 13.6", "width_m = 5.0", "must reach over the outer webs");
    expectViaductError(text, "spans = 7", "first_span_number = 0\nspans = 7", "first_span_number: expected an integer from 1 to 99");
    expectViaductError(text, "spans = 7\nspan_length_m = 46.0\npier_gap_m = 0.57",
                       "pier_gap_m = 0.57\nspans = 1\nspan_length_m = 46.0", "pier_gap_m applies to more than one span");
}

}  // namespace
}  // namespace tb
