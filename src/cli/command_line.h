// The whole command line, as `trainbridge` runs it: the subcommand's work and
// the exit code its outcome maps to (cli/exit_codes.h). In the library so
// that the fuzz harnesses run the commands in process.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tb::cli {

// How a command ended: its exit code and the message to print (empty when
// the command has said it already).
struct Outcome {
    int exit_code;
    std::string message;
};

// The exception in flight, as an outcome: the one place where failures are
// converted. Call only inside a catch block.
Outcome classifyCurrentException();

// Runs work and maps how it ended to an exit code, printing the message (the
// fuzz harnesses that call the library directly go through it too).
int runGuarded(const std::function<void()>& work);

int runCommandLine(int argc, const char* const* argv);
// args without the program's name.
int runCommandLine(const std::vector<std::string>& args);

}  // namespace tb::cli
