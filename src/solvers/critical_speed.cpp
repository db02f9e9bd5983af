#include "solvers/critical_speed.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tb {

double findRegularSpacing(const Train& train) {
    std::map<long, int> count;  // spacings to the millimetre
    if (train.hasVehicles()) {
        std::vector<double> first(train.vehicles.size(), -1);
        for (const Axle& a : train.findAxles())
            if (first[a.vehicle] < 0) first[a.vehicle] = a.distance_from_front_m;
        for (size_t v = 1; v < first.size(); ++v) ++count[std::lround(1e3 * (first[v] - first[v - 1]))];
    } else {
        // Bogies or axle pairs repeat every coach: an axle and the second behind it.
        const std::vector<AxleLoad>& a = train.axle_loads;
        for (size_t i = 2; i < a.size(); ++i)
            ++count[std::lround(1e3 * (a[i].distance_from_front_m - a[i - 2].distance_from_front_m))];
    }
    long best = 0;
    int most = 0;
    for (const auto& [mm, n] : count)
        if (n > most) best = mm, most = n;
    return 1e-3 * best;
}

int findDominantMode(const ModalBridge& bridge, const RecoveryRow& displacement) {
    Eigen::Index best = 0;
    (displacement.row.array().square().transpose() / bridge.calcAngularFrequencies().array().square()).maxCoeff(&best);
    return static_cast<int>(best);
}

std::vector<CriticalSpeed> findCriticalSpeedsOfMode(double l0_m, const ModalBridge& bridge, int mode,
                                                    double v_min_m_s, double v_max_m_s, int max_i) {
    std::vector<CriticalSpeed> out;
    if (l0_m <= 0) return out;
    for (int i = max_i; i >= 1; --i) {
        const double v = l0_m * bridge.frequency_hz[mode] / i;
        if (v >= v_min_m_s && v <= v_max_m_s) out.push_back({mode, i, bridge.frequency_hz[mode], v});
    }
    return out;
}

std::vector<CriticalSpeed> findCriticalSpeeds(double l0_m, const ModalBridge& bridge, double v_min_m_s,
                                              double v_max_m_s, int max_i) {
    std::vector<CriticalSpeed> out;
    for (int j = 0; j < bridge.getModeCount(); ++j)
        for (const CriticalSpeed& c : findCriticalSpeedsOfMode(l0_m, bridge, j, v_min_m_s, v_max_m_s, max_i))
            out.push_back(c);
    std::sort(out.begin(), out.end(),
              [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.speed_m_s < b.speed_m_s; });
    return out;
}

}  // namespace tb
