#include "io/atomic_file.h"

#include "io/output_error.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace tb {

void writeFileAtomically(const std::string& path, const std::string& what,
                         const std::function<void(std::ostream&)>& write) {
    // Unique to this process and call: writers racing for one path (test
    // processes filling a cold modal cache) each rename a whole file of their own.
    static std::atomic<unsigned> calls{0};
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
    int error = 0;
    {
        errno = 0;
        std::ofstream out(tmp);
        if (out) write(out);
        out.flush();
        if (!out) error = errno ? errno : EIO;
    }
    if (!error && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
    if (error) {
        std::remove(tmp.c_str());
        throw OutputError(path, what + ": " + std::strerror(error));
    }
}

void makeOutputDirectory(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!ec && !std::filesystem::is_directory(dir)) ec = std::make_error_code(std::errc::not_a_directory);
    if (ec) throw OutputError(dir, ec.message());
}

}  // namespace tb
