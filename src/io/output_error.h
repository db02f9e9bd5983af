// The one exception type for an output that could not be written: the path
// and the system's reason (a full disk, a read-only directory, a file where
// a directory is wanted). Not the input's fault, so its own exit code (4).
#pragma once

#include <stdexcept>
#include <string>

namespace tb {

class OutputError : public std::runtime_error {
public:
    OutputError(std::string path, const std::string& reason)
        : std::runtime_error(path + ": " + reason), path_(std::move(path)) {}

    const std::string& getPath() const { return path_; }

private:
    std::string path_;
};

}  // namespace tb
