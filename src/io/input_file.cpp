#include "io/input_file.h"

#include "io/input_error.h"

#include <algorithm>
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
    // No format read here (TOML, JSON, CSV, URDF, UFF) holds a NUL byte, and
    // some parsers stop at one, ignoring what follows.
    const std::string s = text.str();
    if (const size_t nul = s.find('\0'); nul != std::string::npos)
        throw InputError(path, static_cast<int>(std::count(s.begin(), s.begin() + nul, '\n')) + 1,
                         "a NUL byte: " + what + " must be text");
    return s;
}

}  // namespace tb
