// The ModalBridge a solver reads, from a bridge file of any kind that has
// rail lines (findBridgeFileKind decides): a modal file (.json), a modal
// table (.csv), a closed-form beam or chain, or a viaduct model; a type =
// "fe" model is refused. A viaduct's modes are cached in `cache_dir` under
// a key made of the model file's contents and the request, and rebuilt only
// when one of them changes.
#pragma once

#include "bridge/modal_bridge.h"
#include "bridge/modal_solver.h"

#include <string>

namespace tb {

// The damping ratio given to every mode of a solved model (the study's 2.5%).
constexpr double kDefaultDampingRatio = 0.025;
// Where solved modes are cached when an input names no cache.
constexpr const char* kDefaultCacheDir = "out/cache";

ModalBridge loadModalBridge(const std::string& path, const ModeRequest& request,
                            const std::string& cache_dir, bool* rebuilt = nullptr);

}  // namespace tb
