// Output sets whole or absent (io/output_set.h), through the command: a run
// that writes into a directory holding an earlier run's set is interrupted
// at each of its writes in turn (a full disk, SIGKILL, SIGTERM: tests/io/
// write_faults.cpp), and the directory must then show the earlier set or the
// new one, file for file, never a mixture and never a temporary file.
#include "cli/command_runner.h"
#include "test_paths.h"

#include <gtest/gtest.h>


#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace tb::test {
namespace {
namespace fs = std::filesystem;

using Snapshot = std::map<std::string, std::string>;  // visible path -> contents

// What a reader of DIR sees, links followed; hidden names (.trainbridge) aside.
Snapshot readVisible(const fs::path& dir) {
    Snapshot s;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink);
         it != fs::recursive_directory_iterator(); ++it) {
        const std::string name = it->path().filename().string();
        if (name[0] == '.') {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (it->is_directory()) continue;
        // The one line that differs between two runs of the same case: the cost.
        std::ifstream in(it->path());
        std::string text;
        for (std::string line; std::getline(in, line);)
            if (line.find("\"wall_time_s\"") == std::string::npos) text += line + "\n";
        s[it->path().lexically_relative(dir).string()] = text;
    }
    return s;
}

// Each file seen, and the set whose contents it has.
std::string describe(const Snapshot& seen, const Snapshot& earlier, const Snapshot& fresh) {
    std::string d;
    for (const auto& [name, text] : seen) {
        const auto e = earlier.find(name), f = fresh.find(name);
        d += name + (e != earlier.end() && e->second == text ? " (earlier)"
                     : f != fresh.end() && f->second == text ? " (new)"
                                                             : " (neither)") + ", ";
    }
    return d;
}

// Every name under DIR, hidden ones included, that is a writer's temporary.
std::vector<std::string> findTemporaries(const fs::path& dir, bool hidden_too) {
    std::vector<std::string> found;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        const std::string name = it->path().filename().string();
        if (!hidden_too && name == ".trainbridge") {
            it.disable_recursion_pending();
            continue;
        }
        if (name.find(".tmp-") != std::string::npos || name.find(".link-") != std::string::npos)
            found.push_back(it->path().string());
    }
    return found;
}

class OutputInterruption : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = test::getTestDir();
        const fs::path data = fs::path(TRAINBRIDGE_SOURCE_DIR) / "tests/testdata/coupling";
        std::ifstream in(data / "quarter_car_scenario.toml");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        for (const char* file : {"quarter_car_train.toml", "yang_yau_beam.toml"}) {
            const size_t at = text.find(std::string("\"") + file + "\"");
            text.replace(at, std::string(file).size() + 2, "\"" + (data / file).string() + "\"");
        }
        scenario_ = (root_ / "scenario.toml").string();
        std::ofstream(scenario_) << text;
    }
    void TearDown() override { fs::remove_all(root_); }

    // The earlier run: the staggered solver's set (with vehicles.csv).
    Result runEarlier(const fs::path& dir) const { return run("run " + scenario_ + " --solver staggered -o " + dir.string()); }
    // The new run: the moving-load model's set (no vehicles.csv), with a fault at write `at`.
    Result runNew(const fs::path& dir, const std::string& fault, int at) const {
        const std::string env = "env ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 LD_PRELOAD=" +
                                std::string(TRAINBRIDGE_WRITE_FAULTS) + " TB_FAULT=" + fault +
                                " TB_FAULT_AT=" + std::to_string(at) + " ";
        return run("run " + scenario_ + " --solver moving-load -o " + dir.string(), env);
    }

    fs::path root_;
    std::string scenario_;
};

TEST_F(OutputInterruption, AtEveryWriteTheDirectoryHoldsTheEarlierSetOrTheNewOne) {
    const fs::path earlier_dir = root_ / "earlier", new_dir = root_ / "new";
    ASSERT_EQ(runEarlier(earlier_dir).exit_code, 0);
    ASSERT_EQ(runNew(new_dir, "none", 0).exit_code, 0);
    const Snapshot earlier = readVisible(earlier_dir), fresh = readVisible(new_dir);
    ASSERT_TRUE(earlier.count("vehicles.csv") && !fresh.count("vehicles.csv"));
    ASSERT_NE(earlier.at("summary.json"), fresh.at("summary.json"));

    for (const std::string fault : {"enospc", "kill", "term"}) {
        int interrupted = 0;
        for (int at = 1;; ++at) {
            const fs::path dir = root_ / (fault + "-" + std::to_string(at));
            ASSERT_EQ(runEarlier(dir).exit_code, 0);
            const Result r = runNew(dir, fault, at);
            const Snapshot seen = readVisible(dir);
            EXPECT_TRUE(seen == earlier || seen == fresh) << fault << " at write " << at << ": a mixture of "
                                                          << describe(seen, earlier, fresh) << "\n" << r.out;
            EXPECT_EQ(findTemporaries(dir, false), std::vector<std::string>{}) << fault << " at write " << at;
            if (fault == "enospc" && r.exit_code != 0) {
                EXPECT_EQ(r.exit_code, 4) << r.out;  // an output that could not be written
                EXPECT_NE(r.out.find("error: cannot write"), std::string::npos) << r.out;
                EXPECT_TRUE(seen == earlier) << describe(seen, earlier, fresh);
            }
            // SIGTERM is held while the set is written, and ends the run after its commit.
            if (fault == "term" && r.exit_code != 0) {
                EXPECT_TRUE(seen == fresh) << "term at write " << at << ": " << describe(seen, earlier, fresh);
            }
            // A set that a killed run left behind goes with the next commit.
            ASSERT_EQ(runEarlier(dir).exit_code, 0);
            EXPECT_EQ(findTemporaries(dir, true), std::vector<std::string>{}) << fault << " at write " << at;
            EXPECT_EQ(std::distance(fs::directory_iterator(dir / ".trainbridge"), fs::directory_iterator{}), 2);
            fs::remove_all(dir);
            if (r.exit_code == 0) break;  // the fault came after the run's last write
            ++interrupted;
        }
        EXPECT_GT(interrupted, 10) << fault << ": the run has more writes than that";
    }
}

}  // namespace
}  // namespace tb::test
