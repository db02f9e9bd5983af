#include "output/mode_shape_files.h"

#include "bridge/bridge_loader.h"
#include "io/atomic_file.h"

#include <cstdio>

namespace tb {
namespace {

// The order of element_kinds in the field data.
enum ElementKind { kBeam, kShell, kSolid, kSpring, kLink, kPointMass };
const std::vector<std::string> kElementKinds = {"beam", "shell", "solid", "spring", "link", "point_mass"};

std::string getModeArrayName(int mode) {
    char name[32];
    std::snprintf(name, sizeof name, "mode_%03d", mode + 1);
    return name;
}

void addModeFields(VtkGrid& g, const Eigen::VectorXd& f, const Eigen::VectorXd& zeta,
                   const std::vector<std::string>& descriptions) {
    g.field_numbers.push_back({"frequency_hz", std::vector<double>(f.data(), f.data() + f.size())});
    g.field_numbers.push_back({"damping_ratio", std::vector<double>(zeta.data(), zeta.data() + zeta.size())});
    g.field_strings.push_back({"description", descriptions});
}

}  // namespace

VtkGrid makeFeModeGrid(const ViaductModes& m, double damping_ratio) {
    const FeModel& fe = m.model.fe;
    VtkGrid g;
    g.points = fe.nodes_m;
    std::vector<double> kinds;
    auto add = [&](VtkCell type, std::vector<int> points, ElementKind kind) {
        g.cells.push_back({type, std::move(points)});
        kinds.push_back(kind);
    };
    for (const FeBeam& b : fe.beams) add(VtkCell::Line, {b.node1, b.node2}, kBeam);
    // Our shells and solids number their nodes as VTK's quads and hexahedra do (bridge/fe_model.h).
    for (const FeShell& s : fe.shells) add(VtkCell::Quad, {s.nodes.begin(), s.nodes.end()}, kShell);
    for (const FeSolid& s : fe.solids) add(VtkCell::Hexahedron, {s.nodes.begin(), s.nodes.end()}, kSolid);
    for (const FeSpring& s : fe.springs) add(VtkCell::Line, {s.node1, s.node2}, kSpring);
    for (const FeLink& l : fe.links) add(VtkCell::Line, {l.master, l.slave}, kLink);
    for (const FePointMass& p : fe.masses) add(VtkCell::Vertex, {p.node}, kPointMass);
    g.cell_data.push_back({"element_kind", 1, Eigen::Map<const Eigen::RowVectorXd>(kinds.data(), kinds.size())});
    g.field_strings.push_back({"element_kinds", kElementKinds});

    // Every node's six dofs from the independent ones, a mode at a time; the translations drawn.
    const int nodes = static_cast<int>(fe.nodes_m.size());
    for (int k = 0; k < m.solution.shapes.cols(); ++k) {
        const Eigen::VectorXd full = m.system.T * m.solution.shapes.col(k);
        Eigen::MatrixXd u(3, nodes);
        for (int n = 0; n < nodes; ++n) u.col(n) = full.segment<3>(6 * n);
        g.point_data.push_back({getModeArrayName(k), 3, std::move(u)});
    }
    std::vector<std::string> descriptions;
    for (const ViaductModeShape& s : m.shapes) descriptions.push_back(s.description);
    const Eigen::VectorXd f = m.solution.calcFrequencies_hz();
    addModeFields(g, f, Eigen::VectorXd::Constant(f.size(), damping_ratio), descriptions);
    return g;
}

void addRailLines(VtkGrid& g, const ModalBridge& b) {
    for (const RailLine& l : b.rail_lines) {
        VtkGrid::Cell line{VtkCell::PolyLine, {}};
        for (double x : l.x_m) line.points.push_back(g.addPoint({x, l.y_m, 0}));
        g.cells.push_back(std::move(line));
    }
}

VtkGrid makeRailLineModeGrid(const ModalBridge& b) {
    VtkGrid g;
    addRailLines(g, b);
    std::vector<std::string> names;
    for (const RailLine& l : b.rail_lines) names.push_back(l.name);
    for (int k = 0; k < b.getModeCount(); ++k) {
        Eigen::MatrixXd u = Eigen::MatrixXd::Zero(3, g.points.size());
        int p = 0;
        for (const RailLine& l : b.rail_lines)
            for (size_t n = 0; n < l.x_m.size(); ++n, ++p) u.col(p) << 0, l.lateral_m(n, k), l.vertical_m(n, k);
        g.point_data.push_back({getModeArrayName(k), 3, std::move(u)});
    }
    g.field_strings.push_back({"rail_lines", names});
    addModeFields(g, b.frequency_hz, b.damping_ratio, b.descriptions);
    return g;
}

void writeModeShapeFiles(const BridgeModesReport& report, const std::string& dir) {
    const VtkGrid g = report.solved ? makeFeModeGrid(*report.solved, kDefaultDampingRatio)
                                    : makeRailLineModeGrid(*report.modal);
    writeFileAtomically(dir + "/modes.vtu", "the mode shapes (VTK)", [&](std::ostream& out) { writeVtu(out, g); });
}

}  // namespace tb
