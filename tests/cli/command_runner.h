// The command run as a user runs it, in a shell: its exit code and everything it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tb::test {

struct Result {
    int exit_code;
    std::string out;  // stdout and stderr
};

// `prefix` goes before the binary (a launcher such as mpirun).
inline Result run(const std::string& args, const std::string& prefix = "") {
    const std::string cmd = prefix + std::string(TRAINBRIDGE_BINARY) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace tb::test
