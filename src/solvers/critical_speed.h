// The critical speeds of a train on a bridge (the study's Section 4.4,
// after Fryba): loads repeating every l0 excite mode j in resonance at
// v = l0 f_j / i, i = 1, 2, ... For the ETR500Y, l0 = 26.1 m (a passenger
// car); with f1 = 4.15 Hz the study finds 389 km/h.
#pragma once

#include "bridge/modal_bridge.h"
#include "vehicle/consist.h"

#include <string>
#include <vector>

namespace tb {

// The train's regular spacing: the distance between the first axles of
// consecutive vehicles that occurs most often (0 for a single vehicle).
double findRegularSpacing(const Train& train);

struct CriticalSpeed {
    int mode = 0;  // 0-based, in the bridge's order
    int i = 1;
    double frequency_hz = 0, speed_m_s = 0;
};

// Every v = l0 f_j / i (i = 1..max_i) of the bridge's modes within [v_min, v_max], by speed.
std::vector<CriticalSpeed> findCriticalSpeeds(double l0_m, const ModalBridge& bridge, double v_min_m_s,
                                              double v_max_m_s, int max_i = 3);

}  // namespace tb
