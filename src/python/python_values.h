// Values between Python and the library: JSON (summaries, mode tables) as
// plain dicts and lists, Python dicts as TOML tables (scenarios), histories
// as numpy arrays. The GIL must be held.
#pragma once

#include "output/run_outputs.h"

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace tb::python {

pybind11::object toPython(const nlohmann::json& j);
pybind11::object toPython(const toml::table& t);

// A dict of str keys to numbers, strings, booleans, lists and dicts;
// anything else is an InputError naming `source` and the key.
toml::table toTomlTable(const pybind11::dict& d, const std::string& source);

// The table with `changes` laid over it: a table in both is merged key by
// key, any other value replaced.
toml::table mergeTables(toml::table base, const toml::table& changes);

// Records from Python: a dict {channel: 1-D array} in its order, or a 2-D
// array (samples x channels) with `channels` naming its columns. InputError
// naming `source` for channels of unequal length, fewer than two samples,
// a name missing or given twice, or a value that is not a finite number.
struct ArrayRecords {
    std::vector<std::string> channels;
    Eigen::MatrixXd data;  // channels x samples
};
ArrayRecords toRecords(const pybind11::object& records, const pybind11::object& channels, const std::string& source);

// {column: array}, in the series' order.
pybind11::dict toPython(const std::vector<Series>& series);

}  // namespace tb::python
