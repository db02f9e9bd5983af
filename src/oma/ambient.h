// Synthetic ambient records from a ModalBridge: spatially random white-noise
// forces at every rail node (vertical and lateral, independent), the modal
// equations advanced exactly between samples, accelerations read out at the
// requested outputs, plus measurement noise. The whole identification chain
// can so be exercised without field data.
#pragma once

#include "bridge/modal_bridge.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

struct AmbientOptions {
    double duration_s = 0, fs_hz = 0;
    std::vector<std::string> channels;  // names of the bridge's outputs
    double noise_ratio = 0.05;          // measurement noise std / channel RMS
    unsigned seed = 1;
};

// The most values a record set (and its settling time) may hold: 800 MB.
inline constexpr double kMaxAmbientValues = 1e8;

// channels x samples of acceleration (m/s^2, up to the arbitrary force scale).
// Modes above 0.45 fs are left out: sampled, they would alias. UnusableSettings
// when no mode is left, for records beyond kMaxAmbientValues and for modes
// too lightly damped to settle (an undamped bridge).
Eigen::MatrixXd simulateAmbient(const ModalBridge& bridge, const AmbientOptions& options);

}  // namespace tb
