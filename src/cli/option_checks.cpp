#include "cli/option_checks.h"

#include "cli/commands.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace tb::cli {
namespace {

// The whole text as a number, or false.
bool parseNumber(const std::string& text, double& v) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno == 0 && std::isfinite(v);
}

}  // namespace

CLI::Validator numberIn(double lo, double hi, bool open_below) {
    std::ostringstream range;
    range << (open_below ? "above " : "from ") << lo << (open_below ? " up to " : " to ") << hi;
    return CLI::Validator(
        [lo, hi, open_below, r = range.str()](std::string& text) -> std::string {
            double v = 0;
            if (!parseNumber(text, v)) return "'" + text + "': expected a finite number " + r;
            if (v > hi || v < lo || (open_below && v == lo)) return "'" + text + "': expected a number " + r;
            return "";
        },
        "NUMBER " + range.str());
}

CLI::Validator integerIn(long long lo, long long hi) {
    const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            char* end = nullptr;
            errno = 0;
            const long long v = std::strtoll(text.c_str(), &end, 10);
            if (text.empty() || end != text.c_str() + text.size() || errno != 0 || v < lo || v > hi)
                return "'" + text + "': expected an integer " + range;
            return "";
        },
        "INTEGER " + range);
}

const CLI::Validator kNonEmptyPath(
    [](std::string& text) -> std::string { return text.empty() ? "expected a path, not an empty name" : ""; },
    "PATH");

bool parseRange(const std::string& text, double& lo, double& hi) {
    const size_t colon = text.find(':');
    return colon != std::string::npos && parseNumber(text.substr(0, colon), lo) &&
           parseNumber(text.substr(colon + 1), hi);
}

void checkSeparateOutputs(const std::string& option_a, const std::string& dir_a, const std::string& option_b,
                          const std::string& dir_b) {
    if (dir_a.empty() || dir_b.empty()) return;
    std::error_code ec;  // a path that cannot be resolved is compared as written
    const std::filesystem::path a = std::filesystem::weakly_canonical(dir_a, ec);
    const std::filesystem::path b = std::filesystem::weakly_canonical(dir_b, ec);
    if ((ec ? std::filesystem::path(dir_a).lexically_normal() == std::filesystem::path(dir_b).lexically_normal() : a == b))
        throw CommandFailed{kExitBadInput, option_a + " and " + option_b + " name one directory, " + dir_a +
                                               ": give each its own"};
}

}  // namespace tb::cli
