#include "solvers/critical_speed.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tb {

double findRegularSpacing(const Train& train) {
    std::vector<double> first(train.vehicles.size(), -1);
    for (const Axle& a : train.findAxles())
        if (first[a.vehicle] < 0) first[a.vehicle] = a.distance_from_front_m;
    std::map<long, int> count;  // spacings to the millimetre
    for (size_t v = 1; v < first.size(); ++v) ++count[std::lround(1e3 * (first[v] - first[v - 1]))];
    long best = 0;
    int most = 0;
    for (const auto& [mm, n] : count)
        if (n > most) best = mm, most = n;
    return 1e-3 * best;
}

std::vector<CriticalSpeed> findCriticalSpeeds(double l0_m, const ModalBridge& bridge, double v_min_m_s,
                                              double v_max_m_s, int max_i) {
    std::vector<CriticalSpeed> out;
    if (l0_m <= 0) return out;
    for (int j = 0; j < bridge.getModeCount(); ++j)
        for (int i = 1; i <= max_i; ++i) {
            const double v = l0_m * bridge.frequency_hz[j] / i;
            if (v >= v_min_m_s && v <= v_max_m_s) out.push_back({j, i, bridge.frequency_hz[j], v});
        }
    std::sort(out.begin(), out.end(),
              [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.speed_m_s < b.speed_m_s; });
    return out;
}

}  // namespace tb
