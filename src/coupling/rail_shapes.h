// The bridge as the wheels see it: each rail line's mode shapes stored node
// by node (one node's values over the modes contiguous), so that the rail
// motion under a wheel, its slope, and the modal load of a wheel force each
// cost two columns. Between nodes the shapes are interpolated linearly, the
// study's eq. (12); off the line they are zero (rigid approach track).
#pragma once

#include "bridge/modal_bridge.h"

#include <Eigen/Core>

#include <vector>

namespace tb {

class RailShapes {
public:
    explicit RailShapes(const ModalBridge& bridge);

    // Where a wheel is on a rail line: its distance along the track, its
    // segment and 1 / (segment length), 0 off the line.
    struct Point {
        int line = 0;
        double x_m = 0;
        RailSegment segment;
        double inverse_length_1_m = 0;
        bool isOnLine() const { return segment.on_line; }
    };
    Point findPoint(int line, double x_m) const;

    // Rail displacement at the point for modal coordinates q, and its slope
    // d/dx (what a moving wheel adds to the rail velocity: v dw/dx), both
    // from the same two node values.
    struct RailValue {
        double w_m = 0, slope = 0;
    };
    // Modal vectors come as views (Ref): a state's z, a segment, a vector, never copied.
    using ModalRef = Eigen::Ref<const Eigen::VectorXd>;
    RailValue calcVertical(const Point& p, ModalRef q) const { return evaluate(vertical_[p.line], p, q); }
    RailValue calcLateral(const Point& p, ModalRef q) const { return evaluate(lateral_[p.line], p, q); }

    // The rail under a wheel moving at `speed_m_s` along it, w(x0 + v t, t):
    // its displacement w = phi q, its velocity w' = phi q' + v phi_x q, and
    // the part of its acceleration w'' = phi q'' + 2 v phi_x q' that does not
    // depend on q'' (the shapes are linear between nodes: phi_xx = 0).
    struct Motion {
        double u = 0, v = 0, convective_a = 0;
    };
    struct WheelMotion {
        Motion z, y;
    };
    WheelMotion calcMotion(const Point& p, double speed_m_s, ModalRef q, ModalRef qdot) const;

    // modal_force += Phi^T f for a force (fy, fz) on the rail at the point
    // (y left, z up), spread over the segment's two nodes by eq. (12).
    void addLoad(const Point& p, double fy_N, double fz_N, Eigen::VectorXd& modal_force) const;
    // modal_rate += (d Phi / dx)^T f: how Phi^T f changes per metre the load moves along the rail.
    void addLoadSlope(const Point& p, double fy_N, double fz_N, Eigen::VectorXd& modal_rate) const;
    // What a wheel puts on the rail: its static load and the rail's dynamic
    // force on the wheel (fz up, fy left), reversed.
    void addWheelLoad(const Point& p, double static_load_N, double fz_N, double fy_N,
                      Eigen::VectorXd& modal_force) const {
        addLoad(p, -fy_N, -(static_load_N + fz_N), modal_force);
    }

private:
    RailValue evaluate(const Eigen::MatrixXd& S, const Point& p, ModalRef q) const;

    std::vector<RailLine> lines_;  // positions only: the shapes are below, node by node
    std::vector<Eigen::MatrixXd> vertical_, lateral_;  // per line: modes x nodes
};

}  // namespace tb
