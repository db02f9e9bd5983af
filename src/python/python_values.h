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

// {column: array}, in the series' order.
pybind11::dict toPython(const std::vector<Series>& series);

}  // namespace tb::python
