#include "bridge/bridge_loader.h"

#include "bridge/analytic_bridge.h"
#include "bridge/bridge_file.h"
#include "bridge/modal_table.h"
#include "bridge/viaduct_model.h"
#include "bridge/viaduct_modes.h"
#include "common/hash.h"
#include "common/version.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/output_error.h"

#include <filesystem>
#include <iostream>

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
    // The key: the model, the request, the file format and the program that solved it.
    const std::string key = hashText(text + "|" + std::to_string(request.count) + "|" +
                                     std::to_string(request.fmax_hz) + "|modal-file-1|" + kProgramVersion);
    const std::string cached = cache_dir + "/" + std::filesystem::path(path).stem().string() +
                               "-" + key + ".json";
    std::error_code ec;
    if (std::filesystem::is_regular_file(cached, ec)) {
        try {
            return readModalFile(cached);
        } catch (const InputError& e) {
            // Truncated or damaged (a full disk, a hand edit): solved again and replaced.
            std::cerr << "  modal cache: " << e.what() << "; solving the model again\n";
        }
    }

    ModalBridge b = makeModalBridge(solveViaductModes(readViaductModel(path), request), kDefaultDampingRatio);
    // The cache saves time and nothing else: a run whose cache cannot be written goes on.
    try {
        makeOutputDirectory(cache_dir);
        writeModalFile(b, cached);
    } catch (const OutputError& e) {
        std::cerr << "  modal cache not written: " << e.what() << "\n";
    }
    if (rebuilt) *rebuilt = true;
    return b;
}

}  // namespace tb
