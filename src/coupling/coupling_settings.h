// How a train is put on a bridge and how its wheels touch the rails: plain
// settings, shared by the solvers (solvers/run_settings.h) without Simbody.
#pragma once

#include "common/named_enum.h"

namespace tb {

// hertz: a spring linearised at each wheel's static load; linear: a spring of
// the stiffness given; rigid: perfect contact, the rail holds the wheelsets
// (held_wheelsets.h).
enum class ContactLaw { Hertz, Linear, Rigid };
inline constexpr NameTable<ContactLaw, 3> kContactLawNames{
    {{ContactLaw::Hertz, "hertz"}, {ContactLaw::Linear, "linear"}, {ContactLaw::Rigid, "rigid"}}};

struct ContactSettings {
    ContactLaw law = ContactLaw::Rigid;
    double stiffness_N_m = 0;      // per wheel, for law = "linear"
    double lateral_stiffness_N_m = 1e8;  // per wheel, contact springs: the wheelset follows the rail laterally
    double wheel_radius_m = 0;     // 0: the wheelset's centre height in its URDF
};

struct TrainPlacement {
    int track = 1;                 // runs on rail lines trackN_left/right (or the bridge's single line)
    double speed_m_s = 0;
    double front_x0_m = 0;         // the leading axle's position at t = 0 (negative: before the bridge)

    // Where a point of the train x_ref_m behind the leading axle (travelling
    // frame, <= 0) is at time t: how every solver moves the train.
    double findX(double x_ref_m, double t_s) const { return front_x0_m + speed_m_s * t_s + x_ref_m; }
};

}  // namespace tb
