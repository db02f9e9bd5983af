#include "io/input_file.h"

#include "io/input_error.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tb {
namespace {

// Where UTF-8 breaks in s (a byte that starts no character, a character cut
// short or too long, a surrogate), or npos: every input is UTF-8 text, and a
// name that is not would end as an internal error in a JSON output.
size_t findInvalidUtf8(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const int n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (n == 0 || i + n > s.size()) return i;
        std::uint32_t code = n == 1 ? c : c & (0x7F >> n);
        for (int k = 1; k < n; ++k) {
            const auto d = static_cast<unsigned char>(s[i + k]);
            if ((d >> 6) != 0x2) return i;
            code = (code << 6) | (d & 0x3F);
        }
        const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < least[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
        i += n;
    }
    return std::string::npos;
}

}  // namespace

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
    auto lineOf = [&](size_t at) { return static_cast<int>(std::count(s.begin(), s.begin() + at, '\n')) + 1; };
    if (const size_t nul = s.find('\0'); nul != std::string::npos)
        throw InputError(path, lineOf(nul), "a NUL byte: " + what + " must be text");
    if (const size_t bad = findInvalidUtf8(s); bad != std::string::npos)
        throw InputError(path, lineOf(bad), "a byte that is not UTF-8: " + what + " must be UTF-8 text");
    return s;
}

}  // namespace tb
