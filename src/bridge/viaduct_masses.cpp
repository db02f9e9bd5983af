#include "bridge/viaduct_masses.h"

#include "bridge/solid_element.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tb {

// Mass per span: each element's mass shared by its ends (offsets included),
// counted in the span it stands on (so a pier gap's elements go half and
// half); and the deck section's centre of mass and radius of gyration about
// it (beams add their sections' own polar inertia), for reading mode shapes.
void calcViaductMasses(ViaductModel& v) {
    const FeModel& m = v.fe;
    v.span_mass_kg.assign(v.spans, 0);
    const double period = v.span_length_m + v.pier_gap_m;
    double total = 0, first_z = 0, second = 0;  // sums of m, m z, m (y^2 + z^2)
    v.node_mass_kg.assign(m.nodes_m.size(), 0);
    // At node `node`, standing at x (a beam's end on its offset).
    auto addMass = [&](int node, const Eigen::Vector3d& x, double mass) {
        v.node_mass_kg[node] += mass;
        v.span_mass_kg[std::min(v.spans - 1, static_cast<int>(x.x() / period))] += mass;
        total += mass;
        first_z += mass * x.z();
        second += mass * (x.y() * x.y() + x.z() * x.z());
    };
    for (const FeBeam& b : m.beams) {
        const BeamSection& sec = m.sections[b.section];
        const Eigen::Vector3d x1 = m.nodes_m[b.node1] + b.offset1_m, x2 = m.nodes_m[b.node2] + b.offset2_m;
        const double L = (x2 - x1).norm();
        const double mass = (sec.density_kg_m3 * sec.A_m2 + sec.added_mass_kg_m) * L;
        addMass(b.node1, x1, mass / 2);
        addMass(b.node2, x2, mass / 2);
        second += sec.density_kg_m3 * (sec.Iy_m4 + sec.Iz_m4) * L;
    }
    for (const FeShell& sh : m.shells) {
        const ShellSection& sec = m.shell_sections[sh.section];
        const Eigen::Vector3d* x[4];
        for (int i = 0; i < 4; ++i) x[i] = &m.nodes_m[sh.nodes[i]];
        const double area = 0.5 * ((*x[2] - *x[0]).cross(*x[3] - *x[1])).norm();
        for (int i = 0; i < 4; ++i) addMass(sh.nodes[i], *x[i], sec.density_kg_m3 * sec.thickness_m * area / 4);
    }
    for (const FeSolid& e : m.solids) {
        std::array<Eigen::Vector3d, 8> x;
        for (int i = 0; i < 8; ++i) x[i] = m.nodes_m[e.nodes[i]];
        const double mass = m.solid_materials[e.material].density_kg_m3 * calcSolidVolume(x);
        for (int i = 0; i < 8; ++i) addMass(e.nodes[i], x[i], mass / 8);
    }
    for (const FePointMass& p : m.masses) addMass(p.node, m.nodes_m[p.node], p.mass_kg);
    v.mass_centre_z_m = first_z / total;
    v.radius_of_gyration_m = std::sqrt(second / total - v.mass_centre_z_m * v.mass_centre_z_m);
}

}  // namespace tb
