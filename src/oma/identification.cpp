#include "oma/identification.h"

#include "common/unusable_settings.h"
#include "io/input_error.h"
#include "oma/record_window.h"

#include <algorithm>

namespace tb {
namespace {

std::vector<int> findReferenceChannels(const std::vector<std::string>& channels, const std::vector<std::string>& refs,
                                       const std::string& source) {
    std::vector<int> found;
    for (const std::string& name : refs) {
        const auto it = std::find(channels.begin(), channels.end(), name);
        if (it == channels.end()) throw InputError(source, 0, "--refs: no channel named '" + name + "' in the header");
        if (std::find(found.begin(), found.end(), it - channels.begin()) != found.end())
            throw InputError(source, 0, "--refs: '" + name + "' given twice");
        found.push_back(it - channels.begin());
    }
    if (found.empty()) throw InputError(source, 0, "--refs needs at least one channel");
    return found;
}

}  // namespace

Identification identifyModes(const std::vector<std::string>& channels, const Eigen::MatrixXd& data, double fs_hz,
                             const OmaSettings& settings, const std::string& source) {
    const std::vector<int> refs = findReferenceChannels(channels, settings.refs, source);
    if (settings.decimate < 1 || settings.decimate > kMaxDecimation)
        throw InputError(source, 0, "--decimate: expected 1 to " + std::to_string(kMaxDecimation));
    const SsiOptions& s = settings.ssi;
    if (!(2 <= s.min_order && s.min_order < s.max_order && s.max_order <= kMaxModelOrder))
        throw InputError(source, 0, "--orders " + std::to_string(s.min_order) + ":" + std::to_string(s.max_order) +
                                        ": expected MIN:MAX with 2 <= MIN < MAX <= " + std::to_string(kMaxModelOrder));
    if (s.block_rows < 0 || s.block_rows > kMaxBlockRows)
        throw InputError(source, 0, "--block-rows: expected 1 to " + std::to_string(kMaxBlockRows) + " (0: chosen)");
    const Eigen::MatrixXd decimated = calcDecimatedRecords(data, fs_hz, settings.decimate);
    Identification id;
    id.fs_hz = fs_hz / settings.decimate;
    id.samples = decimated.cols();
    try {
        id.result = identifySsiCov(decimated, id.fs_hz, refs, settings.ssi);
    } catch (const UnusableSettings& e) {
        throw InputError(source, 0, e.what());
    }
    id.modes = selectModes(id.result, id.criteria);
    id.matches.resize(id.modes.size());
    return id;
}

void matchModel(Identification& id, const std::vector<std::string>& channels, const ModalBridge& model) {
    id.matches = findModelMatches(id.modes, model.frequency_hz, getModelShapesAt(model, channels));
}

nlohmann::json describeIdentifiedModes(const Identification& id, const std::vector<std::string>& channels,
                                       const std::string& source, const ModalBridge* model) {
    nlohmann::json j;
    j["records"] = source;
    j["fs_hz"] = id.fs_hz;
    j["modes"] = nlohmann::json::array();
    for (size_t i = 0; i < id.modes.size(); ++i) {
        const IdentifiedMode& m = id.modes[i];
        nlohmann::json shape;
        for (size_t ch = 0; ch < channels.size(); ++ch) shape[channels[ch]] = {m.shape[ch].real(), m.shape[ch].imag()};
        nlohmann::json mode = {{"frequency_hz", m.frequency_hz},
                               {"damping_ratio", m.damping_ratio},
                               {"mpc", m.mpc},
                               {"stable_poles", m.poles},
                               {"shape", shape}};
        const ModelMatch& best = id.matches[i];
        if (model && best.mode >= 0)
            mode["model"] = {{"mode", best.mode + 1},
                             {"frequency_hz", model->frequency_hz[best.mode]},
                             {"description", model->descriptions[best.mode]},
                             {"mac", best.mac}};
        j["modes"].push_back(mode);
    }
    return j;
}

nlohmann::json describeStabilisation(const Identification& id) {
    nlohmann::json diagram = nlohmann::json::array();
    for (const auto& order : calcStability(id.result, id.criteria))
        for (const StablePole& p : order)
            diagram.push_back({{"order", p.pole.order},
                               {"frequency_hz", p.pole.frequency_hz},
                               {"damping_ratio", p.pole.damping_ratio},
                               {"stable", p.stable}});
    return {{"fs_hz", id.fs_hz}, {"poles", diagram}};
}

}  // namespace tb
