#include "bridge/viaduct_modal_bridge.h"

#include "common/units.h"

#include <cmath>
#include <cstdio>

namespace tb {

ModalBridge makeViaductModalBridge(const ViaductModel& v, const FeSystem& sys,
                                   const ModalSolution& modes,
                                   const std::vector<std::string>& descriptions,
                                   double damping_ratio) {
    const int n = modes.omega2.size();
    const Eigen::SparseMatrix<double, Eigen::RowMajor> T = sys.T;
    // Full-dof displacement of one node dof in every mode.
    auto shapesOf = [&](int node, int dof) -> Eigen::RowVectorXd {
        return T.row(6 * node + dof) * modes.shapes;
    };
    ModalBridge b;
    b.name = v.name;
    b.length_m = v.stations.back().x_m;
    b.frequency_hz = modes.calcFrequencies_hz();
    b.damping_ratio = Eigen::VectorXd::Constant(n, damping_ratio);
    b.descriptions = descriptions;

    const char* side[] = {"left", "right"};
    for (size_t r = 0; r < v.rail_y_m.size(); ++r) {
        RailLine line;
        line.name = "track" + std::to_string(r / 2 + 1) + "_" + side[r % 2];
        line.y_m = v.rail_y_m[r];
        line.vertical_m.resize(v.stations.size(), n);
        line.lateral_m.resize(v.stations.size(), n);
        for (size_t k = 0; k < v.stations.size(); ++k) {
            line.x_m.push_back(v.stations[k].x_m);
            line.vertical_m.row(k) = shapesOf(v.stations[k].rails[r], 2);
            line.lateral_m.row(k) = shapesOf(v.stations[k].rails[r], 1);
        }
        b.rail_lines.push_back(line);
    }

    const int per_span = v.stations.size() / v.spans;
    // Shapes of node dof at x along a span, between its two neighbouring stations.
    auto shapesAt = [&](int span, double x, const auto& of_station) -> Eigen::RowVectorXd {
        const double s = x / v.span_length_m * (per_span - 1);
        const int j = std::min(static_cast<int>(s), per_span - 2);
        const double t = s - j;
        return (1 - t) * of_station(v.stations[span * per_span + j]) +
               t * of_station(v.stations[span * per_span + j + 1]);
    };
    // Z and Y: the bottom flange under the web.
    for (int span = 0; span < v.spans; ++span)
        for (int g = 0; g < 3; ++g)
            for (int section = 1; section <= 15; ++section)
                for (const char direction : {'Z', 'Y'}) {
                    const Eigen::RowVectorXd row = shapesAt(
                        span, (section - 1) / 14.0 * v.span_length_m,
                        [&](const ViaductStation& st) -> Eigen::RowVectorXd {
                            return shapesOf(st.girder[g], direction == 'Z' ? 2 : 1);
                        });
                    char name[16];
                    std::snprintf(name, sizeof name, "%d%c%02d%c", v.first_span_number + span, "ABC"[g], section,
                                  direction);
                    b.outputs.push_back({name, "displacement", "m", row});
                }

    // SOFO strain gauges at a quarter of each span (Figs. 6-7): relative
    // longitudinal displacement of two points of the bottom flange under web B,
    // over the gauge length.
    for (int span = 0; span < v.spans; ++span) {
        auto ux = [&](double x) {
            return shapesAt(span, x, [&](const ViaductStation& st) -> Eigen::RowVectorXd {
                return shapesOf(st.girder[1], 0);
            });
        };
        const double x = v.span_length_m / 4, gauge = v.strain_gauge_m;
        b.outputs.push_back({std::to_string(v.first_span_number + span) + "S16", "strain", "1",
                             (ux(x + gauge / 2) - ux(x - gauge / 2)) / gauge});
    }
    // One stud over web B at the first station of each span (over the
    // bearings, where the slip is largest) and one at a quarter of the span:
    // its stiffness times the slip between the slab's underside and the web top.
    for (int span = 0; span < v.spans; ++span)
        for (const auto& [where, j] : {std::pair{"bearing", 0}, std::pair{"quarter", static_cast<int>(std::lround((per_span - 1) / 4.0))}}) {
            const ViaductStation& st = v.stations[span * per_span + j];
            b.outputs.push_back({"stud_" + std::to_string(v.first_span_number + span) + "_" + where, "force", "N",
                                 v.stud_stiffness_N_m *
                                     (shapesOf(st.stud_slab[1], 0) - shapesOf(st.stud_steel[1], 0))});
        }
    return b;
}

}  // namespace tb
