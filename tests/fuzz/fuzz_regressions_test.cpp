// The fuzz campaign's findings, kept: every file in tests/fuzz/regressions/NAME/
// is run through harness NAME and must end as an answer (exit code 0, 2 or
// 3), not as an internal error, a crash or a hang.
#include "fuzz/fuzz_harnesses.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace tb::fuzz {
namespace {
namespace fs = std::filesystem;

class FuzzRegressions : public ::testing::TestWithParam<Harness> {};

TEST_P(FuzzRegressions, EveryKeptInputEndsAsAnAnswer) {
    const fs::path dir = fs::path(TRAINBRIDGE_SOURCE_DIR) / "tests/fuzz/regressions" / GetParam().name;
    if (!fs::exists(dir)) GTEST_SKIP() << "no regression cases for " << GetParam().name;
    int cases = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        std::ifstream in(e.path(), std::ios::binary);
        const std::string input((std::istreambuf_iterator<char>(in)), {});
        const Outcome o = runHarness(GetParam(), input);
        EXPECT_FALSE(isFinding(o)) << e.path() << ": exit code " << o.exit_code << "\n" << o.message;
        // An answer of bad input says where, on a line "error: FILE...".
        if (o.exit_code == 2) {
            EXPECT_TRUE(o.message.rfind("error: ", 0) == 0 || o.message.find("\nerror: ") != std::string::npos)
                << e.path() << "\n" << o.message;
        }
        ++cases;
    }
    EXPECT_GT(cases, 0);
}

INSTANTIATE_TEST_SUITE_P(Harnesses, FuzzRegressions, ::testing::ValuesIn(getHarnesses()),
                         [](const ::testing::TestParamInfo<Harness>& p) { return p.param.name; });

}  // namespace
}  // namespace tb::fuzz
