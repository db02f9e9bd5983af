// Settings a computation cannot use (a step that does not divide the output
// interval, a run beyond the limits, records too short for the bridge's
// modes): the input's fault, which the caller that knows the file, key or
// option converts to InputError. Other std::invalid_argument from the
// library are broken preconditions, a programming error.
#pragma once

#include <stdexcept>

namespace tb {

class UnusableSettings : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace tb
