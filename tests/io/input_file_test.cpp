// readInputText (io/input_file.h): the one reader of input files says which
// file and what is wrong with it.
#include "io/input_error.h"
#include "io/input_file.h"
#include "test_paths.h"

#include <gtest/gtest.h>


#include <filesystem>
#include <fstream>

namespace tb {
namespace {
namespace fs = std::filesystem;

std::string messageOf(const std::string& path) {
    try {
        readInputText(path, "the vehicle file");
    } catch (const InputError& e) {
        EXPECT_EQ(e.getFile(), path);
        return e.what();
    }
    ADD_FAILURE() << path << " was read";
    return "";
}

TEST(InputFile, AMissingFileAndADirectoryAreNamedWithWhatIsWrong) {
    const fs::path dir = test::getTestDir();
    fs::create_directories(dir / "car.urdf");
    EXPECT_EQ(messageOf((dir / "car.urdf").string()),
              (dir / "car.urdf").string() + ": cannot open the vehicle file: a directory, not a file");
    EXPECT_EQ(messageOf((dir / "none.urdf").string()),
              (dir / "none.urdf").string() + ": cannot open the vehicle file: No such file or directory");
    std::ofstream(dir / "ok.urdf", std::ios::binary) << "<robot/>\n\x01";
    EXPECT_EQ(readInputText((dir / "ok.urdf").string(), "the vehicle file"), "<robot/>\n\x01");
    fs::remove_all(dir);
}

TEST(InputFile, TextThatIsNotUtf8OrHoldsANulIsRefusedWithItsLine) {
    const fs::path dir = test::getTestDir();
    const std::string path = (dir / "car.urdf").string();
    auto lineOf = [&](const std::string& text) {
        std::ofstream(path, std::ios::binary) << text;
        try {
            readInputText(path, "the vehicle file");
        } catch (const InputError& e) {
            return e.getLine();
        }
        return 0;
    };
    EXPECT_EQ(lineOf("<robot>\n<!-- \xA1 -->\n"), 2);           // a continuation byte alone
    EXPECT_EQ(lineOf("a\nb\nname=\"\xC3\"\n"), 3);             // a character cut short
    EXPECT_EQ(lineOf("\xC0\xAF"), 1);                              // an overlong '/'
    EXPECT_EQ(lineOf("\xED\xA0\x80"), 1);                          // a surrogate
    EXPECT_EQ(lineOf(std::string("x\n\0 garbage", 11)), 2);         // a NUL byte
    EXPECT_EQ(lineOf("Sesia \xE2\x80\x93 span 2, \xC2\xB0, \xF0\x9F\x9A\x84\n"), 0);  // UTF-8 is read
    fs::remove_all(dir);
}

}  // namespace
}  // namespace tb
