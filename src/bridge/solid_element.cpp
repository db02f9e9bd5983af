#include "bridge/solid_element.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tb {
namespace {

constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
constexpr double kGauss = 0.5773502691896258;  // 1/sqrt(3)

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct Point {
    Eigen::Matrix<double, 8, 1> N;
    Eigen::Matrix<double, 3, 8> dN;  // d/dx, d/dy, d/dz of each N
    Eigen::Matrix3d J;               // J(a, i) = d x_i / d xi_a
    double detJ;
};

Point evaluate(const std::array<Eigen::Vector3d, 8>& x, const Eigen::Vector3d& s) {
    Point p;
    Eigen::Matrix<double, 3, 8> dNs;
    for (int i = 0; i < 8; ++i) {
        const double a = 1 + s[0] * kXi[i], b = 1 + s[1] * kEta[i], c = 1 + s[2] * kZeta[i];
        p.N[i] = a * b * c / 8;
        dNs(0, i) = kXi[i] * b * c / 8;
        dNs(1, i) = kEta[i] * a * c / 8;
        dNs(2, i) = kZeta[i] * a * b / 8;
    }
    p.J.setZero();
    for (int i = 0; i < 8; ++i) p.J += dNs.col(i) * x[i].transpose();
    p.detJ = p.J.determinant();
    p.dN = p.J.inverse() * dNs;
    return p;
}

std::array<Eigen::Vector3d, 8> getGaussPoints() {
    std::array<Eigen::Vector3d, 8> g;
    for (int i = 0; i < 8; ++i) g[i] = kGauss * Eigen::Vector3d(kXi[i], kEta[i], kZeta[i]);
    return g;
}

// Engineering strain (xx yy zz xy yz zx) of a displacement field
// phi(x) along each global axis, from the gradient g of phi: columns ux uy uz.
Eigen::Matrix<double, 6, 3> calcStrainOf(const Eigen::Vector3d& g) {
    Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
    for (int d = 0; d < 3; ++d) {
        const int e = (d + 1) % 3;  // shear row 3 + d couples axes d and e
        B(d, d) = g[d];
        B(3 + d, d) = g[e];
        B(3 + d, e) = g[d];
    }
    return B;
}

Matrix6d calcElasticity(const Material& m) {
    const double lambda = m.getLambda(), G = m.getG();
    Matrix6d D = Matrix6d::Zero();
    D.topLeftCorner<3, 3>().setConstant(lambda);
    D.topLeftCorner<3, 3>().diagonal().array() += 2 * G;
    D.bottomRightCorner<3, 3>().diagonal().setConstant(G);
    return D;
}

}  // namespace

double calcSolidVolume(const std::array<Eigen::Vector3d, 8>& x) {
    double volume = 0;
    for (const Eigen::Vector3d& g : getGaussPoints()) volume += evaluate(x, g).detJ;  // Gauss weights are 1
    return volume;
}

std::string checkSolidGeometry(const std::array<Eigen::Vector3d, 8>& x) {
    double size = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j) size = std::max(size, (x[i] - x[j]).norm());
    for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j)
            if ((x[i] - x[j]).norm() <= 1e-9 * size) return "two of its nodes coincide";
    const double tiny = 1e-9 * size * size * size;
    const double volume = calcSolidVolume(x);
    if (volume < -tiny)
        return "its volume is negative: its node order is mirrored (nodes 0-3 must turn "
               "right-handed about the direction to node 4)";
    if (volume <= tiny) return "its volume is zero";
    for (int i = 0; i < 8; ++i)
        if (!(evaluate(x, Eigen::Vector3d(kXi[i], kEta[i], kZeta[i])).detJ > tiny))
            return "its Jacobian is not positive at its node " + std::to_string(i) +
                   ": its nodes are out of order or it is too distorted";
    for (const Eigen::Vector3d& g : getGaussPoints())
        if (!(evaluate(x, g).detJ > tiny))
            return "its Jacobian is not positive inside it: it is too distorted";
    return "";
}

SolidMatrices calcSolidMatrices(const Material& m, const std::array<Eigen::Vector3d, 8>& x) {
    const Matrix6d D = calcElasticity(m);
    const Point centre = evaluate(x, Eigen::Vector3d::Zero());
    const Eigen::Matrix3d J0inv = centre.J.inverse();

    SolidMatrices r;
    r.K.setZero();
    r.M.setZero();
    Eigen::Matrix<double, 9, 9> Kii = Eigen::Matrix<double, 9, 9>::Zero();
    Eigen::Matrix<double, 24, 9> Kci = Eigen::Matrix<double, 24, 9>::Zero();
    for (const Eigen::Vector3d& s : getGaussPoints()) {
        const Point p = evaluate(x, s);
        const double w = p.detJ;  // Gauss weights are 1
        Eigen::Matrix<double, 6, 24> Bc;
        for (int i = 0; i < 8; ++i) Bc.block<6, 3>(0, 3 * i) = calcStrainOf(p.dN.col(i));
        // Incompatible mode a is 1 - s_a^2: its natural gradient -2 s_a e_a,
        // mapped with the centre's Jacobian and scaled by det J0 / det J
        // (Taylor), so that its strain integrates to zero over any element
        // and cannot disturb a constant strain.
        Eigen::Matrix<double, 6, 9> Bi;
        for (int a = 0; a < 3; ++a) {
            const Eigen::Vector3d g =
                J0inv.col(a) * (-2 * s[a]) * (centre.detJ / p.detJ);
            Bi.block<6, 3>(0, 3 * a) = calcStrainOf(g);
        }
        r.K += Bc.transpose() * D * Bc * w;
        Kci += Bc.transpose() * D * Bi * w;
        Kii += Bi.transpose() * D * Bi * w;
        const Eigen::Matrix<double, 8, 8> NN = p.N * p.N.transpose() * (m.density_kg_m3 * w);
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j) r.M.block<3, 3>(3 * i, 3 * j).diagonal().array() += NN(i, j);
    }
    r.K -= Kci * Kii.ldlt().solve(Kci.transpose());
    r.K = (r.K + r.K.transpose()).eval() / 2;
    return r;
}

}  // namespace tb
