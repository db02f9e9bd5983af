#include "output/run_vtk_files.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tb {

namespace {

enum Part { kRail, kWheel, kBody };
const std::vector<std::string> kParts = {"rail", "wheel", "body"};

}  // namespace

VtkGrid makeRunFrame(const Results& r, const ModalBridge& b, const Train& train, const TrainLayout& layout,
                     const TrainPlacement& p, int k) {
    VtkGrid g;
    std::vector<Eigen::Vector3d> u;
    std::vector<double> parts;
    const Eigen::VectorXd q = r.q.row(k).transpose();
    for (const RailLine& l : b.rail_lines) {
        VtkGrid::Cell line{VtkCell::PolyLine, {}};
        const Eigen::VectorXd vertical = l.vertical_m * q, lateral = l.lateral_m * q;
        for (size_t n = 0; n < l.x_m.size(); ++n) {
            line.points.push_back(g.addPoint({l.x_m[n], l.y_m, 0}));
            u.push_back({0, lateral[n], vertical[n]});
        }
        g.cells.push_back(std::move(line));
        parts.push_back(kRail);
    }
    for (const TrainWheel& w : layout.wheels) {
        const double x = p.findX(w.x_ref_m, r.time_s[k]);
        g.cells.push_back({VtkCell::Vertex, {g.addPoint({x, w.y_m, 0})}});
        parts.push_back(kWheel);
        u.push_back({0, b.calcLateralShapesAt(w.rail_line, x).dot(q), b.calcVerticalShapesAt(w.rail_line, x).dot(q)});
    }
    for (size_t v = 0; v < train.vehicles.size(); ++v)
        for (const RigidBodySpec& body : train.types[train.vehicles[v].type].spec.bodies) {
            if (body.is_wheelset) continue;
            const double x = p.findX(layout.vehicle_origin_m[v] + body.com_m.x(), r.time_s[k]);
            g.cells.push_back({VtkCell::Vertex, {g.addPoint({x, body.com_m.y(), body.com_m.z()})}});
            parts.push_back(kBody);
            u.push_back(Eigen::Vector3d::Zero());
        }
    Eigen::MatrixXd displacement(3, u.size());
    for (size_t i = 0; i < u.size(); ++i) displacement.col(i) = u[i];
    g.point_data.push_back({"displacement", 3, std::move(displacement)});
    g.cell_data.push_back({"part", 1, Eigen::Map<const Eigen::RowVectorXd>(parts.data(), parts.size())});
    g.field_strings.push_back({"parts", kParts});
    g.field_numbers.push_back({"time_s", {r.time_s[k]}});
    return g;
}

void writeRunVtkFiles(const Results& r, const ModalBridge& b, const Train& train, const TrainLayout& layout,
                      const TrainPlacement& p, double rate_hz, const std::string& dir) {
    const int stride = std::max(1, static_cast<int>(std::lround(r.output_rate_hz / rate_hz)));
    std::vector<std::pair<double, std::string>> steps;
    for (int k = 0; k < r.time_s.size(); k += stride) {
        char name[32];
        std::snprintf(name, sizeof name, "run_%05d.vtu", static_cast<int>(steps.size()));
        const VtkGrid g = makeRunFrame(r, b, train, layout, p, k);
        writeFileAtomically(dir + "/" + name, "a frame of the run (VTK)", [&](std::ostream& out) { writeVtu(out, g); });
        steps.push_back({r.time_s[k], name});
    }
    writeFileAtomically(dir + "/run.pvd", "the run's frames (VTK collection)",
                        [&](std::ostream& out) { writePvd(out, steps); });
}

}  // namespace tb
