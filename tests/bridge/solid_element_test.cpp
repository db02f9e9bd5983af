// The eight-node solid against closed forms: rigid-body motions, the
// patch test on a distorted mesh, a cantilever against Timoshenko (no locking
// with one element through the depth), the exact modes of a block on
// rollers, the mass of a frustum, a thin Kirchhoff plate, refused geometry.
#include "bridge/solid_element.h"

#include "bridge/fe_assembly.h"
#include "bridge/modal_solver.h"
#include "bridge/mode_checks.h"
#include "common/units.h"
#include "io/input_error.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace tb {
namespace {

using Hex = std::array<Eigen::Vector3d, 8>;
using Matrix24d = Eigen::Matrix<double, 24, 24>;

SolidMaterial makeSteel(double poisson = 0.3) {
    SolidMaterial m;
    m.name = "steel";
    m.E_Pa = 2.1e11;
    m.poisson = poisson;
    m.density_kg_m3 = 7850;
    return m;
}

// The unit cube's corners in the element's node order.
Hex makeUnitCube() {
    Hex x;
    for (int i = 0; i < 8; ++i) x[i] << (i + 1) / 2 % 2, i / 2 % 2, i / 4;
    return x;
}

// A block of nx x ny x nz solids over the map (i/nx, j/ny, k/nz) -> position.
FeModel makeBlock(const SolidMaterial& mat, int nx, int ny, int nz,
                  const std::function<Eigen::Vector3d(double, double, double)>& at) {
    FeModel m;
    m.source = "test block";
    m.solid_materials.push_back(mat);
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                m.nodes_m.push_back(at(double(i) / nx, double(j) / ny, double(k) / nz));
    auto node = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                FeSolid s;
                s.material = 0;
                for (int c = 0; c < 8; ++c) {
                    const Eigen::Vector3d u = makeUnitCube()[c];
                    s.nodes[c] = node(i + int(u.x()), j + int(u.y()), k + int(u.z()));
                }
                m.solids.push_back(s);
            }
    return m;
}

struct Modes {
    std::vector<double> hz;
    double orthonormality_error;
};

Modes calcModes(const FeModel& m, int count) {
    const FeSystem sys = assembleFeSystem(m);
    ModeRequest r;
    r.count = count;
    const ModalSolution sol = solveModes(sys.K, sys.M, r, m.source);
    Modes modes;
    for (int i = 0; i < count; ++i) modes.hz.push_back(std::sqrt(sol.omega2[i]) / kTwoPi);
    modes.orthonormality_error = calcMaxOrthonormalityError(sys.M, sol.shapes);
    return modes;
}

TEST(SolidElement, RigidBodyMotionsAreStrainFree) {
    Hex x = makeUnitCube();
    const Eigen::Vector3d shifts[8] = {{0.1, -0.05, 0.02}, {0.3, 0.1, -0.1}, {0.1, 0.2, 0.05},
                                       {-0.2, -0.1, 0.1}, {0.05, 0.1, 0.3}, {-0.1, 0.05, 0.2},
                                       {0.2, 0.3, -0.1}, {0.1, -0.2, 0.1}};
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for (int i = 0; i < 8; ++i) x[i] = R * Eigen::Vector3d(2 * x[i].x(), x[i].y(), 0.5 * x[i].z()) +
                                       shifts[i] + Eigen::Vector3d(1, -2, 3);
    ASSERT_EQ(checkSolidGeometry(x), "");
    const SolidMatrices e = calcSolidMatrices(makeSteel(), x);
    EXPECT_LT((e.K - e.K.transpose()).norm(), 1e-14 * e.K.norm());
    for (int d = 0; d < 6; ++d) {
        Eigen::Matrix<double, 24, 1> r;
        Eigen::Vector3d theta = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();
        (d < 3 ? shift : theta)[d % 3] = 1;
        for (int i = 0; i < 8; ++i) r.segment<3>(3 * i) = shift + theta.cross(x[i]);
        EXPECT_LT(r.dot(e.K * r), 1e-12 * e.K.norm() * r.squaredNorm()) << "rigid motion " << d;
    }
    Eigen::SelfAdjointEigenSolver<Matrix24d> eig(e.K);
    const double largest = eig.eigenvalues()[23];
    int zero = 0;
    for (int i = 0; i < 24; ++i) zero += std::abs(eig.eigenvalues()[i]) < 1e-10 * largest;
    EXPECT_EQ(zero, 6);
    EXPECT_GT(eig.eigenvalues()[6], 1e-4 * largest);      // no spurious mechanism
    EXPECT_GT(eig.eigenvalues()[0], -1e-10 * largest);    // semi-definite
}

TEST(SolidElement, PatchTestOnADistortedMesh) {
    // A 3 x 3 x 3 block with every node but the corners moved by up to a
    // fifth of an element: a linear displacement field imposed on the
    // boundary nodes must be reproduced exactly at the eight inner nodes.
    const int n = 3;
    FeModel m = makeBlock(makeSteel(), n, n, n, [&](double u, double v, double w) {
        const Eigen::Vector3d p(u, v, w);
        const bool corner = (p.array() * (1 - p.array())).abs().maxCoeff() < 1e-12;
        if (corner) return p;
        const Eigen::Vector3d phase = 7.3 * p + Eigen::Vector3d(0.4, 1.9, 2.6);
        return Eigen::Vector3d(p + 0.2 / n * Eigen::Vector3d(std::sin(3.1 * phase.sum()),
                                                             std::cos(5.7 * phase.y() + phase.x()),
                                                             std::sin(4.3 * phase.z() - phase.y())));
    });
    for (const FeSolid& e : m.solids) {
        Hex x;
        for (int i = 0; i < 8; ++i) x[i] = m.nodes_m[e.nodes[i]];
        ASSERT_EQ(checkSolidGeometry(x), "");
    }
    const int nodes = m.nodes_m.size();
    const FeSystem sys = assembleFeSystem(m);
    ASSERT_EQ(sys.K.rows(), 3 * nodes);  // translations only
    const Eigen::MatrixXd K = sys.T * Eigen::MatrixXd(sys.K) * sys.T.transpose();
    Eigen::Matrix3d grad;
    grad << 1, 2, -1.5, -0.5, 0.8, 1.2, 0.3, -2, 0.6;
    grad *= 1e-3;
    const Eigen::Vector3d constant(1e-3, -2e-3, 0.5e-3);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m.getDofCount());
    std::vector<int> free;
    for (int i = 0; i < nodes; ++i) {
        u.segment<3>(6 * i) = constant + grad * m.nodes_m[i];
        const int a = i % (n + 1), b = i / (n + 1) % (n + 1), c = i / (n + 1) / (n + 1);
        const bool inner = a > 0 && a < n && b > 0 && b < n && c > 0 && c < n;
        for (int d = 0; d < 3 && inner; ++d) free.push_back(6 * i + d);
    }
    ASSERT_EQ(free.size(), 24u);
    const int nf = free.size();
    Eigen::MatrixXd Kff(nf, nf);
    Eigen::VectorXd rhs(nf);
    Eigen::VectorXd ub = u;
    for (int f : free) ub[f] = 0;
    const Eigen::VectorXd load = -K * ub;
    for (int a = 0; a < nf; ++a) {
        rhs[a] = load[free[a]];
        for (int b = 0; b < nf; ++b) Kff(a, b) = K(free[a], free[b]);
    }
    const Eigen::VectorXd solved = Kff.ldlt().solve(rhs);
    double worst = 0;
    for (int a = 0; a < nf; ++a) worst = std::max(worst, std::abs(solved[a] - u[free[a]]));
    EXPECT_LT(worst / u.cwiseAbs().maxCoeff(), 1e-10);
}

// A cantilever of depth h (along z) and width b, one solid through each:
// the root's nodes held in ux and uz (uy at one node only, so that the
// section contracts freely as in beam theory). `skew` moves the top nodes
// of the inner stations along the beam by +-skew element lengths
// (alternately).
FeModel makeCantilever(double L, double h, double b, int n, double skew = 0) {
    FeModel m = makeBlock(makeSteel(), n, 1, 1, [&](double u, double v, double w) {
        const int station = std::lround(u * n);
        const double shift = station > 0 && station < n ? (station % 2 ? skew : -skew) : 0;
        return Eigen::Vector3d(L * u + (w > 0.5 ? shift * L / n : 0), b * (v - 0.5), h * (w - 0.5));
    });
    for (int i = 0; i < static_cast<int>(m.nodes_m.size()); ++i)
        if (m.nodes_m[i].x() < 1e-9) m.supports.push_back({i, {true, i == 0, true, false, false, false}});
    return m;
}

// Tip deflection of a square cantilever under a load P shared by the tip's four nodes.
double calcCantileverTip(double L, double h, int n, double P, double skew = 0) {
    const FeModel m = makeCantilever(L, h, h, n, skew);
    std::vector<int> tip;
    for (int i = 0; i < static_cast<int>(m.nodes_m.size()); ++i)
        if (m.nodes_m[i].x() > L - 1e-9) tip.push_back(i);
    const FeSystem sys = assembleFeSystem(m);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(m.getDofCount());
    for (int i : tip) f[6 * i + 2] = -P / tip.size();
    const Eigen::SimplicialLDLT<SparseMatrix> ldlt(sys.K);
    const Eigen::VectorXd u = sys.T * ldlt.solve(sys.T.transpose() * f);
    double w = 0;
    for (int i : tip) w -= u[6 * i + 2] / tip.size();
    return w;
}

double calcTimoshenkoTip(double L, double h, double P) {
    const SolidMaterial s = makeSteel();
    const double I = std::pow(h, 4) / 12, A = h * h;
    return P * L * L * L / (3 * s.E_Pa * I) + P * L / (5.0 / 6 * s.getG() * A);
}

TEST(SolidElement, CantileverWithOneElementThroughTheDepthDoesNotLock) {
    const double h = 0.1, P = 1e3;
    for (const auto& [slenderness, elements] : {std::pair{10, 10}, std::pair{100, 20}}) {
        const double L = slenderness * h;
        const double ratio = calcCantileverTip(L, h, elements, P) / calcTimoshenkoTip(L, h, P);
        // Measured 0.42% (L/h = 10) and 0.07% (100); a locking element is off
        // by a third or more (a plain trilinear one: 0.65 and 0.093 of it).
        EXPECT_NEAR(ratio, 1, 0.01) << "L/h = " << slenderness;
    }
}

TEST(SolidElement, ThinCantileverVibratesAsEulerBernoulli) {
    // L / h = 100, elements five times as long as deep, twice as wide as
    // deep so that the first mode bends it in z: (1.8751^2 / 2 pi) sqrt(EI / (rho A L^4)).
    const double h = 0.02, b = 0.04, L = 2;
    const SolidMaterial s = makeSteel();
    const Modes modes = calcModes(makeCantilever(L, h, b, 20), 1);
    EXPECT_LT(modes.orthonormality_error, 1e-8);
    const double exact = 1.875104068711961 * 1.875104068711961 / kTwoPi *
                         std::sqrt(s.E_Pa * h * h / 12 / s.density_kg_m3) / (L * L);
    EXPECT_NEAR(modes.hz[0] / exact, 1, 2e-3);  // measured 3.6e-4: shear and rotary inertia at L/h = 100
}

TEST(SolidElement, CantileverOnADistortedMesh) {
    const double h = 0.1, L = 1, P = 1e3;
    // Taylor's correction keeps constant strain exact, not bending: 2.3% stiff.
    const double ratio = calcCantileverTip(L, h, 10, P, 0.1) / calcTimoshenkoTip(L, h, P);
    EXPECT_NEAR(ratio, 1, 0.03);
}

// The exact frequencies of an a x b x c block on rollers (normal
// displacement zero on every face): for each wave number
// k = pi (l/a, m/b, n/c), one dilatational mode c_p k when k != 0 and one
// shear mode c_s k per non-zero index beyond the first.
std::vector<double> calcRollerBlockHz(const SolidMaterial& s, double a, double b, double c) {
    const double E = s.E_Pa, nu = s.poisson, rho = s.density_kg_m3;
    const double cp = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
    const double cs = std::sqrt(E / (2 * (1 + nu) * rho));
    std::vector<double> hz;
    for (int l = 0; l < 8; ++l)
        for (int m = 0; m < 8; ++m)
            for (int n = 0; n < 8; ++n) {
                const int nonzero = (l > 0) + (m > 0) + (n > 0);
                if (nonzero == 0) continue;
                const double k = kPi * std::sqrt(std::pow(l / a, 2) + std::pow(m / b, 2) +
                                                 std::pow(n / c, 2));
                hz.push_back(cp * k / kTwoPi);
                for (int i = 1; i < nonzero; ++i) hz.push_back(cs * k / kTwoPi);
            }
    std::sort(hz.begin(), hz.end());
    return hz;
}

TEST(SolidElement, BlockOnRollersConvergesToExactElasticity) {
    const double a = 1.0, b = 0.8, c = 0.6;
    const SolidMaterial s = makeSteel();
    const std::vector<double> exact = calcRollerBlockHz(s, a, b, c);
    const int count = 8;
    std::vector<double> previous(count, 0);
    int coarser = 0;
    for (int refine : {1, 2, 3}) {
        FeModel m = makeBlock(s, 5 * refine, 4 * refine, 3 * refine, [&](double u, double v, double w) {
            return Eigen::Vector3d(a * u, b * v, c * w);
        });
        for (int i = 0; i < static_cast<int>(m.nodes_m.size()); ++i) {
            const Eigen::Vector3d& p = m.nodes_m[i];
            auto onFace = [](double x, double size) { return x < 1e-9 || x > size - 1e-9; };
            m.supports.push_back({i, {onFace(p.x(), a), onFace(p.y(), b), onFace(p.z(), c),
                                      false, false, false}});
        }
        const Modes modes = calcModes(m, count);
        EXPECT_LT(modes.orthonormality_error, 1e-8);
        for (int i = 0; i < count; ++i) {
            const double error = std::abs(modes.hz[i] / exact[i] - 1);
            if (coarser > 0) {  // as h^2
                const double order = std::pow(double(refine) / coarser, 2);
                // The measured ratios, 0.89-1.29 at the first refinement and
                // 1.00-1.01 at the second, are not yet asymptotic at the first.
                EXPECT_NEAR(previous[i] / error / order, 1, 0.35)
                    << "mode " << i << " refine " << refine;
            }
            previous[i] = error;
        }
        coarser = refine;
    }
    for (int i = 0; i < count; ++i) EXPECT_LT(previous[i], 1e-2) << "mode " << i;
}

TEST(SolidElement, MassIsDensityTimesVolume) {
    // A frustum of a square pyramid, turned and moved: its volume is
    // H (A^2 + A B + B^2) / 3.
    const double A = 1.0, B = 0.6, H = 0.8;
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 0.5, 2).normalized()).toRotationMatrix();
    Hex x;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d u = makeUnitCube()[i];
        const double side = u.z() > 0.5 ? B : A;
        x[i] = R * Eigen::Vector3d(side * (u.x() - 0.5), side * (u.y() - 0.5), H * u.z()) +
               Eigen::Vector3d(4, 5, -6);
    }
    ASSERT_EQ(checkSolidGeometry(x), "");
    const SolidMaterial s = makeSteel();
    const SolidMatrices e = calcSolidMatrices(s, x);
    const double mass = s.density_kg_m3 * H * (A * A + A * B + B * B) / 3;
    for (int d = 0; d < 3; ++d) {
        Eigen::Matrix<double, 24, 1> r = Eigen::Matrix<double, 24, 1>::Zero();
        for (int i = 0; i < 8; ++i) r[3 * i + d] = 1;
        EXPECT_NEAR(r.dot(e.M * r) / mass, 1, 1e-12) << "direction " << d;
    }
    EXPECT_LT((e.M - e.M.transpose()).norm(), 1e-14 * e.M.norm());
    Eigen::SelfAdjointEigenSolver<Matrix24d> eig(e.M);
    EXPECT_GT(eig.eigenvalues()[0], 1e-3 * eig.eigenvalues()[23]);
}

TEST(SolidElement, ThinPlateOfOneSolidThroughTheThicknessConvergesToKirchhoff) {
    // A simply supported square plate, a / t = 100, one solid through the
    // thickness: hard simple support (w and the tangential displacement held
    // on the edges' top and bottom nodes). The trilinear rotation's xy term
    // has no counterpart in dw/dx: a transverse shear that stiffens a plate
    // in twist, the more the wider the elements are than thick: 19% at 12.5
    // thicknesses, 1.5% at 6.25, 0.15% at 3.1 (a tenth at each halving;
    // asserted: at least fourfold, the rate of a second-order error).
    const double a = 1.0, t = 0.01;
    const SolidMaterial s = makeSteel();
    const double D = s.E_Pa * t * t * t / (12 * (1 - s.poisson * s.poisson));
    const double f11 = kPi * 2 / (a * a) * std::sqrt(D / (s.density_kg_m3 * t)) / 2;
    double previous = 1;
    for (int n : {8, 16, 32}) {  // elements 12.5, 6.25, 3.1 thicknesses wide
        FeModel m = makeBlock(s, n, n, 1, [&](double u, double v, double w) {
            return Eigen::Vector3d(a * u, a * v, t * w);
        });
        for (int i = 0; i < static_cast<int>(m.nodes_m.size()); ++i) {
            const Eigen::Vector3d& p = m.nodes_m[i];
            const bool x_edge = p.x() < 1e-9 || p.x() > a - 1e-9;
            const bool y_edge = p.y() < 1e-9 || p.y() > a - 1e-9;
            m.supports.push_back({i, {y_edge, x_edge, x_edge || y_edge, false, false, false}});
        }
        const Modes modes = calcModes(m, 1);
        EXPECT_LT(modes.orthonormality_error, 1e-8);
        const double error = std::abs(modes.hz[0] / f11 - 1);
        EXPECT_LT(error, previous / 4) << n << " x " << n;
        previous = error;
    }
    EXPECT_LT(previous, 3e-3);
}

TEST(SolidElement, SolidsAndBeamsShareNodesWithoutSingularity) {
    // A cube clamped on one face, with a beam from a free corner to a
    // clamped node: the cube's nodes have no rotations except the one the
    // beam reaches.
    FeModel m = makeBlock(makeSteel(), 1, 1, 1, [](double u, double v, double w) {
        return Eigen::Vector3d(u, v, w);
    });
    m.sections.push_back({"bar", 2.1e11, 8.1e10, 7850, 0.01, 1e-5, 1e-5, 2e-5});
    m.nodes_m.emplace_back(3, 0, 0);
    FeBeam bar;
    bar.node1 = 1;
    bar.node2 = 8;
    bar.section = 0;
    m.beams.push_back(bar);
    for (int i : {0, 2, 4, 6}) m.supports.push_back({i, {true, true, true, false, false, false}});
    m.supports.push_back({8, {true, true, true, true, true, true}});
    ASSERT_EQ(m.nodes_m[1], Eigen::Vector3d(1, 0, 0));
    const FeSystem sys = assembleFeSystem(m);
    EXPECT_EQ(sys.K.rows(), 4 * 3 + 3);  // four free corners, the beam's node turns
    EXPECT_NO_THROW(calcModes(m, 3));
}

TEST(SolidElement, ImpossibleGeometryIsRefused) {
    Hex mirrored = makeUnitCube();
    for (int i = 0; i < 4; ++i) std::swap(mirrored[i], mirrored[i + 4]);
    EXPECT_NE(checkSolidGeometry(mirrored).find("volume is negative"), std::string::npos)
        << checkSolidGeometry(mirrored);
    Hex collapsed = makeUnitCube();
    collapsed[6] = collapsed[7];
    EXPECT_EQ(checkSolidGeometry(collapsed), "two of its nodes coincide");
    Hex flat = makeUnitCube();
    for (int i = 4; i < 8; ++i) flat[i] = flat[i - 4] + Eigen::Vector3d(0.3, 0.2, 0);
    EXPECT_EQ(checkSolidGeometry(flat), "its volume is zero");
    Hex twisted = makeUnitCube();  // node 6 pushed through the bottom face
    twisted[6] = Eigen::Vector3d(0.2, 0.2, -0.5);
    EXPECT_NE(checkSolidGeometry(twisted).find("Jacobian is not positive"), std::string::npos)
        << checkSolidGeometry(twisted);

    FeModel m = makeBlock(makeSteel(), 2, 1, 1, [](double u, double v, double w) {
        return Eigen::Vector3d(u, v, w);
    });
    std::swap(m.solids[1].nodes[0], m.solids[1].nodes[4]);
    try {
        assembleFeSystem(m);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("solid 1: "), std::string::npos) << e.what();
    }
    m = makeBlock(makeSteel(0.5), 1, 1, 1, [](double u, double v, double w) {
        return Eigen::Vector3d(u, v, w);
    });
    EXPECT_THROW(assembleFeSystem(m), InputError);
}

}  // namespace
}  // namespace tb
