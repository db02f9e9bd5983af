// OutputSet (io/output_set.h): a set replaces the previous one whole, a set
// not committed leaves the previous one, and what is no set's is left alone.
#include "io/output_error.h"
#include "io/output_set.h"
#include "test_paths.h"

#include <gtest/gtest.h>


#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace tb {
namespace {
namespace fs = std::filesystem;

class OutputSetTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = test::getTestDir();
        dir_ = (root_ / "out").string();
    }
    void TearDown() override { fs::remove_all(root_); }

    // Commits a set of {name: contents}.
    void writeSet(const std::map<std::string, std::string>& files) {
        OutputSet set(dir_);
        for (const auto& [name, text] : files) std::ofstream(set.getDir() + "/" + name) << text;
        set.commit();
    }
    // What DIR shows to a reader: each visible name and its contents.
    std::map<std::string, std::string> read() const {
        std::map<std::string, std::string> seen;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
            const std::string name = e.path().filename().string();
            if (name[0] == '.' || fs::is_directory(e.path())) continue;
            std::ifstream in(e.path());
            seen[name] = std::string((std::istreambuf_iterator<char>(in)), {});
        }
        return seen;
    }
    // The sets kept in DIR/.trainbridge (besides the link `current`).
    int countSets() const {
        int n = 0;
        for (const fs::directory_entry& e : fs::directory_iterator(fs::path(dir_) / ".trainbridge"))
            n += e.path().filename() != "current";
        return n;
    }

    fs::path root_;
    std::string dir_;
};

TEST_F(OutputSetTest, ANewSetReplacesTheLastWholeAndDropsTheNamesItDoesNotWrite) {
    writeSet({{"summary.json", "1"}, {"irregularity.csv", "rough"}});
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "1"}, {"irregularity.csv", "rough"}}));
    writeSet({{"summary.json", "2"}, {"bridge.csv", "b"}});
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "2"}, {"bridge.csv", "b"}}));
    EXPECT_FALSE(fs::exists(fs::symlink_status(fs::path(dir_) / "irregularity.csv")));
    EXPECT_EQ(countSets(), 1);
}

TEST_F(OutputSetTest, ASetNotCommittedLeavesThePreviousOneAndNothingElse) {
    writeSet({{"summary.json", "1"}, {"bridge.csv", "b1"}});
    {
        OutputSet set(dir_);
        std::ofstream(set.getDir() + "/summary.json") << "2";
        // A failure before the commit: the set goes with its scope.
    }
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "1"}, {"bridge.csv", "b1"}}));
    EXPECT_EQ(countSets(), 1);
}

TEST_F(OutputSetTest, WhatIsNoSetsIsLeftAlone) {
    fs::create_directories(fs::path(dir_) / "cache");
    std::ofstream(fs::path(dir_) / "cache" / "bridge.json") << "modes";
    std::ofstream(fs::path(dir_) / "notes.txt") << "mine";
    writeSet({{"summary.json", "1"}});
    writeSet({{"summary.json", "2"}});
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "2"}, {"notes.txt", "mine"}}));
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir_) / "cache" / "bridge.json"));
}

TEST_F(OutputSetTest, AFileOfAnOlderRunUnderTheSetsNameIsReplaced) {
    fs::create_directories(dir_);
    std::ofstream(fs::path(dir_) / "summary.json") << "plain";
    writeSet({{"summary.json", "new"}});
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "new"}}));
    EXPECT_EQ(countSets(), 1);
}

TEST_F(OutputSetTest, DirectoriesInASetAreReplacedWithIt) {
    for (const char* text : {"1", "2"}) {
        OutputSet set(dir_);
        fs::create_directories(set.getDir() + "/monolithic");
        std::ofstream(set.getDir() + "/monolithic/summary.json") << text;
        set.commit();
        std::ifstream in(fs::path(dir_) / "monolithic" / "summary.json");
        EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), text);
    }
    EXPECT_EQ(countSets(), 1);
}

TEST_F(OutputSetTest, TheSetOfAKilledWriterIsRemovedByTheNextCommit) {
    writeSet({{"summary.json", "1"}});
    // No process has a pid this large (pid_max is at most 2^22).
    fs::create_directories(fs::path(dir_) / ".trainbridge" / "set-99999999-1-0");
    writeSet({{"summary.json", "2"}});
    EXPECT_FALSE(fs::exists(fs::path(dir_) / ".trainbridge" / "set-99999999-1-0"));
    EXPECT_EQ(countSets(), 1);
}

volatile std::sig_atomic_t terminations = 0;

TEST_F(OutputSetTest, ASignalWhileTheSetIsWrittenIsDeliveredAfterTheCommit) {
    auto* previous = std::signal(SIGTERM, [](int) { ++terminations; });
    terminations = 0;
    {
        OutputSet set(dir_);
        std::ofstream(set.getDir() + "/summary.json") << "1";
        std::raise(SIGTERM);
        EXPECT_EQ(terminations, 0);  // held while the set is half written
        set.commit();
    }
    EXPECT_EQ(terminations, 1);
    std::signal(SIGTERM, previous);
    EXPECT_EQ(read(), (std::map<std::string, std::string>{{"summary.json", "1"}}));
}

TEST_F(OutputSetTest, ADirectoryThatCannotBeMadeIsAnOutputErrorNamingIt) {
    std::ofstream(root_ / "file") << "x";
    try {
        OutputSet set((root_ / "file").string());
        FAIL();
    } catch (const OutputError& e) {
        EXPECT_EQ(e.getPath(), (root_ / "file").string());
        EXPECT_NE(std::string(e.what()).find("ot a directory"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace tb
