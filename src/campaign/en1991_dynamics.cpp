#include "campaign/en1991_dynamics.h"

#include <algorithm>

namespace tb {

double calcTable66DampingRatio(BridgeType type, double span_m) {
    // Percent at L >= 20 m and the rise per metre below it.
    double base = 0.5, rise = 0.125;
    if (type == BridgeType::PrestressedConcrete) base = 1.0, rise = 0.07;
    if (type == BridgeType::ReinforcedConcrete) base = 1.5, rise = 0.07;
    return 0.01 * (base + rise * std::max(0.0, 20 - span_m));
}

double calcInteractionDampingRatio(double span_m) {
    if (span_m >= 30) return 0;
    const double L = span_m;
    const double percent = (0.0187 * L - 0.00064 * L * L) / (1 - 0.0441 * L - 0.0044 * L * L + 0.000255 * L * L * L);
    return 0.01 * std::max(0.0, percent);  // its numerator changes sign at 29.2 m
}

double getDeckAccelerationLimit_mps2(TrackType track) { return track == TrackType::Ballasted ? 3.5 : 5.0; }

double calcModeCutoff_hz(const Eigen::VectorXd& f) {
    double cutoff = 30;
    if (f.size() > 0) cutoff = std::max(cutoff, 1.5 * f[0]);
    if (f.size() > 2) cutoff = std::max(cutoff, f[2]);
    return cutoff;
}

}  // namespace tb
