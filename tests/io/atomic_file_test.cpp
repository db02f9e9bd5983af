// writeFileAtomically, writeFilesAtomically and writeJsonAtomically
// (io/atomic_file.h): a file, or a set of files, is written whole or not at
// all, and never holds a number that is not finite.
#include "common/result_error.h"
#include "io/atomic_file.h"
#include "io/output_error.h"
#include "test_paths.h"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace tb {
namespace {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::getTestDir();
    }
    void TearDown() override { fs::remove_all(dir_); }
    // Nothing but `expected` in the directory: no temporary file left.
    void expectOnly(int expected) const {
        EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), expected);
    }
    fs::path dir_;
};

TEST_F(AtomicFileTest, ANumberThatIsNotFiniteIsRefusedAndNothingIsWritten) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
        const std::string path = (dir_ / "bridge.csv").string();
        EXPECT_THROW(writeFileAtomically(path, "histories", [&](std::ostream& f) { f << "t,a\n0," << bad << "\n"; }),
                     ResultError);
        expectOnly(0);
    }
    // A float is refused as a double is.
    EXPECT_THROW(writeFileAtomically((dir_ / "f.csv").string(), "histories",
                                     [&](std::ostream& f) { f << std::numeric_limits<float>::quiet_NaN(); }),
                 ResultError);
    expectOnly(0);
}

TEST_F(AtomicFileTest, FiniteNumbersAreWrittenAsTheClassicLocaleWritesThem) {
    const std::string path = (dir_ / "ok.csv").string();
    writeFileAtomically(path, "numbers", [](std::ostream& f) { f << 1.5 << "," << -2e-300 << "," << 7 << "\n"; });
    std::ifstream in(path);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "1.5,-2e-300,7\n");
    expectOnly(1);
}

TEST_F(AtomicFileTest, AJsonDocumentWithANonFiniteNumberNamesWhereItIs) {
    nlohmann::json j = {{"points", {{"2B08Z", {{"max_abs_displacement_m", std::nan("")}}}}}};
    try {
        writeJsonAtomically((dir_ / "summary.json").string(), "the run summary", j, 2);
        FAIL();
    } catch (const ResultError& e) {
        EXPECT_NE(std::string(e.what()).find("/points/2B08Z/max_abs_displacement_m"), std::string::npos) << e.what();
    }
    expectOnly(0);
}

TEST_F(AtomicFileTest, AFileWhereADirectoryIsWantedIsAnOutputErrorWithTheSystemsReason) {
    std::ofstream(dir_ / "file") << "x";
    try {
        writeFileAtomically((dir_ / "file" / "summary.json").string(), "the run summary", [](std::ostream& f) { f << 1; });
        FAIL();
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
    }
    EXPECT_THROW(makeOutputDirectory((dir_ / "file").string()), OutputError);
}

TEST_F(AtomicFileTest, AWriterThatThrowsLeavesNoTemporary) {
    const std::string path = (dir_ / "summary.json").string();
    EXPECT_THROW(writeFileAtomically(path, "the run summary",
                                     [](std::ostream& f) {
                                         f << "{";
                                         throw std::runtime_error("the writer's own failure");
                                     }),
                 std::runtime_error);
    expectOnly(0);
}

// The earlier pair stays as it was when the second of a new pair fails: not
// the new first file beside the old second one, and no temporaries.
TEST_F(AtomicFileTest, SeveralFilesAreWrittenAllOrNone) {
    const std::string a = (dir_ / "profile.csv").string(), b = (dir_ / "psd.csv").string();
    auto read = [](const std::string& path) {
        std::ifstream in(path);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    writeFilesAtomically({{a, "the profile", [](std::ostream& f) { f << "old a\n"; }},
                          {b, "the spectrum", [](std::ostream& f) { f << "old b\n"; }}});
    EXPECT_THROW(writeFilesAtomically({{a, "the profile", [](std::ostream& f) { f << "new a\n"; }},
                                       {b, "the spectrum", [](std::ostream& f) { f << std::nan(""); }}}),
                 ResultError);
    EXPECT_EQ(read(a), "old a\n");
    EXPECT_EQ(read(b), "old b\n");
    expectOnly(2);
    writeFilesAtomically({{a, "the profile", [](std::ostream& f) { f << "new a\n"; }},
                          {b, "the spectrum", [](std::ostream& f) { f << "new b\n"; }}});
    EXPECT_EQ(read(a), "new a\n");
    EXPECT_EQ(read(b), "new b\n");
    expectOnly(2);
}

}  // namespace
}  // namespace tb
