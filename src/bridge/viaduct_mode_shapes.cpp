#include "bridge/viaduct_mode_shapes.h"

#include "common/units.h"

#include <Eigen/QR>

#include <cmath>
#include <sstream>

namespace tb {

ViaductModeShape classifyViaductMode(const ViaductModel& v, const FeSystem& sys,
                                     const Eigen::VectorXd& shape) {
    const Eigen::VectorXd u = sys.T * shape;
    // The rigid-section motion (w, theta, v) that best fits, by least
    // squares, the uy, uz of a set of nodes of a station, v read on the box's
    // axis (mid-height of its closed cells, about which a box twists): a
    // twist about the box is torsion and the box's sway lateral, whether the
    // deck's mass above it rocks about the bearings or about its centre of
    // mass; theta weighed by the deck's radius of gyration r, so that w^2,
    // (r theta)^2 and v^2 compare like kinetic energies. With weights (the
    // nodes' masses), the fit's residual is the kinetic energy of the
    // section's deformation, up to the factor omega^2 / 2.
    auto fitRigidSection = [&](const std::vector<int>& nodes, bool weighted, double* residual) {
        Eigen::MatrixXd A(2 * nodes.size(), 3);
        Eigen::VectorXd b(2 * nodes.size());
        for (size_t i = 0; i < nodes.size(); ++i) {
            const Eigen::Vector3d& x = v.fe.nodes_m[nodes[i]];
            const double w = weighted ? std::sqrt(v.node_mass_kg[nodes[i]]) : 1;
            A.row(2 * i) << 0, w * (v.box_axis_z_m - x.z()), w;
            A.row(2 * i + 1) << w, w * x.y(), 0;
            b[2 * i] = w * u[6 * nodes[i] + 1];
            b[2 * i + 1] = w * u[6 * nodes[i] + 2];
        }
        const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
        if (residual) *residual = (A * c - b).squaredNorm();
        return c;
    };
    // Per span, the motion of the closed cells at each station (the flapping
    // of the slab's cantilevers is not the box's twist); how much of the
    // whole deck's kinetic energy is not a rigid motion of its section says
    // how much the section deforms (thin webs breathing carry little of it).
    ViaductModeShape r;
    std::vector<std::vector<Eigen::Vector3d>> motion(v.spans);  // (w, r theta, v)
    double deformation = 0, total = 0;
    for (const ViaductStation& s : v.stations) {
        double residual;
        fitRigidSection(s.deck, true, &residual);
        deformation += residual;
        for (int n : s.deck)
            total += v.node_mass_kg[n] * (u[6 * n + 1] * u[6 * n + 1] + u[6 * n + 2] * u[6 * n + 2]);
        const Eigen::Vector3d c = fitRigidSection(s.box, false, nullptr);
        motion[s.span].emplace_back(c[0], c[1] * v.radius_of_gyration_m, c[2]);
    }
    Eigen::Vector3d energy = Eigen::Vector3d::Zero();
    std::vector<double> span_energy(v.spans, 0);
    for (int sp = 0; sp < v.spans; ++sp)
        for (const Eigen::Vector3d& m : motion[sp]) {
            energy += m.cwiseAbs2();
            span_energy[sp] += m.squaredNorm();
        }
    int k;
    energy.maxCoeff(&k);
    static const char* kKinds[] = {"vertical bending", "torsion", "lateral bending"};
    // A mode in which the sections deform more than they move is local
    // (plates of the box or the slab, cross-section distortion).
    r.kind = deformation > 0.5 * total ? "local" : kKinds[k];

    // Order: the simply supported shape sin(n pi xi) that motion projects on
    // most, in the span that moves most (counting its sign changes would
    // count the wiggles a plate mode adds near a bearing).
    int top = 0;
    for (int sp = 1; sp < v.spans; ++sp)
        if (span_energy[sp] > span_energy[top]) top = sp;
    const int stations = motion[top].size();
    auto project = [&](int sp, int n) {
        double a = 0;
        for (int j = 0; j < stations; ++j) a += motion[sp][j][k] * std::sin(n * kPi * j / (stations - 1));
        return a;
    };
    double best = -1;
    for (int n = 1; n <= (stations - 1) / 2; ++n)
        if (std::abs(project(top, n)) > best) best = std::abs(project(top, n)), r.order = n;
    // Span amplitudes: projection on sin(order pi xi), the simply supported shape.
    double largest = 0;
    for (int sp = 0; sp < v.spans; ++sp) {
        r.span_amplitude.push_back(project(sp, r.order));
        largest = std::max(largest, std::abs(r.span_amplitude.back()));
    }
    std::ostringstream d;
    d << r.kind << " " << r.order;
    for (double& a : r.span_amplitude) a /= largest;
    if (v.spans == 1) {
        d << ", span " << v.first_span_number;  // one span has no phase pattern
    } else {
        d << ", spans " << v.first_span_number << "-" << v.first_span_number + v.spans - 1 << ":";
        for (double a : r.span_amplitude) d << " " << (std::abs(a) < 0.05 ? "0" : a > 0 ? "+" : "-");
    }
    r.description = d.str();
    return r;
}

double calcSpans123Phase(const ViaductModeShape& s) {
    // Mirror images about a pier have span amplitudes of equal sign for odd
    // orders and of opposite sign for even ones (sin(n pi (1 - xi)) = (-1)^(n+1) sin(n pi xi)).
    const double mirror = s.order % 2 == 1 ? 1 : -1;
    const std::vector<double>& a = s.span_amplitude;
    if (a.size() < 2) return 1;
    if (a.size() == 2) return mirror * 2 * a[0] * a[1] / (a[0] * a[0] + a[1] * a[1]);
    return mirror * 2 * (a[0] * a[1] + a[1] * a[2]) /
           (a[0] * a[0] + 2 * a[1] * a[1] + a[2] * a[2]);
}

}  // namespace tb
