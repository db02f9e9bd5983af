// A result that is not a number: a run that diverged, a solver that could
// not meet its tolerance, a value that came out not finite. Not the input's
// fault as such (though an input may cause it), so its own exit code (3).
#pragma once

#include <stdexcept>

namespace tb {

class ResultError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace tb
