// The command's exit codes, one per kind of failure (README, "Exit codes").
#pragma once

namespace tb::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitInternalError = 1,  // a bug: the message says what to report
    kExitBadInput = 2,       // error: FILE:LINE: what was expected
    kExitDiverged = 3,       // a run that diverged or a solver short of its tolerance
    kExitOutputFailed = 4,   // an output that could not be written: its path and why
};

}  // namespace tb::cli
