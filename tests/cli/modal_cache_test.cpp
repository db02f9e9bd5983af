// The modal cache (bridge/bridge_loader.h) under concurrency and damage: two
// runs starting at once on a cold cache both succeed with the same modes and
// leave one whole entry; a truncated entry is solved again, not a failure.
#include "cli/command_runner.h"
#include "test_paths.h"

#include <gtest/gtest.h>


#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace tb::test {
namespace {
namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The files in the cache, temporaries included.
std::vector<fs::path> listCache(const fs::path& cache) {
    std::vector<fs::path> files;
    if (fs::exists(cache))
        for (const fs::directory_entry& e : fs::directory_iterator(cache)) files.push_back(e.path());
    return files;
}

class ModalCache : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = test::getTestDir();
        cache_ = root_ / "cache";
        const fs::path source = TRAINBRIDGE_SOURCE_DIR;
        scenario_ = (root_ / "scenario.toml").string();
        std::ofstream(scenario_) << "train = \"" << (source / "vehicles/etr500y.toml").string() << "\"\n"
                                 << "bridge = \"" << (source / "bridge/sesia/span2-beam.toml").string() << "\"\n"
                                 << "cache_dir = \"" << cache_.string() << "\"\n"
                                 << "speed_kmh = 288\nmodes = 10\nsolver = \"moving-load\"\n"
                                 << "[output]\npoints = [\"2B08Z\"]\nstrains = []\nstuds = []\n";
    }
    void TearDown() override { fs::remove_all(root_); }
    std::string command(const std::string& out) const {
        return std::string(TRAINBRIDGE_BINARY) + " run " + scenario_ + " -o " + (root_ / out).string() + " 2>&1";
    }

    fs::path root_, cache_;
    std::string scenario_;
};

TEST_F(ModalCache, TwoRunsOnAColdCacheBothSucceedAndLeaveOneWholeEntry) {
    for (int round = 0; round < 3; ++round) {
        fs::remove_all(cache_);
        // Started together, so that both find the cache cold and both write it.
        std::array<FILE*, 2> runs{popen(command("a").c_str(), "r"), popen(command("b").c_str(), "r")};
        for (FILE* p : runs) {
            std::string out;
            std::array<char, 4096> buf;
            for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
            EXPECT_EQ(pclose(p), 0) << out;
        }
        const std::vector<fs::path> entries = listCache(cache_);
        ASSERT_EQ(entries.size(), 1u);  // no temporary left beside it
        EXPECT_EQ(entries[0].extension(), ".json");
        EXPECT_EQ(readText(root_ / "a/bridge.csv"), readText(root_ / "b/bridge.csv"));
    }
}

TEST_F(ModalCache, ATruncatedEntryIsSolvedAgainAndReplaced) {
    ASSERT_EQ(run("run " + scenario_ + " -o " + (root_ / "a").string()).exit_code, 0);
    const fs::path entry = listCache(cache_).at(0);
    const std::string whole = readText(entry);
    std::ofstream(entry) << whole.substr(0, whole.size() / 2);  // a disk that filled while it was written
    const Result r = run("run " + scenario_ + " -o " + (root_ / "b").string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("solving the model again"), std::string::npos) << r.out;
    EXPECT_EQ(readText(entry), whole);
    EXPECT_EQ(readText(root_ / "a/bridge.csv"), readText(root_ / "b/bridge.csv"));
}

TEST_F(ModalCache, ACacheThatCannotBeWrittenSlowsTheRunButDoesNotStopIt) {
    std::ofstream(cache_) << "a file where the cache directory should be";
    const Result r = run("run " + scenario_ + " -o " + (root_ / "a").string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("modal cache not written"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tb::test
