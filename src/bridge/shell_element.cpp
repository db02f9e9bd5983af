#include "bridge/shell_element.h"

#include <Eigen/Dense>

#include <cmath>

namespace tb {
namespace {

constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};
constexpr double kGauss = 0.5773502691896258;  // 1/sqrt(3)
// Drilling stiffness as a fraction of G t: enough to make the rotation about
// the normal determinate, too little to stiffen the membrane.
constexpr double kDrilling = 1e-3;

struct Frame {
    Eigen::Matrix3d R;  // rows: local x, y, normal in global axes
    Eigen::Matrix<double, 4, 2> xy;
    double size;  // the longer diagonal
};

Frame calcFrame(const std::array<Eigen::Vector3d, 4>& x) {
    Frame f;
    const Eigen::Vector3d c = (x[0] + x[1] + x[2] + x[3]) / 4;
    const Eigen::Vector3d d1 = x[2] - x[0], d2 = x[3] - x[1];
    const Eigen::Vector3d n = d1.cross(d2).normalized();
    Eigen::Vector3d e1 = (x[1] + x[2] - x[0] - x[3]) / 2;
    e1 = (e1 - e1.dot(n) * n).normalized();
    f.R.row(0) = e1;
    f.R.row(1) = n.cross(e1);
    f.R.row(2) = n;
    for (int i = 0; i < 4; ++i) f.xy.row(i) = (f.R * (x[i] - c)).head<2>();
    f.size = std::max(d1.norm(), d2.norm());
    return f;
}

struct Point {
    Eigen::Vector4d N, dNx, dNy;
    Eigen::Matrix2d J;  // [[dx/dxi, dy/dxi], [dx/deta, dy/deta]]
    double detJ;
};

Point evaluate(const Frame& f, double xi, double eta) {
    Point p;
    Eigen::Matrix<double, 2, 4> dN;
    for (int i = 0; i < 4; ++i) {
        p.N[i] = (1 + xi * kXi[i]) * (1 + eta * kEta[i]) / 4;
        dN(0, i) = kXi[i] * (1 + eta * kEta[i]) / 4;
        dN(1, i) = kEta[i] * (1 + xi * kXi[i]) / 4;
    }
    p.J = dN * f.xy;
    p.detJ = p.J.determinant();
    const Eigen::Matrix<double, 2, 4> d = p.J.inverse() * dN;
    p.dNx = d.row(0);
    p.dNy = d.row(1);
    return p;
}

// Local dofs per node: u v w (along local x, y, normal), rx ry rz.
int dof(int node, int d) { return 6 * node + d; }

// Covariant transverse shear at a tying point, as a row over the local dofs:
// g_xi = dw/dxi + beta . dx/dxi with beta_x = ry, beta_y = -rx.
Eigen::Matrix<double, 1, 24> calcCovariantShear(const Frame& f, double xi, double eta,
                                                 int direction) {
    const Point p = evaluate(f, xi, eta);
    Eigen::Matrix<double, 1, 24> row = Eigen::Matrix<double, 1, 24>::Zero();
    for (int i = 0; i < 4; ++i) {
        const double dNd = direction == 0 ? kXi[i] * (1 + eta * kEta[i]) / 4
                                          : kEta[i] * (1 + xi * kXi[i]) / 4;
        row[dof(i, 2)] = dNd;
        row[dof(i, 4)] = p.N[i] * p.J(direction, 0);
        row[dof(i, 3)] = -p.N[i] * p.J(direction, 1);
    }
    return row;
}

}  // namespace

std::string checkShellGeometry(const std::array<Eigen::Vector3d, 4>& x) {
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if ((x[i] - x[j]).norm() < 1e-9) return "two of its nodes coincide";
    const Frame f = calcFrame(x);
    for (int i = 0; i < 4; ++i)
        if (std::abs(f.R.row(2).dot(x[i] - (x[0] + x[1] + x[2] + x[3]) / 4)) > 1e-6 * f.size)
            return "its four nodes do not lie in one plane";
    for (double xi : {-1.0, 1.0})
        for (double eta : {-1.0, 1.0})
            if (!(evaluate(f, xi, eta).detJ > 1e-9 * f.size * f.size))
                return "it is not convex or its nodes are not in order around it";
    return "";
}

ShellMatrices calcShellMatrices(const ShellSection& s, const std::array<Eigen::Vector3d, 4>& x) {
    const Frame f = calcFrame(x);
    const double E = s.E_Pa, nu = s.poisson, t = s.thickness_m, G = E / (2 * (1 + nu));
    Eigen::Matrix3d D;
    D << 1, nu, 0, nu, 1, 0, 0, 0, (1 - nu) / 2;
    D *= E / (1 - nu * nu);
    const Eigen::Matrix3d Dm = D * t, Db = D * t * t * t / 12;
    const double Ds = 5.0 / 6 * G * t;

    // Assumed shear strains from the tying points A (0,-1), C (0,1) for
    // g_xi and D (-1,0), B (1,0) for g_eta.
    const Eigen::Matrix<double, 1, 24> gA = calcCovariantShear(f, 0, -1, 0),
                                       gC = calcCovariantShear(f, 0, 1, 0),
                                       gD = calcCovariantShear(f, -1, 0, 1),
                                       gB = calcCovariantShear(f, 1, 0, 1);
    const Point centre = evaluate(f, 0, 0);
    const Eigen::Matrix2d J0inv = centre.J.inverse();

    Matrix24d K = Matrix24d::Zero(), M = Matrix24d::Zero();
    Eigen::Matrix<double, 4, 4> Kii = Eigen::Matrix4d::Zero();
    Eigen::Matrix<double, 24, 4> Kci = Eigen::Matrix<double, 24, 4>::Zero();
    for (double xi : {-kGauss, kGauss})
        for (double eta : {-kGauss, kGauss}) {
            const Point p = evaluate(f, xi, eta);
            const double w = p.detJ;  // Gauss weights are 1
            Eigen::Matrix<double, 3, 24> Bm = Eigen::Matrix<double, 3, 24>::Zero(),
                                         Bb = Eigen::Matrix<double, 3, 24>::Zero();
            Eigen::Matrix<double, 1, 24> drill = Eigen::Matrix<double, 1, 24>::Zero();
            for (int i = 0; i < 4; ++i) {
                Bm(0, dof(i, 0)) = p.dNx[i];
                Bm(1, dof(i, 1)) = p.dNy[i];
                Bm(2, dof(i, 0)) = p.dNy[i];
                Bm(2, dof(i, 1)) = p.dNx[i];
                Bb(0, dof(i, 4)) = p.dNx[i];
                Bb(1, dof(i, 3)) = -p.dNy[i];
                Bb(2, dof(i, 4)) = p.dNy[i];
                Bb(2, dof(i, 3)) = -p.dNx[i];
                drill[dof(i, 5)] = p.N[i];
                drill[dof(i, 1)] = -p.dNx[i] / 2;
                drill[dof(i, 0)] = p.dNy[i] / 2;
            }
            // Incompatible modes 1 - xi^2, 1 - eta^2 in u and v, their
            // derivatives taken with the centre's Jacobian (Taylor's QM6
            // correction, so that the element passes the patch test).
            const Eigen::Vector2d dP1 = J0inv * Eigen::Vector2d(-2 * xi, 0) * (centre.detJ / p.detJ);
            const Eigen::Vector2d dP2 = J0inv * Eigen::Vector2d(0, -2 * eta) * (centre.detJ / p.detJ);
            Eigen::Matrix<double, 3, 4> Bi;  // internal dofs: u1 u2 v1 v2
            Bi << dP1[0], dP2[0], 0, 0,  //
                0, 0, dP1[1], dP2[1],    //
                dP1[1], dP2[1], dP1[0], dP2[0];
            Eigen::Matrix<double, 2, 24> Bs;
            Bs.row(0) = (1 - eta) / 2 * gA + (1 + eta) / 2 * gC;
            Bs.row(1) = (1 - xi) / 2 * gD + (1 + xi) / 2 * gB;
            Bs = (p.J.inverse() * Bs).eval();

            K += (Bm.transpose() * Dm * Bm + Bb.transpose() * Db * Bb +
                  Ds * Bs.transpose() * Bs + kDrilling * G * t * drill.transpose() * drill) * w;
            Kci += Bm.transpose() * Dm * Bi * w;
            Kii += Bi.transpose() * Dm * Bi * w;

            const double rho = s.density_kg_m3;
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    const double nn = p.N[i] * p.N[j] * w;
                    for (int d = 0; d < 3; ++d) {
                        M(dof(i, d), dof(j, d)) += rho * t * nn;
                        M(dof(i, 3 + d), dof(j, 3 + d)) += rho * t * t * t / 12 * nn;
                    }
                }
        }
    K -= Kci * Kii.ldlt().solve(Kci.transpose());

    Matrix24d T = Matrix24d::Zero();
    for (int b = 0; b < 8; ++b) T.block<3, 3>(3 * b, 3 * b) = f.R;
    ShellMatrices r;
    r.K = T.transpose() * K * T;
    r.K = (r.K + r.K.transpose()).eval() / 2;
    r.M = T.transpose() * M * T;
    return r;
}

}  // namespace tb
