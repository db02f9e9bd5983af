#include "output/mode_summaries.h"

#include "bridge/analytic_bridge.h"
#include "bridge/bridge_file.h"
#include "bridge/bridge_loader.h"
#include "bridge/fe_model_reader.h"
#include "bridge/modal_table.h"
#include "bridge/mode_checks.h"
#include "bridge/viaduct_table1.h"

#include <chrono>

namespace tb {
namespace {

nlohmann::json makeTable1Json(const std::vector<Table1Family>& families, const Eigen::VectorXd& f) {
    nlohmann::json t;
    for (const Table1Family& family : families) {
        if (family.symmetric_mode < 0) {
            t[family.key] = nullptr;  // no mode of this kind in the range computed
            continue;
        }
        t[family.key] = {{"symmetric_hz", f[family.symmetric_mode]},
                         {"antisymmetric_hz", f[family.antisymmetric_mode]},
                         {"symmetric_mode", family.symmetric_mode + 1},
                         {"antisymmetric_mode", family.antisymmetric_mode + 1}};
    }
    return t;
}

// Table 4 (the study's span model): one member per family, the lowest.
nlohmann::json makeTable4Json(const std::vector<Table1Family>& families, const Eigen::VectorXd& f) {
    nlohmann::json t;
    for (const Table1Family& family : families)
        t[family.key + "_hz"] = family.symmetric_mode < 0 ? nlohmann::json() : nlohmann::json(f[family.symmetric_mode]);
    return t;
}

// A viaduct description, or a model written element by element (no spans:
// modes are listed without the Table 1 reading).
ViaductModel readBridgeModel(const std::string& path, BridgeFileKind kind) {
    if (kind == BridgeFileKind::CompositeViaduct) return readViaductModel(path);
    ViaductModel v;
    v.name = path;
    v.fe = readFeModel(path);
    return v;
}

BridgeModesReport reportModalBridge(ModalBridge b) {
    BridgeModesReport r;
    r.summary = describeModalBridge(b);
    r.modal = std::move(b);
    return r;
}

}  // namespace

nlohmann::json describeVehicleModes(const std::string& vehicle, const std::vector<VehicleMode>& modes) {
    nlohmann::json j;
    j["vehicle"] = vehicle;
    j["modes"] = nlohmann::json::array();
    for (const VehicleMode& m : modes)
        j["modes"].push_back({{"frequency_hz", m.frequency_hz},
                              {"damped_frequency_hz", m.damped_frequency_hz},
                              {"damping_ratio", m.damping_ratio},
                              {"description", m.description}});
    return j;
}

nlohmann::json describeModalBridge(const ModalBridge& b) {
    nlohmann::json j;
    j["bridge"] = b.name;
    j["modes"] = nlohmann::json::array();
    for (int i = 0; i < b.getModeCount(); ++i)
        j["modes"].push_back({{"frequency_hz", b.frequency_hz[i]},
                              {"damping_ratio", b.damping_ratio[i]},
                              {"description", b.descriptions[i]}});
    return j;
}

nlohmann::json summariseViaductModes(const ViaductModes& m, double damping_ratio) {
    const ViaductModel& v = m.model;
    const FeSystem& sys = m.system;
    const Eigen::VectorXd f = m.solution.calcFrequencies_hz();
    nlohmann::json j;
    j["bridge"] = v.name;
    j["dofs"] = sys.K.rows();
    if (v.spans > 0) j["span_mass_t"] = v.span_mass_kg[0] / 1000;
    j["sturm_count"] = m.solution.sturm_count;
    j["windows"] = m.solution.windows;
    j["max_relative_residual"] = calcMaxRelativeResidual(sys.K, sys.M, m.solution.omega2, m.solution.shapes);
    j["max_orthonormality_error"] = calcMaxOrthonormalityError(sys.M, m.solution.shapes);
    j["modes"] = nlohmann::json::array();
    for (int i = 0; i < f.size(); ++i)
        j["modes"].push_back(
            {{"frequency_hz", f[i]}, {"damping_ratio", damping_ratio}, {"description", m.shapes[i].description}});
    // Table 1's two patterns need neighbouring spans; one span alone is Table 4's model.
    const std::vector<Table1Family> families = findTable1Families(m.shapes);
    if (v.spans > 1) j["paper_table1"] = makeTable1Json(families, f);
    if (v.spans == 1) j["paper_table4"] = makeTable4Json(families, f);
    return j;
}

BridgeModesReport reportBridgeModes(const std::string& path, const ModeRequest& request) {
    const BridgeFileKind kind = findBridgeFileKind(path);
    switch (kind) {
    case BridgeFileKind::ModalFile: return reportModalBridge(readModalFile(path));
    case BridgeFileKind::ModalTable: return reportModalBridge(readModalTable(path));
    case BridgeFileKind::SimplySupportedBeam:
    case BridgeFileKind::SimplySupportedChain: return reportModalBridge(readAnalyticBridge(path));
    case BridgeFileKind::FeModel:
    case BridgeFileKind::CompositeViaduct: break;
    }
    const auto start = std::chrono::steady_clock::now();
    BridgeModesReport r;
    r.solved = solveViaductModes(readBridgeModel(path, kind), request);
    const ViaductModes& m = *r.solved;
    r.summary = summariseViaductModes(m, kDefaultDampingRatio);
    r.summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (kind == BridgeFileKind::CompositeViaduct) r.modal = makeModalBridge(m, kDefaultDampingRatio);
    return r;
}

}  // namespace tb
