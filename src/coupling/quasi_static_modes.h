// The bridge's stiff modes in the monolithic system. A mode far above the
// frequencies that drive it responds quasi-statically: its inertia and
// damping do not matter and q = Omega^-2 Phi^T P. Integrated explicitly it
// would hold every step of the whole system to a fraction of its period
// (omega h within the integrator's stability limit). Kept out of the
// integrated state, its static response to the wheel loads is solved at
// every realization (ModalBridgeForce): the wheels ride on it, and it joins
// the bridge's outputs at every sample, its acceleration the samples'
// second difference (docs/coupling.md, "Quasi-static modes").
#pragma once

#include "bridge/modal_bridge.h"
#include "coupling/rail_shapes.h"

#include <Eigen/Core>

#include <vector>

namespace tb {

// The default cut-off: 100 Hz, over three times the 30 Hz up to which EN
// 1991-2 and the study read the deck's accelerations; with contact springs
// at least three times the fastest wheelset's hop on them (sqrt(k / m)),
// which drives the modes near it (docs/coupling.md); never below the
// bridge's lowest mode, which is always integrated.
double calcDefaultQuasiStaticCutoff(const ModalBridge& bridge, double fastest_hop_hz);

// The bridge's modes above `above_hz` (indices, ascending); none for an infinite cut-off.
std::vector<int> findQuasiStaticModes(const ModalBridge& bridge, double above_hz);
// The others, the modes the monolithic system integrates.
std::vector<int> findDynamicModes(const ModalBridge& bridge, double above_hz);

class QuasiStaticModes {
public:
    // `modes`: indices into the bridge's modes.
    QuasiStaticModes(const ModalBridge& bridge, const std::vector<int>& modes);
    int getModeCount() const { return inverse_omega2_.size(); }
    const std::vector<int>& getModes() const { return modes_; }
    // The modes' shapes on the bridge's rail lines (the same lines and
    // nodes: a Point found on the bridge's own RailShapes serves here).
    const RailShapes& getRail() const { return rail_; }

    // q = Omega^-2 Phi^T f for the wheels' loads on the rail at `points`:
    // rows z (up) and y (left) per wheel, as ModalBridgeForce keeps them.
    void calcCoordinates(const std::vector<RailShapes::Point>& points, const Eigen::VectorXd& rail_load_N,
                         Eigen::VectorXd& q) const;
    // Their rate as the same loads move along the rails at speed_m_s (the
    // loads' own rate left out): qdot = Omega^-2 v (d Phi / dx)^T f.
    void calcConvectiveRate(const std::vector<RailShapes::Point>& points, const Eigen::VectorXd& rail_load_N,
                            double speed_m_s, Eigen::VectorXd& qdot) const;

private:
    std::vector<int> modes_;
    RailShapes rail_;
    Eigen::VectorXd inverse_omega2_;
};

}  // namespace tb
