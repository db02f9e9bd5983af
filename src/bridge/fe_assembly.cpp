#include "bridge/fe_assembly.h"

#include "bridge/beam_element.h"
#include "bridge/shell_element.h"
#include "bridge/solid_element.h"
#include "io/input_error.h"

#include <Eigen/Geometry>

#include <string>

namespace tb {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

[[noreturn]] void fail(const FeModel& m, const std::string& what) {
    throw InputError(m.source, 0, what);
}

void checkNode(const FeModel& m, int node, const std::string& what) {
    if (node < 0 || node >= static_cast<int>(m.nodes_m.size()))
        fail(m, what + ": node " + std::to_string(node) + " out of range (the model has " +
                    std::to_string(m.nodes_m.size()) + " nodes)");
}

void addBeams(const FeModel& m, Triplets& K, Triplets& M) {
    for (size_t e = 0; e < m.beams.size(); ++e) {
        const FeBeam& b = m.beams[e];
        const std::string what = "beam " + std::to_string(e);
        checkNode(m, b.node1, what);
        checkNode(m, b.node2, what);
        if (b.section < 0 || b.section >= static_cast<int>(m.sections.size()))
            fail(m, what + ": section " + std::to_string(b.section) + " out of range");
        const BeamSection& s = m.sections[b.section];
        if (!(s.E_Pa > 0 && s.G_Pa > 0 && s.A_m2 > 0 && s.Iy_m4 > 0 && s.Iz_m4 > 0 && s.J_m4 > 0 &&
              s.density_kg_m3 >= 0 && s.added_mass_kg_m >= 0 && s.shear_area_y_m2 >= 0 &&
              s.shear_area_z_m2 >= 0))
            fail(m, "section '" + s.name + "': E, G, A, Iy, Iz, J must be positive, "
                    "density, added mass and shear areas not negative");
        double L;
        const Matrix12d T = calcBeamTransform(m, b, &L);
        if (!(L > 1e-9)) fail(m, what + ": zero length");
        const Eigen::Vector3d axis = (m.nodes_m[b.node2] + b.offset2_m -
                                      m.nodes_m[b.node1] - b.offset1_m) / L;
        if (b.up.cross(axis).norm() < 1e-6 * b.up.norm())
            fail(m, what + ": its 'up' vector lies along the beam");
        const Matrix12d k = T.transpose() * calcBeamLocalStiffness(s, L) * T;
        const Matrix12d mm = T.transpose() * calcBeamLocalMass(s, L) * T;
        for (int i = 0; i < 12; ++i)
            for (int j = 0; j < 12; ++j) {
                const int gi = 6 * (i < 6 ? b.node1 : b.node2) + i % 6;
                const int gj = 6 * (j < 6 ? b.node1 : b.node2) + j % 6;
                K.emplace_back(gi, gj, k(i, j));
                M.emplace_back(gi, gj, mm(i, j));
            }
    }
}

void addShells(const FeModel& m, Triplets& K, Triplets& M) {
    for (size_t e = 0; e < m.shells.size(); ++e) {
        const FeShell& sh = m.shells[e];
        const std::string what = "shell " + std::to_string(e);
        for (int n : sh.nodes) checkNode(m, n, what);
        if (sh.section < 0 || sh.section >= static_cast<int>(m.shell_sections.size()))
            fail(m, what + ": shell section " + std::to_string(sh.section) + " out of range");
        const ShellSection& s = m.shell_sections[sh.section];
        if (!(s.E_Pa > 0 && s.thickness_m > 0 && s.density_kg_m3 >= 0 && s.poisson > -1 &&
              s.poisson < 0.5))
            fail(m, "shell section '" + s.name + "': E and thickness must be positive, density "
                    "not negative, Poisson's ratio in (-1, 0.5)");
        std::array<Eigen::Vector3d, 4> x;
        for (int i = 0; i < 4; ++i) x[i] = m.nodes_m[sh.nodes[i]];
        const std::string bad = checkShellGeometry(x);
        if (!bad.empty()) fail(m, what + ": " + bad);
        const ShellMatrices e24 = calcShellMatrices(s, x);
        for (int i = 0; i < 24; ++i)
            for (int j = 0; j < 24; ++j) {
                const int gi = 6 * sh.nodes[i / 6] + i % 6, gj = 6 * sh.nodes[j / 6] + j % 6;
                K.emplace_back(gi, gj, e24.K(i, j));
                M.emplace_back(gi, gj, e24.M(i, j));
            }
    }
}

void addSolids(const FeModel& m, Triplets& K, Triplets& M) {
    for (size_t e = 0; e < m.solids.size(); ++e) {
        const FeSolid& so = m.solids[e];
        const std::string what = "solid " + std::to_string(e);
        for (int n : so.nodes) checkNode(m, n, what);
        if (so.material < 0 || so.material >= static_cast<int>(m.solid_materials.size()))
            fail(m, what + ": material " + std::to_string(so.material) + " out of range");
        const SolidMaterial& s = m.solid_materials[so.material];
        if (!(s.E_Pa > 0 && s.density_kg_m3 >= 0 && s.poisson > -1 && s.poisson < 0.5))
            fail(m, "material '" + s.name + "': E must be positive, density not negative, "
                    "Poisson's ratio in (-1, 0.5)");
        std::array<Eigen::Vector3d, 8> x;
        for (int i = 0; i < 8; ++i) x[i] = m.nodes_m[so.nodes[i]];
        const std::string bad = checkSolidGeometry(x);
        if (!bad.empty()) fail(m, what + ": " + bad);
        const SolidMatrices e24 = calcSolidMatrices(s, x);
        for (int i = 0; i < 24; ++i)
            for (int j = 0; j < 24; ++j) {
                const int gi = 6 * so.nodes[i / 3] + i % 3, gj = 6 * so.nodes[j / 3] + j % 3;
                K.emplace_back(gi, gj, e24.K(i, j));
                M.emplace_back(gi, gj, e24.M(i, j));
            }
    }
}

void addSpringsAndMasses(const FeModel& m, Triplets& K, Triplets& M) {
    for (size_t e = 0; e < m.springs.size(); ++e) {
        const FeSpring& s = m.springs[e];
        const std::string what = "spring " + std::to_string(e);
        checkNode(m, s.node1, what);
        checkNode(m, s.node2, what);
        bool any = false;
        for (int d = 0; d < 6; ++d) {
            if (s.stiffness[d] < 0) fail(m, what + ": negative stiffness");
            if (s.stiffness[d] == 0) continue;
            any = true;
            const int a = 6 * s.node1 + d, b = 6 * s.node2 + d;
            K.emplace_back(a, a, s.stiffness[d]);
            K.emplace_back(b, b, s.stiffness[d]);
            K.emplace_back(a, b, -s.stiffness[d]);
            K.emplace_back(b, a, -s.stiffness[d]);
        }
        if (!any) fail(m, what + ": zero stiffness in every direction");
    }
    for (size_t e = 0; e < m.masses.size(); ++e) {
        const FePointMass& p = m.masses[e];
        const std::string what = "mass " + std::to_string(e);
        checkNode(m, p.node, what);
        if (!(p.mass_kg > 0) || (p.rotary_inertia_kgm2.array() < 0).any())
            fail(m, what + ": mass must be positive and rotary inertia not negative");
        for (int d = 0; d < 3; ++d) {
            M.emplace_back(6 * p.node + d, 6 * p.node + d, p.mass_kg);
            M.emplace_back(6 * p.node + 3 + d, 6 * p.node + 3 + d, p.rotary_inertia_kgm2[d]);
        }
    }
}

// T maps independent dofs to all dofs: a free dof has its own column, a
// fixed dof none, a slave dof the combination of its master's columns.
SparseMatrix buildReduction(const FeModel& m) {
    const int n = m.getDofCount();
    std::vector<bool> fixed(n, false);
    for (const FeSupport& s : m.supports) {
        checkNode(m, s.node, "support");
        for (int d = 0; d < 6; ++d) fixed[6 * s.node + d] = fixed[6 * s.node + d] || s.fixed[d];
    }
    std::vector<int> master_of(n, -1);  // slave dof -> index into links
    for (size_t l = 0; l < m.links.size(); ++l) {
        const FeLink& k = m.links[l];
        checkNode(m, k.master, "link " + std::to_string(l));
        checkNode(m, k.slave, "link " + std::to_string(l));
        if (k.master == k.slave) fail(m, "link " + std::to_string(l) + " ties a node to itself");
        for (int d = 0; d < 6; ++d) {
            if (!k.dofs[d]) continue;
            if (master_of[6 * k.slave + d] >= 0)
                fail(m, "link " + std::to_string(l) + ": node " + std::to_string(k.slave) +
                            " is already a slave in that dof");
            master_of[6 * k.slave + d] = l;
        }
    }
    std::vector<int> column(n, -1);
    int columns = 0;
    for (int i = 0; i < n; ++i)
        if (!fixed[i] && master_of[i] < 0) column[i] = columns++;

    Triplets t;
    auto addMasterDof = [&](int slave_row, int master_dof, double c, int link) {
        if (master_of[master_dof] >= 0)
            fail(m, "link " + std::to_string(link) + ": its master is itself a slave "
                    "(link chains are not supported: link each slave to the final master)");
        if (column[master_dof] >= 0 && c != 0) t.emplace_back(slave_row, column[master_dof], c);
    };
    for (int i = 0; i < n; ++i) {
        if (column[i] >= 0) {
            t.emplace_back(i, column[i], 1.0);
            continue;
        }
        if (fixed[i] || master_of[i] < 0) continue;
        const FeLink& k = m.links[master_of[i]];
        const int d = i % 6, mo = 6 * k.master;
        addMasterDof(i, mo + d, 1.0, master_of[i]);
        if (k.rigid && d < 3) {  // u_s = u_m + theta_m x r
            const Eigen::Vector3d r = m.nodes_m[k.slave] - m.nodes_m[k.master];
            const int a = (d + 1) % 3, b = (d + 2) % 3;
            addMasterDof(i, mo + 3 + a, r[b], master_of[i]);
            addMasterDof(i, mo + 3 + b, -r[a], master_of[i]);
        }
    }
    SparseMatrix T(n, columns);
    T.setFromTriplets(t.begin(), t.end());
    return T;
}

// Selects the columns of T in which something has stiffness or mass: the
// others (the rotations of nodes carried only by solids, say) would leave K
// singular for no motion of the structure.
SparseMatrix selectLoadedColumns(const SparseMatrix& K, const SparseMatrix& M) {
    const Eigen::VectorXd k = K.diagonal(), m = M.diagonal();
    Triplets s;
    int kept = 0;
    for (int j = 0; j < K.cols(); ++j)
        if (k[j] != 0 || m[j] != 0) s.emplace_back(j, kept++, 1.0);
    SparseMatrix S(K.cols(), kept);
    S.setFromTriplets(s.begin(), s.end());
    return S;
}

}  // namespace

FeSystem assembleFeSystem(const FeModel& model) {
    if (model.nodes_m.empty()) fail(model, "the model has no nodes");
    Triplets k, m;
    addBeams(model, k, m);
    addShells(model, k, m);
    addSolids(model, k, m);
    addSpringsAndMasses(model, k, m);
    const int n = model.getDofCount();
    SparseMatrix K(n, n), M(n, n);
    K.setFromTriplets(k.begin(), k.end());
    M.setFromTriplets(m.begin(), m.end());
    const SparseMatrix T = buildReduction(model);
    const SparseMatrix Kt = T.transpose() * K * T, Mt = T.transpose() * M * T;
    const SparseMatrix S = selectLoadedColumns(Kt, Mt);
    FeSystem sys;
    sys.T = T * S;
    sys.K = S.transpose() * Kt * S;
    sys.M = S.transpose() * Mt * S;
    sys.K.prune(0.0);
    sys.M.prune(0.0);
    return sys;
}

}  // namespace tb
