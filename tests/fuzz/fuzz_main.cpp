// libFuzzer's entry points (tools/fuzz builds this with clang). The
// environment names the harness, TRAINBRIDGE_FUZZ_HARNESS ("list" prints
// their names), and may give TRAINBRIDGE_FUZZ_SEED_DIR, the corpus directory
// the harness's seeds (shipped files) are copied into before fuzzing starts.
// "list" prints each harness's name and timeout.
#include "fuzz/fuzz_harnesses.h"

#include <glob.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {
const tb::fuzz::Harness* harness = nullptr;

void copySeeds(const tb::fuzz::Harness& h, const std::filesystem::path& to) {
    namespace fs = std::filesystem;
    fs::create_directories(to);
    for (const std::string& pattern : h.seeds) {
        glob_t g{};
        if (::glob((std::string(TRAINBRIDGE_SOURCE_DIR) + "/" + pattern).c_str(), 0, nullptr, &g) == 0)
            for (std::size_t i = 0; i < g.gl_pathc; ++i)
                fs::copy_file(g.gl_pathv[i], to / ("seed-" + fs::path(g.gl_pathv[i]).filename().string()),
                              fs::copy_options::overwrite_existing);
        ::globfree(&g);
    }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* name = std::getenv("TRAINBRIDGE_FUZZ_HARNESS");
    if (name && std::string(name) == "list") {
        for (const tb::fuzz::Harness& h : tb::fuzz::getHarnesses()) std::printf("%s %d\n", h.name.c_str(), h.timeout_s);
        std::exit(0);
    }
    harness = tb::fuzz::findHarness(name ? name : "");
    if (!harness) {
        std::fprintf(stderr, "TRAINBRIDGE_FUZZ_HARNESS must name a harness (\"list\" lists them)\n");
        std::exit(2);
    }
    if (const char* seeds = std::getenv("TRAINBRIDGE_FUZZ_SEED_DIR")) copySeeds(*harness, seeds);
    return 0;
}

// An internal error is a finding like a crash: abort, so that libFuzzer keeps the input.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const tb::fuzz::Outcome o =
        tb::fuzz::runHarness(*harness, std::string_view(reinterpret_cast<const char*>(data), size));
    if (tb::fuzz::isFinding(o)) {
        std::fprintf(stderr, "finding: exit code %d\n%s\n", o.exit_code, o.message.c_str());
        std::abort();
    }
    return 0;
}
