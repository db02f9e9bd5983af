#include "bridge/bridge_loader.h"

#include "bridge/analytic_bridge.h"
#include "bridge/bridge_file.h"
#include "bridge/modal_table.h"
#include "bridge/viaduct_modal_bridge.h"
#include "bridge/viaduct_model.h"
#include "bridge/viaduct_modes.h"
#include "common/hash.h"
#include "io/input_error.h"
#include "io/input_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace tb {

ModalBridge loadModalBridge(const std::string& path, const ModeRequest& request,
                            const std::string& cache_dir, bool* rebuilt) {
    if (rebuilt) *rebuilt = false;
    int type_line = 0;
    switch (findBridgeFileKind(path, &type_line)) {
    case BridgeFileKind::ModalFile: return readModalFile(path);
    case BridgeFileKind::ModalTable: return readModalTable(path);
    case BridgeFileKind::SimplySupportedBeam:
    case BridgeFileKind::SimplySupportedChain: return readAnalyticBridge(path);
    case BridgeFileKind::FeModel:
        throw InputError(path, type_line, "a solver needs rail lines, which a type = \"fe\" model "
                                          "does not have: expected a composite-viaduct, a "
                                          "closed-form beam, a modal file (.json) or table (.csv)");
    case BridgeFileKind::CompositeViaduct: break;
    }

    const std::string text = readInputText(path, "the bridge model");
    const std::string key = hashText(text + "|" + std::to_string(request.count) + "|" +
                                     std::to_string(request.fmax_hz) + "|modal-file-1");
    const std::string cached = cache_dir + "/" + std::filesystem::path(path).stem().string() +
                               "-" + key + ".json";
    if (std::filesystem::exists(cached)) return readModalFile(cached);

    ViaductModes m = solveViaductModes(readViaductModel(path), request);
    std::vector<std::string> descriptions;
    for (const ViaductModeShape& s : m.shapes) descriptions.push_back(s.description);
    ModalBridge b = makeViaductModalBridge(m.model, m.system, m.solution, descriptions,
                                           kDefaultDampingRatio);
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    if (ec) throw InputError(cache_dir, 0, "cannot create the modal cache directory");
    writeModalFile(b, cached);
    if (rebuilt) *rebuilt = true;
    return b;
}

}  // namespace tb
