#include "io/input_file.h"

#include "io/input_error.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tb {

std::string readInputText(const std::string& path, const std::string& what) {
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st))
        throw InputError(path, 0, "cannot open " + what + ": " + (ec ? ec.message() : "no such file"));
    if (std::filesystem::is_directory(st)) throw InputError(path, 0, "cannot open " + what + ": a directory, not a file");
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open " + what + ": " + std::strerror(errno ? errno : EACCES));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "cannot read " + what + ": " + std::strerror(errno ? errno : EIO));
    return text.str();
}

}  // namespace tb
