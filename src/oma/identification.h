// One operational modal analysis, end to end, as `oma` and the Python module
// run it on records in memory: the reference channels found by name, the
// records decimated, covariance SSI over the orders, the stable modes
// selected, and each matched with a model's modes (MAC) when one is given.
#pragma once

#include "bridge/modal_bridge.h"
#include "oma/model_matching.h"
#include "oma/ssi_cov.h"
#include "oma/stabilisation.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tb {

// The largest settings any input may make: beyond them a slip would size
// the Toeplitz matrix past any memory.
inline constexpr int kMaxModelOrder = 1000;
inline constexpr int kMaxBlockRows = 10000;
inline constexpr int kMaxDecimation = 1000;

struct OmaSettings {
    std::vector<std::string> refs;  // reference channels, by name
    SsiOptions ssi;
    int decimate = 1;  // keep every N-th sample, low-passed first
};

struct Identification {
    double fs_hz = 0;   // after decimation
    long samples = 0;   // after decimation
    SsiResult result;
    StabilityCriteria criteria;
    std::vector<IdentifiedMode> modes;
    std::vector<ModelMatch> matches;  // per mode; mode -1 until matched with a model
};

// data: channels x samples at fs_hz. InputError naming `source` for a
// reference that is no channel or is given twice, no reference, settings
// beyond the limits above, and settings SSI cannot use on these records.
Identification identifyModes(const std::vector<std::string>& channels, const Eigen::MatrixXd& data, double fs_hz,
                             const OmaSettings& settings, const std::string& source);
// Each identified mode's match among the model's modes (MAC at the channels).
void matchModel(Identification& id, const std::vector<std::string>& channels, const ModalBridge& model);

// modes.json: {"records": source, "fs_hz", "modes": [{"frequency_hz",
// "damping_ratio", "mpc", "stable_poles", "shape": {channel: [re, im]},
// "model": {"mode", "frequency_hz", "description", "mac"} with a model}]}.
nlohmann::json describeIdentifiedModes(const Identification& id, const std::vector<std::string>& channels,
                                       const std::string& source, const ModalBridge* model);
// stabilisation.json: {"fs_hz", "poles": [{"order", "frequency_hz", "damping_ratio", "stable"}]}.
nlohmann::json describeStabilisation(const Identification& id);

}  // namespace tb
