// A scenario as the Python module holds it: the parsed Scenario and the
// table it came from, so that a study can change keys and run it again.
#pragma once

#include "scenario/scenario.h"

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <string>

namespace tb::python {

struct ScenarioSource {
    toml::table table;  // as read or given
    std::string source;  // what errors name: the file, or "the scenario dict"
    std::string base_dir;  // what its paths are relative to
    Scenario scenario;
};

// None: the embedded default (the command line's without a file); a path
// (str or os.PathLike); a dict, its paths relative to base_dir (None: the
// working directory); or a ScenarioSource, as it is.
ScenarioSource makeScenarioSource(const pybind11::object& scenario, const pybind11::object& base_dir);

// The source with `changes` (a dict) laid over its table and parsed again.
ScenarioSource updateScenarioSource(const ScenarioSource& s, const pybind11::dict& changes);

}  // namespace tb::python
