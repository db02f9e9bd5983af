#include "io/output_set.h"

#include "io/output_error.h"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

namespace tb {
namespace fs = std::filesystem;
namespace {

const char* const kSetsFolder = ".trainbridge";
const char* const kCurrent = "current";

[[noreturn]] void fail(const fs::path& path, const std::error_code& ec) { throw OutputError(path.string(), ec.message()); }
[[noreturn]] void failErrno(const fs::path& path) { fail(path, std::error_code(errno, std::generic_category())); }

// A set's directory name carries its writer's process, so that a set left by
// a killed process can be told from one being written now.
std::string makeSetName() {
    static std::atomic<unsigned> calls{0};
    const auto ns = std::chrono::steady_clock::now().time_since_epoch().count();
    return "set-" + std::to_string(::getpid()) + "-" + std::to_string(ns) + "-" + std::to_string(calls++);
}

bool isAlive(pid_t pid) { return pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH; }

bool isWriterAlive(const std::string& set_name) {
    pid_t pid = 0;
    return std::sscanf(set_name.c_str(), "set-%d-", &pid) == 1 && isAlive(pid);
}

// A link being made (replaceByLink) by a process that was killed before its rename.
bool isLeftoverLink(const std::string& name) {
    const size_t at = name.rfind(".link-");
    pid_t pid = 0;
    return name[0] == '.' && at != std::string::npos && std::sscanf(name.c_str() + at, ".link-%d", &pid) == 1 &&
           !isAlive(pid);
}

// Replaces `link` by a symbolic link to `target` in one rename.
void replaceByLink(const fs::path& link, const fs::path& target) {
    const fs::path tmp = link.parent_path() / ("." + link.filename().string() + ".link-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove(tmp, ec);
    fs::create_symlink(target, tmp, ec);
    if (ec) fail(tmp, ec);
    if (std::rename(tmp.c_str(), link.c_str()) != 0) {
        const int e = errno;
        fs::remove(tmp, ec);
        fail(link, std::error_code(e, std::generic_category()));
    }
}

}  // namespace

std::string findVisiblePath(const std::string& path) {
    const std::string marker = std::string("/") + kSetsFolder + "/set-";
    const size_t at = path.find(marker);
    if (at == std::string::npos) return path;
    const size_t end = path.find('/', at + marker.size());
    return end == std::string::npos ? path : path.substr(0, at) + path.substr(end);
}

OutputSet::OutputSet(std::string dir) : dir_(std::move(dir)) {
    std::error_code ec;
    if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) fail(dir_, std::make_error_code(std::errc::not_a_directory));
    made_dir_ = !fs::exists(dir_, ec);
    fs::create_directories(dir_, ec);
    if (ec) fail(dir_, ec);
    const fs::path sets = fs::path(dir_) / kSetsFolder;
    set_dir_ = (sets / makeSetName()).string();
    // Another process dropping its set removes an empty .trainbridge: made again.
    for (int attempt = 0;; ++attempt) {
        fs::create_directories(sets, ec);
        if (ec) fail(sets, ec);
        if (fs::create_directory(set_dir_, ec) && !ec) break;
        if (ec != std::errc::no_such_file_or_directory || attempt == 2) fail(set_dir_, ec);
    }
    sigemptyset(&held_);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&held_, s);
    pthread_sigmask(SIG_BLOCK, &held_, &previous_mask_);
}

OutputSet::~OutputSet() {
    if (!committed_) {
        // What this set made, and only if nothing else came into it.
        std::error_code ec;
        fs::remove_all(set_dir_, ec);
        fs::remove(fs::path(dir_) / kSetsFolder, ec);  // removes an empty directory only
        if (made_dir_) fs::remove(dir_, ec);
    }
    // A signal held meanwhile is delivered now, to a directory holding one whole set.
    pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

void OutputSet::commit() {
    const fs::path dir = dir_, sets = dir / kSetsFolder, current = sets / kCurrent;
    const std::string set_name = fs::path(set_dir_).filename().string();
    std::error_code ec;
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(set_dir_, ec)) names.insert(e.path().filename().string());
    if (ec) fail(set_dir_, ec);

    fs::path previous;  // the set in force, if any
    if (fs::is_symlink(current, ec)) previous = sets / fs::read_symlink(current, ec);

    // Each name as a link through `current`. A file already under a name the
    // set writes (a user's, or an older trainbridge's) first joins the set in
    // force, so that the name shows the same contents until the swap.
    for (const std::string& name : names) {
        const fs::path at = dir / name, through = fs::path(kSetsFolder) / kCurrent / name;
        const fs::file_status st = fs::symlink_status(at, ec);
        if (fs::is_symlink(st) && fs::read_symlink(at, ec) == through) continue;
        if (!fs::exists(st)) {
            replaceByLink(at, through);
            continue;
        }
        if (previous.empty()) {
            previous = sets / makeSetName();
            if (!fs::create_directory(previous, ec) || ec) fail(previous, ec);
            replaceByLink(current, previous.filename());
        }
        // A directory cannot be linked twice: it moves, and its name is
        // absent until the link replaces it.
        const bool moved = fs::is_directory(st);
        // A name `previous` already has stays as it is there (a directory
        // renamed onto a full one gives ENOTEMPTY).
        if ((moved ? std::rename(at.c_str(), (previous / name).c_str()) : ::link(at.c_str(), (previous / name).c_str())) != 0 &&
            errno != EEXIST && errno != ENOTEMPTY)
            failErrno(previous / name);
        if (moved) fs::remove_all(at, ec);  // when `previous` already had the name
        replaceByLink(at, through);
    }

    replaceByLink(current, set_name);  // the commit
    committed_ = true;

    // Tidying, which an interruption may cut short without harm: the names of
    // the earlier set that this one lacks, the earlier set, and sets left by
    // killed processes.
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        if (isLeftoverLink(e.path().filename().string())) fs::remove(e.path(), ec);
        if (!e.is_symlink(ec) || names.count(e.path().filename().string())) continue;
        const fs::path target = fs::read_symlink(e.path(), ec);
        if (!ec && *target.begin() == kSetsFolder && !fs::exists(e.path(), ec)) fs::remove(e.path(), ec);
    }
    const fs::path in_force = fs::read_symlink(current, ec);  // ours, or a later writer's
    for (const fs::directory_entry& e : fs::directory_iterator(sets, ec)) {
        const std::string n = e.path().filename().string();
        if (isLeftoverLink(n)) fs::remove(e.path(), ec);
        if (n.rfind("set-", 0) != 0 || n == set_name || n == in_force.string()) continue;
        if (e.path() == previous || !isWriterAlive(n)) fs::remove_all(e.path(), ec);
    }
}

}  // namespace tb
