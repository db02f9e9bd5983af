#include "solvers/static_response.h"

#include "coupling/rail_shapes.h"

#include <algorithm>
#include <cmath>

namespace tb {

std::vector<double> calcPeakStaticResponse(const ModalBridge& bridge, const std::vector<MovingLoad>& loads,
                                           const std::vector<const RecoveryRow*>& rows) {
    const RailShapes rail(bridge);
    // The leading load's positions at which some load stands on a rail node.
    std::vector<double> fronts;
    for (const MovingLoad& l : loads)
        for (double x : bridge.getRailLine(l.rail_line).x_m) fronts.push_back(x - l.x_ref_m);
    std::sort(fronts.begin(), fronts.end());
    fronts.erase(std::unique(fronts.begin(), fronts.end()), fronts.end());

    const Eigen::VectorXd inverse_omega2 = bridge.calcAngularFrequencies().array().square().inverse();
    std::vector<double> peak(rows.size(), 0.0);
    Eigen::VectorXd p(bridge.getModeCount());
    for (double front : fronts) {
        p.setZero();
        for (const MovingLoad& l : loads)
            rail.addWheelLoad(rail.findPoint(l.rail_line, front + l.x_ref_m), l.load_N, 0, 0, p);
        const Eigen::VectorXd q = p.cwiseProduct(inverse_omega2);
        for (size_t k = 0; k < rows.size(); ++k) peak[k] = std::max(peak[k], std::abs(rows[k]->row.dot(q)));
    }
    return peak;
}

}  // namespace tb
