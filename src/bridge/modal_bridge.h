// ModalBridge: everything a coupled solver needs from a bridge and nothing
// more. Natural frequencies, damping ratios, mass-normalised shapes sampled
// at the rail nodes of each rail line (interpolated linearly between nodes,
// the study's eq. 12), and recovery rows: each named output (a sensor's
// displacement, a strain, a stud force) is a row r with value r . q.
// Solvers never need the FE model at run time.
#pragma once

#include "common/units.h"

#include <Eigen/Core>

#include <cmath>

#include <string>
#include <utility>
#include <vector>

namespace tb {

struct RailLine {
    std::string name;
    double y_m = 0;                // lateral position (y left), track frame of the bridge
    std::vector<double> x_m;       // rail nodes, ascending
    Eigen::MatrixXd vertical_m;    // x_m.size() x modes: uz of each mass-normalised shape
    Eigen::MatrixXd lateral_m;     // same for uy
};

// Where x falls on a rail line: between nodes `node` and `node + 1`, with the
// weights of eq. (12), alpha1 = d2 / (d1 + d2) and alpha2 = d1 / (d1 + d2).
// Off the line (x at or beyond its end nodes: rigid track) on_line is false
// and both weights are 0.
struct RailSegment {
    bool on_line = false;
    int node = 0;
    double alpha1 = 0, alpha2 = 0;
};
RailSegment findRailSegment(const RailLine& line, double x_m);

struct RecoveryRow {
    std::string name;      // e.g. "2B08Z"
    std::string quantity;  // "displacement", "strain", "force"
    std::string unit;      // of r . q with q in the modal coordinates: "m", "1", "N"
    Eigen::RowVectorXd row;
};

struct ModalBridge {
    std::string name;
    double length_m = 0;
    Eigen::VectorXd frequency_hz, damping_ratio;
    std::vector<std::string> descriptions;
    std::vector<RailLine> rail_lines;
    std::vector<RecoveryRow> outputs;

    int getModeCount() const { return frequency_hz.size(); }
    // omega = 2 pi f, and the diagonal of eq. (5), C* = 2 zeta omega (mass-normalised modes).
    Eigen::VectorXd calcAngularFrequencies() const { return kTwoPi * frequency_hz; }
    Eigen::VectorXd calcModalDamping() const { return 2 * damping_ratio.cwiseProduct(calcAngularFrequencies()); }
    // Shapes of rail line `line` at x (eq. 12), one value per mode; zero off the bridge.
    Eigen::RowVectorXd calcVerticalShapesAt(int line, double x_m) const;
    Eigen::RowVectorXd calcLateralShapesAt(int line, double x_m) const;
    const RailLine& getRailLine(int line) const;  // std::out_of_range for no such line
    int findRailLine(const std::string& name) const;  // -1 when absent
    // The rail lines a train on `track` (1, 2, ...) runs on, left and right:
    // trackN_left/_right, or a bridge's only line (twice) for track 1;
    // {-1, -1} when the bridge has neither.
    std::pair<int, int> findTrackRails(int track) const;
    const RecoveryRow* lookupOutput(const std::string& name) const;  // nullptr if absent
    const RecoveryRow& findOutput(const std::string& name) const;    // throws if absent
};

// InputError naming `source` for values out of any bridge's range, which the
// modal file and table readers both check: frequencies above 0 up to 100 kHz,
// damping ratios from 0 up to 1, mode-shape and output values finite and at
// most 1e10 (a mass-normalised shape of a 1 kg structure is about 1).
void checkModalRanges(const ModalBridge& bridge, const std::string& source);

// The first `count` modes of a bridge (count <= its mode count), every
// per-mode array cut to them.
ModalBridge keepModes(ModalBridge bridge, int count);
// The modes listed (indices into the bridge's), in that order.
ModalBridge selectModes(const ModalBridge& bridge, const std::vector<int>& modes);

// Writes the versioned modal file (JSON, format in docs/bridge.md); a failed
// write leaves no file. Reading checks every size against the mode count.
void writeModalFile(const ModalBridge& bridge, const std::string& path);
ModalBridge readModalFile(const std::string& path);
// The same file as text, every number to the digits that read back to the
// same double (so a bridge sent as text arrives bit for bit); `source` is
// what errors name.
std::string formatModalText(const ModalBridge& bridge);
ModalBridge parseModalText(const std::string& text, const std::string& source);

}  // namespace tb
