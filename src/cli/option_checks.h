// Checks of the commands' option values, for CLI11: its own number checks
// (PositiveNumber, Range) let nan and inf through and read "2:10x" as far as
// it goes. Each check names the range it wanted.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace tb::cli {

// A finite number from lo to hi (above lo, not at it, when open_below).
CLI::Validator numberIn(double lo, double hi, bool open_below = false);
// An integer from lo to hi.
CLI::Validator integerIn(long long lo, long long hi);
// A path that is not empty (an empty one would name the root or the working directory).
extern const CLI::Validator kNonEmptyPath;

// CommandFailed (bad input) when two options name one output directory:
// each writes a whole set there, and the second would replace the first.
void checkSeparateOutputs(const std::string& option_a, const std::string& dir_a, const std::string& option_b,
                          const std::string& dir_b);

// "LO:HI" as two numbers, each a whole part of the text; false when it is not.
bool parseRange(const std::string& text, double& lo, double& hi);

}  // namespace tb::cli
