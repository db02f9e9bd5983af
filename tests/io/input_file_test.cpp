// readInputText (io/input_file.h): the one reader of input files says which
// file and what is wrong with it.
#include "io/input_error.h"
#include "io/input_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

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
    const fs::path dir = fs::temp_directory_path() / ("tb-input-" + std::to_string(::getpid()));
    fs::create_directories(dir / "car.urdf");
    EXPECT_EQ(messageOf((dir / "car.urdf").string()),
              (dir / "car.urdf").string() + ": cannot open the vehicle file: a directory, not a file");
    EXPECT_EQ(messageOf((dir / "none.urdf").string()),
              (dir / "none.urdf").string() + ": cannot open the vehicle file: No such file or directory");
    std::ofstream(dir / "ok.urdf", std::ios::binary) << "<robot/>\n\x01";
    EXPECT_EQ(readInputText((dir / "ok.urdf").string(), "the vehicle file"), "<robot/>\n\x01");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace tb
