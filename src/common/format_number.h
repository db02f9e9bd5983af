// A number as messages show it: ostream's default, six significant digits
// ("300", "0.025", "1e+05").
#pragma once

#include <sstream>
#include <string>

namespace tb {

inline std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace tb
