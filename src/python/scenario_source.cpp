#include "python/scenario_source.h"

#include "io/toml_reader.h"
#include "python/python_values.h"
#include "scenario/default_scenario.h"

#include <filesystem>

namespace py = pybind11;

namespace tb::python {
namespace {

std::string findBaseDir(const py::object& base_dir) {
    if (base_dir.is_none()) return std::filesystem::current_path().string();
    return py::str(py::module_::import("os").attr("fspath")(base_dir)).cast<std::string>();
}

ScenarioSource readDefault() {
    ScenarioSource s;
    s.scenario = readDefaultScenario();  // InputError for a default that does not parse
    s.table = toml::parse(std::string_view(kDefaultScenarioText), std::string_view(kDefaultScenarioPath));
    s.source = kDefaultScenarioPath;
    s.base_dir = std::filesystem::path(kDefaultScenarioPath).parent_path().string();
    return s;
}

ScenarioSource readFile(const std::string& path) {
    ScenarioSource s;
    s.scenario = readScenario(path);
    s.table = TomlReader(path).parse();
    s.source = path;
    s.base_dir = std::filesystem::path(path).parent_path().string();
    return s;
}

}  // namespace

ScenarioSource makeScenarioSource(const py::object& scenario, const py::object& base_dir) {
    if (scenario.is_none()) return readDefault();
    if (py::isinstance<ScenarioSource>(scenario)) return scenario.cast<ScenarioSource>();
    if (py::isinstance<py::dict>(scenario)) {
        ScenarioSource s;
        s.source = "the scenario dict";
        s.table = toTomlTable(scenario.cast<py::dict>(), s.source);
        s.base_dir = findBaseDir(base_dir);
        s.scenario = parseScenarioTable(s.table, s.source, s.base_dir);
        return s;
    }
    if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__"))
        return readFile(py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>());
    throw py::type_error("scenario: expected None, a path, a dict or a trainbridge.Scenario, not " +
                         py::str(scenario.get_type().attr("__name__")).cast<std::string>());
}

ScenarioSource updateScenarioSource(const ScenarioSource& s, const py::dict& changes) {
    ScenarioSource u;
    u.source = s.source + ", updated from Python";
    u.table = mergeTables(s.table, toTomlTable(changes, u.source));
    u.base_dir = s.base_dir;
    u.scenario = parseScenarioTable(u.table, u.source, u.base_dir);
    return u;
}

}  // namespace tb::python
