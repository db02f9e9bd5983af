// Every output file is written to a temporary name beside it and renamed
// when complete, so a failed run leaves no half-written file.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace tb {

// Calls write(stream) on a temporary file beside PATH (PATH.tmp-PID-N), then
// renames it to PATH. On any failure removes the temporary file and throws
// OutputError naming PATH, what it holds and the system's reason. A number
// written to the stream that is not finite is a ResultError instead: no
// output holds nan or inf.
void writeFileAtomically(const std::string& path, const std::string& what,
                         const std::function<void(std::ostream&)>& write);

// One of the files of writeFilesAtomically.
struct OutputFile {
    std::string path;
    std::string what;
    std::function<void(std::ostream&)> write;
};

// Several files, both or neither: every temporary is complete before the
// first rename (only a rename failing midway, which a full disk does not
// cause, leaves the earlier files renamed).
void writeFilesAtomically(const std::vector<OutputFile>& files);

// The same for a JSON document, which would write a non-finite number as
// null: ResultError naming the first, by its JSON pointer.
void writeJsonAtomically(const std::string& path, const std::string& what, const nlohmann::json& j,
                         int indent);

// DIR and its parents, or OutputError with the system's reason.
void makeOutputDirectory(const std::string& dir);
// The directory a single-file output goes into (nothing for a bare file name).
void makeParentDirectory(const std::string& path);

}  // namespace tb
