// A fault injected into the N-th write of a process (LD_PRELOAD): the calls
// through which a file or a link is written (write and writev to a file,
// rename, link, symlink) are counted, and the TB_FAULT_AT-th one fails as a
// full disk does (TB_FAULT=enospc) or kills the process (TB_FAULT=kill,
// SIGKILL; TB_FAULT=term, SIGTERM, then the call goes on). The interruption
// test runs the command under it at every N.
#include <dlfcn.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace {

std::atomic<long> calls{0};

// True when this call is to fail (errno set); may not return at all.
bool injectFault() {
    static const long at = [] {
        const char* v = std::getenv("TB_FAULT_AT");
        return v ? std::atol(v) : 0L;
    }();
    if (at <= 0 || ++calls != at) return false;
    const char* kind = std::getenv("TB_FAULT");
    if (kind && std::strcmp(kind, "kill") == 0) std::raise(SIGKILL);
    if (kind && std::strcmp(kind, "term") == 0) {
        std::raise(SIGTERM);
        return false;
    }
    errno = ENOSPC;
    return true;
}

template <class F>
F next(const char* name) {
    return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t n) {
    static const auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
    if (fd > 2 && injectFault()) return -1;
    return real(fd, buf, n);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
    static const auto real = next<ssize_t (*)(int, const struct iovec*, int)>("writev");
    if (fd > 2 && injectFault()) return -1;
    return real(fd, iov, count);
}

int rename(const char* from, const char* to) {
    static const auto real = next<int (*)(const char*, const char*)>("rename");
    if (injectFault()) return -1;
    return real(from, to);
}

int link(const char* from, const char* to) {
    static const auto real = next<int (*)(const char*, const char*)>("link");
    if (injectFault()) return -1;
    return real(from, to);
}

int symlink(const char* target, const char* at) {
    static const auto real = next<int (*)(const char*, const char*)>("symlink");
    if (injectFault()) return -1;
    return real(target, at);
}

}  // extern "C"
