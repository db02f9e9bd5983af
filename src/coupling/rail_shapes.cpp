#include "coupling/rail_shapes.h"

#include <stdexcept>
#include <string>

namespace tb {

RailShapes::RailShapes(const ModalBridge& bridge) {
    for (const RailLine& line : bridge.rail_lines) {
        const long modes = bridge.getModeCount(), nodes = static_cast<long>(line.x_m.size());
        if (nodes < 2 || line.vertical_m.rows() != nodes || line.lateral_m.rows() != nodes ||
            line.vertical_m.cols() != modes || line.lateral_m.cols() != modes)
            throw std::invalid_argument("RailShapes: rail line '" + line.name + "' of bridge '" + bridge.name +
                                        "' needs two nodes or more and shapes of nodes x " +
                                        std::to_string(modes) + " modes");
        RailLine positions;
        positions.name = line.name;
        positions.y_m = line.y_m;
        positions.x_m = line.x_m;
        lines_.push_back(positions);
        vertical_.push_back(line.vertical_m.transpose());
        lateral_.push_back(line.lateral_m.transpose());
    }
}

RailShapes::Point RailShapes::findPoint(int line, double x_m) const {
    if (line < 0 || line >= static_cast<int>(lines_.size()))
        throw std::out_of_range("RailShapes: rail line " + std::to_string(line) + " of " +
                                std::to_string(lines_.size()));
    Point p;
    p.line = line;
    p.x_m = x_m;
    p.segment = findRailSegment(lines_[line], x_m);
    if (p.isOnLine()) {
        const std::vector<double>& x = lines_[line].x_m;
        p.inverse_length_1_m = 1 / (x[p.segment.node + 1] - x[p.segment.node]);
    }
    return p;
}

RailShapes::RailValue RailShapes::evaluate(const Eigen::MatrixXd& S, const Point& p, ModalRef q) const {
    if (!p.isOnLine()) return {};  // rigid track
    const int k = p.segment.node;
    const double at_k = S.col(k).dot(q), at_next = S.col(k + 1).dot(q);
    RailValue r;
    if (p.segment.alpha1 != 0) r.w_m += p.segment.alpha1 * at_k;
    if (p.segment.alpha2 != 0) r.w_m += p.segment.alpha2 * at_next;
    r.slope = p.inverse_length_1_m * (at_next - at_k);
    return r;
}

RailShapes::WheelMotion RailShapes::calcMotion(const Point& p, double speed_m_s, ModalRef q,
                                                ModalRef qdot) const {
    auto motion = [&](const RailValue& of_q, const RailValue& of_qdot) {
        return Motion{of_q.w_m, of_qdot.w_m + speed_m_s * of_q.slope, 2 * speed_m_s * of_qdot.slope};
    };
    return {motion(calcVertical(p, q), calcVertical(p, qdot)), motion(calcLateral(p, q), calcLateral(p, qdot))};
}

void RailShapes::addLoad(const Point& p, double fy_N, double fz_N, Eigen::VectorXd& modal_force) const {
    if (!p.isOnLine()) return;  // rigid track takes it
    const int k = p.segment.node;
    const Eigen::MatrixXd &V = vertical_[p.line], &L = lateral_[p.line];
    const double a1 = p.segment.alpha1, a2 = p.segment.alpha2;
    // One pass over the four columns: the loop that the realizations spend most in.
    modal_force.noalias() += (a1 * fz_N) * V.col(k) + (a2 * fz_N) * V.col(k + 1) + (a1 * fy_N) * L.col(k) +
                             (a2 * fy_N) * L.col(k + 1);
}

void RailShapes::addLoadSlope(const Point& p, double fy_N, double fz_N, Eigen::VectorXd& modal_rate) const {
    if (!p.isOnLine()) return;
    const int k = p.segment.node;
    const Eigen::MatrixXd &V = vertical_[p.line], &L = lateral_[p.line];
    const double a = p.inverse_length_1_m;
    modal_rate.noalias() += (a * fz_N) * (V.col(k + 1) - V.col(k)) + (a * fy_N) * (L.col(k + 1) - L.col(k));
}

}  // namespace tb
