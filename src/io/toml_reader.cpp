#include "io/toml_reader.h"

#include "io/input_file.h"

#include <algorithm>
#include <sstream>

namespace tb {
namespace {

// A key as a message names it: "[staggered] max_iterations", "axles[1].static_load_kN",
// or alone where `where` is the whole file ("the scenario").
std::string nameKey(const std::string& where, const char* key) {
    if (where[0] == '[') return where + " " + key;
    return where.rfind("the ", 0) == 0 ? std::string(key) : where + "." + key;
}

}  // namespace

toml::table TomlReader::parse() const {
    try {
        return toml::parse(readInputText(path_, "the file"), path_);
    } catch (const toml::parse_error& e) {
        throw InputError(path_, static_cast<int>(e.source().begin.line),
                         std::string(e.description()));
    }
}

void TomlReader::checkKeys(const toml::table& t, const std::vector<std::string>& allowed,
                           const std::string& where) const {
    for (const auto& [key, node] : t)
        if (std::find(allowed.begin(), allowed.end(), std::string(key.str())) == allowed.end())
            fail(&node, "unknown key '" + std::string(key.str()) + "' in " + where);
}

int TomlReader::requireInteger(const toml::table& t, const char* key, const std::string& where, int lo,
                               int hi) const {
    const int64_t v = require<int64_t>(t, key, where);
    const std::string name = nameKey(where, key);
    if (v < lo || v > hi)
        fail(t.get(key), name + ": expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                             ", not " + std::to_string(v));
    return static_cast<int>(v);
}

int TomlReader::getInteger(const toml::table& t, const char* key, int fallback, const std::string& where, int lo,
                           int hi) const {
    return t.get(key) ? requireInteger(t, key, where, lo, hi) : fallback;
}

std::vector<std::string> TomlReader::getNames(const toml::table& t, const char* key,
                                             std::vector<std::string> fallback, const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a) fail(n, nameKey(where, key) + ": expected an array of names");
    std::vector<std::string> out;
    for (const toml::node& e : *a) {
        if (!e.is_string()) fail(&e, nameKey(where, key) + ": expected names (strings)");
        const std::string name = *e.value<std::string>();
        // A name twice would write its columns twice and count its peaks twice.
        if (std::find(out.begin(), out.end(), name) != out.end())
            fail(&e, nameKey(where, key) + ": '" + name + "' given twice");
        out.push_back(name);
    }
    return out;
}

double TomlReader::requireInRange(const toml::table& t, const char* key, const std::string& where, double lo,
                                  double hi, bool lo_allowed) const {
    const double v = require<double>(t, key, where);
    if (!((v > lo || (lo_allowed && v == lo)) && v <= hi)) {
        std::ostringstream m;
        m << nameKey(where, key) << ": expected a number "
          << (lo_allowed ? "from " : "above ") << lo << (lo_allowed ? " to " : " up to ") << hi << ", not " << v;
        fail(t.get(key), m.str());
    }
    return v;
}

double TomlReader::requirePositive(const toml::table& t, const char* key, const std::string& where,
                                   bool zero_allowed) const {
    const double v = require<double>(t, key, where);
    if (!(v > 0 || (v == 0 && zero_allowed)))  // NaN fails too
        fail(t.get(key), where + "." + key + " must be " + (zero_allowed ? "zero or more" : "positive"));
    return v;
}

std::vector<double> TomlReader::getNumbers(const toml::table& t, const char* key, int size,
                                           const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a || (size >= 0 && static_cast<int>(a->size()) != size))
        fail(n, where + "." + key + ": expected an array of " +
                    (size >= 0 ? std::to_string(size) + " " : "") + "numbers");
    std::vector<double> v;
    for (const toml::node& x : *a) {
        v.push_back(as<double>(x, where + "." + key));
    }
    return v;
}

}  // namespace tb
