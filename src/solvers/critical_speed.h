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
// consecutive vehicles that occurs most often (0 for a single vehicle); in a
// train of axle loads, between an axle and the second behind it (an HSLM
// train's coach length D).
double findRegularSpacing(const Train& train);

// The mode that carries most of a point's static flexibility, row_i^2 /
// omega_i^2 for its displacement row: at a mid-span sensor, the fundamental
// vertical bending mode (EN 1991-2's n0), whatever lateral or torsional
// modes lie below it.
int findDominantMode(const ModalBridge& bridge, const RecoveryRow& displacement);

struct CriticalSpeed {
    int mode = 0;  // 0-based, in the bridge's order
    int i = 1;
    double frequency_hz = 0, speed_m_s = 0;
};

// Every v = l0 f_j / i (i = 1..max_i) of the bridge's modes within [v_min, v_max], by speed.
std::vector<CriticalSpeed> findCriticalSpeeds(double l0_m, const ModalBridge& bridge, double v_min_m_s,
                                              double v_max_m_s, int max_i = 3);
// The same for one mode, by ascending speed.
std::vector<CriticalSpeed> findCriticalSpeedsOfMode(double l0_m, const ModalBridge& bridge, int mode,
                                                    double v_min_m_s, double v_max_m_s, int max_i = 3);

}  // namespace tb
