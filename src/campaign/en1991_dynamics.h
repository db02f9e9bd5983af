// EN 1991-2:2003 Section 6.4.6 and EN 1990 Annex A2 for a dynamic analysis
// of a railway bridge: the damping lower bounds of Table 6.6, the additional
// damping of eq. (6.13) for vehicle-bridge interaction on short spans, the
// modes to keep (A2.4.4.2.1(4)P: up to the greatest of 30 Hz, 1.5 n0 and the
// third mode), the deck-acceleration limits by track type, and the dynamic
// enhancement of eq. (6.14).
#pragma once

#include "common/named_enum.h"

#include <Eigen/Core>

namespace tb {

// The rows of Table 6.6.
enum class BridgeType { SteelComposite, PrestressedConcrete, ReinforcedConcrete };
inline constexpr NameTable<BridgeType, 3> kBridgeTypeNames{
    {{BridgeType::SteelComposite, "steel-composite"},
     {BridgeType::PrestressedConcrete, "prestressed-concrete"},
     {BridgeType::ReinforcedConcrete, "reinforced-concrete"}}};  // filler beam and reinforced concrete

// Table 6.6: the lower bound of the damping ratio (a fraction, not %) for a span of L m.
double calcTable66DampingRatio(BridgeType type, double span_m);

// Eq. (6.13): the damping ratio added for vehicle-bridge interaction (a
// fraction); zero from 30 m, where the standard stops giving it, and from
// 29.2 m, where its numerator turns negative.
double calcInteractionDampingRatio(double span_m);

// Track types of EN 1990 A2.4.4.2.1(4)P and their design deck accelerations.
enum class TrackType { Ballasted, DirectFastening };
inline constexpr NameTable<TrackType, 2> kTrackTypeNames{
    {{TrackType::Ballasted, "ballasted"}, {TrackType::DirectFastening, "direct-fastening"}}};
double getDeckAccelerationLimit_mps2(TrackType track);  // 3.5 ballasted, 5 direct fastening

// The highest frequency to keep: max(30 Hz, 1.5 n0, n3) from the bridge's
// frequencies in ascending order (n0 the first, n3 the third; a bridge with
// fewer than three modes leaves n3 out).
double calcModeCutoff_hz(const Eigen::VectorXd& ascending_frequency_hz);

// Eq. (6.14): phi'_dyn = max |y_dyn / y_stat| - 1, from the peaks of the same
// response, dynamic and static.
inline double calcDynamicEnhancement(double peak_dynamic, double peak_static) {
    return peak_dynamic / peak_static - 1;
}

}  // namespace tb
