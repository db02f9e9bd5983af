// Every output file is written to a temporary name beside it and renamed
// when complete, so a failed run leaves no half-written file.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace tb {

// Calls write(stream) on a temporary file beside PATH (PATH.tmp-PID-N), then
// renames it to PATH. On any failure removes the temporary file and throws
// OutputError naming PATH, what it holds and the system's reason.
void writeFileAtomically(const std::string& path, const std::string& what,
                         const std::function<void(std::ostream&)>& write);

// DIR and its parents, or OutputError with the system's reason.
void makeOutputDirectory(const std::string& dir);

}  // namespace tb
