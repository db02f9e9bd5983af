// A stable digest of a text, the same across builds and machines (unlike
// std::hash): FNV-1a, 64 bits, as 16 hex digits. Keys of the modal cache
// and of a campaign's stored cases.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace tb {

inline std::string hashText(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

}  // namespace tb
