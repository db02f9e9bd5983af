// One fuzz harness per reader: an input written where the shipped files of
// its kind live (their relative paths resolve from there), then read the way
// the command reads it. A harness's outcome is the exit code the command
// would end with: 0, 2 (bad input) and 3 (diverged) are answers; 1 (an
// internal error), 4 (an output it could not write to its scratch directory),
// a crash or a hang are findings (tools/fuzz, docs/development.md).
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace tb::fuzz {

struct Harness {
    std::string name;        // tools/fuzz NAME; regression cases in tests/fuzz/regressions/NAME/
    std::string directory;   // of the input, relative to the source tree
    std::string file_name;   // of the input: its extension chooses the reader
    std::vector<std::string> seeds;  // shipped files (globs relative to the source tree)
    // A run longer than this is a hang. The harnesses that solve a model's
    // modes get minutes: the seven-span seed takes about a minute under the
    // sanitizers with a cold cache.
    int timeout_s = 60;
};

const std::vector<Harness>& getHarnesses();
// gtest prints a harness by its name.
inline void PrintTo(const Harness& h, std::ostream* os) { *os << h.name; }
const Harness* findHarness(const std::string& name);

struct Outcome {
    int exit_code = 0;
    std::string message;  // what the command printed on stderr, for a finding
};

// Runs one input through the harness in a scratch tree of its own under
// $TMPDIR (made on first use: symbolic links to the shipped vehicles, bridges
// and test data). The modal cache (out/cache, relative to the input's run) is
// $TRAINBRIDGE_FUZZ_CACHE when set, so that it outlives the process.
Outcome runHarness(const Harness& h, std::string_view input);

bool isFinding(const Outcome& o);

}  // namespace tb::fuzz
