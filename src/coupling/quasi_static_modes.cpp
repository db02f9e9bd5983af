#include "coupling/quasi_static_modes.h"

#include <algorithm>

namespace tb {

double calcDefaultQuasiStaticCutoff(const ModalBridge& bridge, double fastest_hop_hz) {
    return std::max({100.0, 3 * fastest_hop_hz, bridge.frequency_hz.minCoeff()});
}

std::vector<int> findQuasiStaticModes(const ModalBridge& bridge, double above_hz) {
    std::vector<int> modes;
    for (int k = 0; k < bridge.getModeCount(); ++k)
        if (bridge.frequency_hz[k] > above_hz) modes.push_back(k);
    return modes;
}

std::vector<int> findDynamicModes(const ModalBridge& bridge, double above_hz) {
    std::vector<int> modes;
    for (int k = 0; k < bridge.getModeCount(); ++k)
        if (!(bridge.frequency_hz[k] > above_hz)) modes.push_back(k);
    return modes;
}

QuasiStaticModes::QuasiStaticModes(const ModalBridge& bridge, const std::vector<int>& modes)
    : modes_(modes), rail_(selectModes(bridge, modes)) {
    const Eigen::Map<const Eigen::VectorXi> index(modes.data(), modes.size());
    inverse_omega2_ = bridge.calcAngularFrequencies()(index).array().square().inverse();
}

void QuasiStaticModes::calcCoordinates(const std::vector<RailShapes::Point>& points, const Eigen::VectorXd& rail_load_N,
                                       Eigen::VectorXd& q) const {
    q.setZero(getModeCount());
    for (size_t i = 0; i < points.size(); ++i) rail_.addLoad(points[i], rail_load_N[2 * i + 1], rail_load_N[2 * i], q);
    q.array() *= inverse_omega2_.array();
}

void QuasiStaticModes::calcConvectiveRate(const std::vector<RailShapes::Point>& points,
                                          const Eigen::VectorXd& rail_load_N, double speed_m_s,
                                          Eigen::VectorXd& qdot) const {
    qdot.setZero(getModeCount());
    for (size_t i = 0; i < points.size(); ++i)
        rail_.addLoadSlope(points[i], rail_load_N[2 * i + 1], rail_load_N[2 * i], qdot);
    qdot.array() *= speed_m_s * inverse_omega2_.array();
}

}  // namespace tb
