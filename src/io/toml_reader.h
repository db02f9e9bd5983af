// Helpers for reading TOML input files with errors that name the file, the
// line and the key: every reader of a TOML file goes through one of these.
#pragma once

#include "common/named_enum.h"
#include "io/input_error.h"

#include <toml++/toml.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tb {

class TomlReader {
public:
    explicit TomlReader(std::string path) : path_(std::move(path)) {}

    const std::string& getPath() const { return path_; }
    toml::table parse() const;  // the whole file, or InputError with the line

    [[noreturn]] void fail(const toml::node* n, const std::string& msg) const {
        throw InputError(path_, n ? static_cast<int>(n->source().begin.line) : 0, msg);
    }
    void checkKeys(const toml::table& t, const std::vector<std::string>& allowed,
                   const std::string& where) const;

    template <class T>
    T require(const toml::table& t, const char* key, const std::string& where) const {
        const toml::node* n = t.get(key);
        if (!n) fail(&t, where + " needs the key '" + key + "'");
        return as<T>(*n, where + "." + key);
    }
    template <class T>
    T get(const toml::table& t, const char* key, T fallback, const std::string& where) const {
        const toml::node* n = t.get(key);
        return n ? as<T>(*n, where + "." + key) : fallback;
    }
    // An integer from lo to hi: a count that sizes something, read as 64 bits
    // so that nothing wraps, the range named in the message.
    int requireInteger(const toml::table& t, const char* key, const std::string& where, int lo, int hi) const;
    int getInteger(const toml::table& t, const char* key, int fallback, const std::string& where, int lo,
                   int hi) const;
    // A number within its physical range: above lo (at lo too when lo_allowed) up to hi.
    double requireInRange(const toml::table& t, const char* key, const std::string& where, double lo, double hi,
                          bool lo_allowed = false) const;
    // An array of distinct names (strings), or fallback when the key is absent.
    std::vector<std::string> getNames(const toml::table& t, const char* key, std::vector<std::string> fallback,
                                      const std::string& where) const;
    // The value named by the string at `key`; a name the table lacks, or a
    // value that is no string, fails with `message` (which lists the names).
    template <class E, std::size_t N>
    E getNamed(const toml::table& t, const char* key, E fallback, const NameTable<E, N>& names,
               const std::string& message) const {
        const toml::node* n = t.get(key);
        if (!n) return fallback;
        const std::optional<std::string> name = n->value<std::string>();
        const std::optional<E> v = name ? findNamed(names, *name) : std::nullopt;
        if (!v) fail(n, message);
        return *v;
    }
    // A number that must be > 0 (or >= 0 when zero_allowed).
    double requirePositive(const toml::table& t, const char* key, const std::string& where,
                           bool zero_allowed = false) const;
    // An array of exactly `size` numbers (any size when size < 0).
    std::vector<double> getNumbers(const toml::table& t, const char* key, int size,
                                   const std::string& where) const;

private:
    template <class T>
    T as(const toml::node& n, const std::string& where) const {
        if constexpr (std::is_same_v<T, double>) {
            if (n.is_integer()) return static_cast<double>(*n.value<int64_t>());
            // TOML has nan and inf; no quantity of ours is either.
            if (n.is_floating_point() && !std::isfinite(*n.value<double>()))
                fail(&n, where + ": expected a finite number");
        }
        std::optional<T> v = n.value_exact<T>();
        if (!v) fail(&n, where + ": expected " + describe<T>());
        return *v;
    }
    template <class T>
    static const char* describe() {
        if constexpr (std::is_same_v<T, double>) return "a number";
        if constexpr (std::is_same_v<T, int64_t>) return "an integer";
        if constexpr (std::is_same_v<T, bool>) return "true or false";
        return "a string";
    }

    std::string path_;
};

}  // namespace tb
