// The bridge's static response to a train's static loads at every position
// along the track (its influence-line response): for each output row, the
// peak |r q| with q = Omega^-2 Phi^T f, in the same modes a dynamic run
// uses, so that their ratio is the dynamic factor of EN 1991-2 eq. (6.14).
// Exact for the rail shapes' linear interpolation: the response is linear
// between the positions where some load passes a rail node, so those
// positions are all it evaluates.
#pragma once

#include "bridge/modal_bridge.h"
#include "solvers/moving_load_solver.h"

#include <vector>

namespace tb {

std::vector<double> calcPeakStaticResponse(const ModalBridge& bridge, const std::vector<MovingLoad>& loads,
                                           const std::vector<const RecoveryRow*>& rows);

}  // namespace tb
