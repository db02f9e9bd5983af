#include "io/atomic_file.h"

#include "common/result_error.h"
#include "io/output_error.h"
#include "io/output_set.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>

namespace tb {
namespace {

// Formats numbers as the classic locale does, and refuses the non-finite:
// the stream then fails, and the writer learns why from `refused`.
class FiniteNumbers : public std::num_put<char> {
public:
    // The locale it is imbued with owns it (refs 0) and deletes it with the stream.
    explicit FiniteNumbers(double* refused) : refused_(refused) {}

protected:
    iter_type do_put(iter_type out, std::ios_base& str, char_type fill, double v) const override {
        check(v);
        return std::num_put<char>::do_put(out, str, fill, v);
    }
    iter_type do_put(iter_type out, std::ios_base& str, char_type fill, long double v) const override {
        check(static_cast<double>(v));
        return std::num_put<char>::do_put(out, str, fill, v);
    }

private:
    void check(double v) const {
        if (std::isfinite(v)) return;
        *refused_ = v;
        throw std::domain_error("not a finite number");
    }
    double* refused_;
};

// Whether j holds a number that is not finite; `at` is then the first's JSON
// pointer, built only once one is found (modal files hold millions of numbers).
bool findNonFinite(const nlohmann::json& j, std::string& at) {
    auto under = [&](const std::string& step) {
        at = "/" + step + (at == "/" ? "" : at);
        return true;
    };
    if (j.is_number_float() && !std::isfinite(j.get<double>())) {
        at = "/";
        return true;
    }
    if (j.is_object())
        for (const auto& [key, value] : j.items())
            if (findNonFinite(value, at)) return under(key);
    if (j.is_array())
        for (size_t i = 0; i < j.size(); ++i)
            if (findNonFinite(j[i], at)) return under(std::to_string(i));
    return false;
}

// Writes f to a temporary beside it and returns the temporary's name, or
// throws as writeFileAtomically does, with the temporary removed.
std::string writeTemporary(const OutputFile& f) {
    // Unique to this process and call: writers racing for one path (test
    // processes filling a cold modal cache) each rename a whole file of their own.
    static std::atomic<unsigned> calls{0};
    const std::string tmp = f.path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
    int error = 0;
    double refused = 0;  // NaN-free unless a non-finite number was refused
    errno = 0;
    std::ofstream out(tmp);
    out.imbue(std::locale(std::locale::classic(), new FiniteNumbers(&refused)));
    try {
        if (out) f.write(out);
    } catch (...) {
        out.close();
        std::remove(tmp.c_str());
        throw;
    }
    out.close();  // its flush can fail too: a full disk shows here
    if (!out) error = errno ? errno : EIO;
    if (!std::isfinite(refused)) {
        std::remove(tmp.c_str());
        std::ostringstream m;
        m << findVisiblePath(f.path) << ": " << f.what << " would hold " << refused << ", not a finite number";
        throw ResultError(m.str());
    }
    if (error) {
        std::remove(tmp.c_str());
        throw OutputError(findVisiblePath(f.path), f.what + ": " + std::strerror(error));
    }
    return tmp;
}

}  // namespace

void writeFilesAtomically(const std::vector<OutputFile>& files) {
    std::vector<std::string> tmps;
    try {
        for (const OutputFile& f : files) tmps.push_back(writeTemporary(f));
    } catch (...) {
        for (const std::string& tmp : tmps) std::remove(tmp.c_str());
        throw;
    }
    for (size_t i = 0; i < files.size(); ++i)
        if (std::rename(tmps[i].c_str(), files[i].path.c_str()) != 0) {
            const int error = errno;
            for (size_t j = i; j < files.size(); ++j) std::remove(tmps[j].c_str());
            throw OutputError(findVisiblePath(files[i].path), files[i].what + ": " + std::strerror(error));
        }
}

void writeFileAtomically(const std::string& path, const std::string& what,
                         const std::function<void(std::ostream&)>& write) {
    writeFilesAtomically({{path, what, write}});
}

void writeJsonAtomically(const std::string& path, const std::string& what, const nlohmann::json& j,
                         int indent) {
    if (std::string at; findNonFinite(j, at))
        throw ResultError(findVisiblePath(path) + ": " + what + " would hold a number that is not finite at " + at);
    writeFileAtomically(path, what, [&](std::ostream& out) { out << j.dump(indent) << "\n"; });
}

void makeParentDirectory(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) makeOutputDirectory(parent.string());
}

void makeOutputDirectory(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!ec && !std::filesystem::is_directory(dir)) ec = std::make_error_code(std::errc::not_a_directory);
    if (ec) throw OutputError(dir, ec.message());
}

}  // namespace tb
