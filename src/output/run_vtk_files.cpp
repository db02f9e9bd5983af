#include "output/run_vtk_files.h"

#include "io/atomic_file.h"
#include "output/mode_shape_files.h"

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
    addRailLines(g, b);
    const Eigen::VectorXd q = r.q.row(k).transpose();
    std::vector<Eigen::Vector3d> u;
    std::vector<double> parts(g.cells.size(), kRail);
    for (const RailLine& l : b.rail_lines) {
        const Eigen::VectorXd vertical = l.vertical_m * q, lateral = l.lateral_m * q;
        for (size_t n = 0; n < l.x_m.size(); ++n) u.push_back({0, lateral[n], vertical[n]});
    }
    // The train's lateral positions are the track's (y about its centreline).
    const auto [left, right] = b.findTrackRails(p.track);
    const double centre_m = left < 0 ? 0 : 0.5 * (b.getRailLine(left).y_m + b.getRailLine(right).y_m);
    for (const TrainWheel& w : layout.wheels) {
        const double x = p.findX(w.x_ref_m, r.time_s[k]);
        g.cells.push_back({VtkCell::Vertex, {g.addPoint({x, centre_m + w.y_m, 0})}});
        parts.push_back(kWheel);
        u.push_back({0, b.calcLateralShapesAt(w.rail_line, x).dot(q), b.calcVerticalShapesAt(w.rail_line, x).dot(q)});
    }
    for (size_t v = 0; v < train.vehicles.size(); ++v)
        for (const RigidBodySpec& body : train.types[train.vehicles[v].type].spec.bodies) {
            if (body.is_wheelset) continue;
            const double x = p.findX(layout.vehicle_origin_m[v] + body.com_m.x(), r.time_s[k]);
            g.cells.push_back({VtkCell::Vertex, {g.addPoint({x, centre_m + body.com_m.y(), body.com_m.z()})}});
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
    // Samples per frame, at least one and at most the run's (one frame, at t = 0).
    const double samples = static_cast<double>(r.time_s.size());
    const long stride = static_cast<long>(std::clamp(std::round(r.output_rate_hz / rate_hz), 1.0, std::max(samples, 1.0)));
    std::vector<std::pair<double, std::string>> steps;
    for (long k = 0; k < r.time_s.size(); k += stride) {
        char name[32];
        std::snprintf(name, sizeof name, "run_%05d.vtu", static_cast<int>(steps.size()));
        const VtkGrid g = makeRunFrame(r, b, train, layout, p, static_cast<int>(k));
        writeFileAtomically(dir + "/" + name, "a frame of the run (VTK)", [&](std::ostream& out) { writeVtu(out, g); });
        steps.push_back({r.time_s[k], name});
    }
    writeFileAtomically(dir + "/run.pvd", "the run's frames (VTK collection)",
                        [&](std::ostream& out) { writePvd(out, steps); });
}

}  // namespace tb
