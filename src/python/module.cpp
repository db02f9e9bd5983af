// The Python module `trainbridge`: the library's runs, comparisons and mode
// analyses with numpy arrays and plain dicts whose field names are those of
// the command line's files (docs/python.md). Solves release the GIL, so that
// a thread pool of runs uses every core.
#include "bridge/modal_solver.h"
#include "common/format_number.h"
#include "common/units.h"
#include "common/version.h"
#include "cli/commands.h"
#include "bridge/bridge_loader.h"
#include "io/input_error.h"
#include "oma/identification.h"
#include "oma/records_reader.h"
#include "output/comfort_summary.h"
#include "io/output_error.h"
#include "output/compare_outputs.h"
#include "output/mode_summaries.h"
#include "output/run_outputs.h"
#include "python/python_errors.h"
#include "python/python_values.h"
#include "python/scenario_source.h"
#include "scenario/scenario_bridge.h"
#include "scenario/scenario_run.h"
#include "scenario/scenario_track.h"
#include "vehicle/consist.h"
#include "vehicle/multibody_linearization.h"
#include "vehicle/urdf_reader.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace py = pybind11;

namespace tb::python {
namespace {

std::string findPath(const py::object& path) {
    return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

// An integer argument from lo to hi; InputError naming it otherwise.
int findInteger(const py::object& v, const char* name, int lo, int hi) {
    if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__index__"))
        throw InputError(name, 0, py::repr(v).cast<std::string>() + ": expected an integer");
    const py::int_ i(py::reinterpret_borrow<py::object>(v));
    if (i < py::int_(lo) || py::int_(hi) < i)
        throw InputError(name, 0, py::repr(i).cast<std::string>() + ": expected an integer from " + std::to_string(lo) +
                                      " to " + std::to_string(hi));
    return i.cast<int>();
}

// A number argument; InputError naming it when it is none.
double findNumber(const py::object& v, const char* name) {
    if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__float__"))
        throw InputError(name, 0, py::repr(v).cast<std::string>() + ": expected a number");
    return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

// The solver named, or the scenario's own when the name is None.
SolverKind findSolver(const Scenario& s, const py::object& name) {
    if (name.is_none()) return s.solver;
    const std::string n = py::str(name).cast<std::string>();
    if (const std::optional<SolverKind> k = findNamed(kSolverNames, n)) return *k;
    throw InputError("solver", 0, "'" + n + "': expected " + listNames(kSolverNames, "'"));
}

// What a run hands back: its results and the bridge's outputs made from them.
struct Run {
    Results results;
    BridgeHistories histories;
    nlohmann::json summary;
};

Run makeRun(Results r, const ModalBridge& bridge, const OutputSettings& o) {
    BridgeHistories h = calcBridgeHistories(r, bridge, o);
    nlohmann::json summary = summariseRun(r, h, o);
    return {std::move(r), std::move(h), std::move(summary)};
}

// A scenario's train and bridge, loaded and its track made, once for every solver run on them.
struct Loaded {
    Scenario scenario;
    Train train;
    ModalBridge bridge;
};

Loaded load(Scenario s) {
    Train train = readTrain(s.train_file);
    ModalBridge bridge = loadScenarioBridge(s);
    s.run.irregularity = makeScenarioIrregularity(s, train, bridge, s.run.placement.speed_m_s);
    return {std::move(s), std::move(train), std::move(bridge)};
}

py::dict toPython(const Run& run) {
    const Results& r = run.results;
    py::dict d;
    d["summary"] = python::toPython(run.summary);
    d["time_s"] = r.time_s;
    d["bridge"] = python::toPython(listBridgeSeries(run.histories));
    d["vehicles"] = python::toPython(listVehicleSeries(r));
    d["wheel_rail"] = python::toPython(listWheelSeries(r));
    d["modal"] = py::dict(py::arg("q") = r.q, py::arg("qddot") = r.qddot);
    return d;
}

py::dict describeShapes(const ModalBridge& b) {
    py::dict lines, outputs;
    for (const RailLine& l : b.rail_lines)
        lines[py::str(l.name)] = py::dict(py::arg("y_m") = l.y_m,
                                          py::arg("x_m") = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(l.x_m.data(), l.x_m.size())),
                                          py::arg("vertical_m") = l.vertical_m, py::arg("lateral_m") = l.lateral_m);
    for (const RecoveryRow& o : b.outputs)
        outputs[py::str(o.name)] = py::dict(py::arg("quantity") = o.quantity, py::arg("unit") = o.unit,
                                            py::arg("row") = Eigen::VectorXd(o.row.transpose()));
    return py::dict(py::arg("rail_lines") = lines, py::arg("outputs") = outputs);
}

py::dict run(const py::object& scenario, const py::object& solver, const py::object& base_dir) {
    const ScenarioSource source = callGuarded([&] { return makeScenarioSource(scenario, base_dir); });
    const SolverKind kind = callGuarded([&] { return findSolver(source.scenario, solver); });
    const Run result = callReleased([&] {
        Loaded l = load(source.scenario);
        return makeRun(runScenario(l.scenario, kind, l.train, l.bridge), l.bridge, l.scenario.output);
    });
    return toPython(result);
}

py::dict compare(const py::object& scenario, const py::object& base_dir) {
    const ScenarioSource source = callGuarded([&] { return makeScenarioSource(scenario, base_dir); });
    struct Compared {
        std::vector<Run> runs;
        nlohmann::json compare;
    };
    const Compared c = callReleased([&] {
        const Loaded l = load(source.scenario);
        std::vector<Results> results;
        for (const NamedValue<SolverKind>& solver : kSolverNames)
            results.push_back(runScenario(makeSolverScenario(l.scenario, solver.value), solver.value, l.train, l.bridge));
        Compared out;
        out.compare = compareRuns(results, l.bridge, l.scenario.output, l.scenario.file);
        for (Results& r : results) out.runs.push_back(makeRun(std::move(r), l.bridge, l.scenario.output));
        return out;
    });
    py::dict runs;
    for (const Run& r : c.runs) runs[py::str(getSolverName(r.results.solver))] = toPython(r);
    return py::dict(py::arg("compare") = python::toPython(c.compare), py::arg("runs") = runs);
}

py::object sweep(const py::object& scenario, double from_kmh, double to_kmh, double step_kmh, const py::object& solver,
                 int jobs, const py::object& cases_dir, const py::object& base_dir) {
    ScenarioSource source = callGuarded([&] { return makeScenarioSource(scenario, base_dir); });
    source.scenario.solver = callGuarded([&] { return findSolver(source.scenario, solver); });
    const std::string dir = cases_dir.is_none() ? std::string() : callGuarded([&] { return findPath(cases_dir); });
    callGuarded([&] {
        if (jobs < 0 || jobs > cli::kMaxJobs)
            throw InputError("jobs", 0, std::to_string(jobs) + ": expected 0 (every core) to " + std::to_string(cli::kMaxJobs));
    });
    return python::toPython(callReleased([&] {
        const std::vector<double> speeds = cli::planSweepSpeeds(from_kmh, to_kmh, step_kmh);
        if (!dir.empty()) return cli::runSweep(source.scenario, speeds, dir, jobs);
        // Cases kept only for the call: a directory of its own, removed however it ends.
        std::string temporary = (std::filesystem::temp_directory_path() / "trainbridge-sweep-XXXXXX").string();
        if (!mkdtemp(temporary.data()))
            throw OutputError(temporary, std::string("a temporary directory for the sweep's cases: ") + std::strerror(errno));
        struct Remove {
            std::string path;
            ~Remove() {
                std::error_code ec;
                std::filesystem::remove_all(path, ec);
            }
        } remove{temporary};
        return cli::runSweep(source.scenario, speeds, temporary, jobs);
    }));
}

// Records handed to oma and comfort are named so in their errors and outputs.
constexpr const char* kArrayRecords = "the records";

void checkSampleRate(double fs_hz) {
    if (!(fs_hz > 0 && fs_hz <= kMaxSampleRate_hz))
        throw InputError("fs_hz", 0, formatNumber(fs_hz) + ": expected a frequency above 0 up to " +
                                         formatNumber(kMaxSampleRate_hz) + " Hz");
}

py::dict oma(const py::object& records, const std::vector<std::string>& refs, double fs_hz, const py::object& channels,
             std::pair<int, int> orders, int block_rows, int decimate, const py::object& model,
             const py::object& cache_dir) {
    const ArrayRecords rec = callGuarded([&] {
        checkSampleRate(fs_hz);
        return toRecords(records, channels, kArrayRecords);
    });
    const std::string model_path = model.is_none() ? std::string() : callGuarded([&] { return findPath(model); });
    const std::string cache = callGuarded([&] { return findPath(cache_dir); });
    OmaSettings settings;
    settings.refs = refs;
    settings.ssi.min_order = orders.first;
    settings.ssi.max_order = orders.second;
    settings.ssi.block_rows = block_rows;
    settings.decimate = decimate;
    struct Identified {
        nlohmann::json modes, stabilisation;
    };
    const Identified id = callReleased([&] {
        Identification i = identifyModes(rec.channels, rec.data, fs_hz, settings, kArrayRecords);
        ModalBridge bridge;
        if (!model_path.empty()) {
            ModeRequest request;
            request.count = kDefaultModeCount;  // as `oma --model`
            bridge = loadModalBridge(model_path, request, cache);
            matchModel(i, rec.channels, bridge);
        }
        const ModalBridge* matched = model_path.empty() ? nullptr : &bridge;
        return Identified{describeIdentifiedModes(i, rec.channels, kArrayRecords, matched), describeStabilisation(i)};
    });
    return py::dict(py::arg("modes") = python::toPython(id.modes),
                    py::arg("stabilisation") = python::toPython(id.stabilisation));
}

py::object comfort(const py::object& records, double fs_hz, const py::object& channels,
                   const std::string& vertical_weighting) {
    const ArrayRecords rec = callGuarded([&] {
        checkSampleRate(fs_hz);
        return toRecords(records, channels, kArrayRecords);
    });
    const ComfortWeighting vertical = callGuarded([&] {
        const std::optional<ComfortWeighting> w = findNamed(kVerticalWeightingNames, vertical_weighting);
        if (!w)
            throw InputError("vertical_weighting", 0,
                             "'" + vertical_weighting + "': expected " + listNames(kVerticalWeightingNames, "'"));
        return *w;
    });
    return python::toPython(callReleased([&] {
        return summariseRecordsComfort(rec.channels, rec.data, fs_hz, vertical, kArrayRecords).summary;
    }));
}

py::object vehicleModes(const py::object& file) {
    const std::string path = callGuarded([&] { return findPath(file); });
    return python::toPython(callReleased([&] {
        const VehicleSpec spec = readVehicleSpec(path);
        return describeVehicleModes(spec.name, calcHeldVehicleModes(spec));
    }));
}

py::dict bridgeModes(const py::object& model, const py::object& modes, const py::object& fmax_hz) {
    const std::string path = callGuarded([&] { return findPath(model); });
    ModeRequest request;
    callGuarded([&] {
        if (!modes.is_none() && !fmax_hz.is_none()) throw InputError("bridge_modes", 0, "give either modes or fmax_hz, not both");
        if (!modes.is_none()) request.count = findInteger(modes, "modes", 1, kMaxModeCount);
        if (!fmax_hz.is_none()) {
            request.fmax_hz = findNumber(fmax_hz, "fmax_hz");
            if (!(request.fmax_hz > 0 && request.fmax_hz <= kMaxModeFrequency_hz))
                throw InputError("fmax_hz", 0, formatNumber(request.fmax_hz) + ": expected a frequency above 0 up to " +
                                                   formatNumber(kMaxModeFrequency_hz) + " Hz");
        }
        if (request.count == 0 && request.fmax_hz == 0) request.count = kDefaultModeCount;
    });
    const BridgeModesReport report = callReleased([&] { return reportBridgeModes(path, request); });
    py::dict d = python::toPython(report.summary);
    if (report.modal) d["shapes"] = describeShapes(*report.modal);
    return d;
}

}  // namespace
}  // namespace tb::python

PYBIND11_MODULE(trainbridge, m) {
    using namespace tb::python;
    m.doc() = "trainbridge: railway train-bridge dynamic interaction (docs/python.md)";
    m.attr("__version__") = tb::kProgramVersion;
    registerExceptions(m);

    py::class_<ScenarioSource>(m, "Scenario",
                               "A scenario read and checked: which train crosses which bridge how fast "
                               "(docs/scenario.md)")
        .def_property_readonly("file", [](const ScenarioSource& s) { return s.scenario.file; })
        .def_property_readonly("base_dir", [](const ScenarioSource& s) { return s.base_dir; },
                               "What its paths are relative to")
        .def_property_readonly("speed_kmh", [](const ScenarioSource& s) { return tb::msToKmh(s.scenario.run.placement.speed_m_s); })
        .def_property_readonly("solver", [](const ScenarioSource& s) { return tb::getSolverName(s.scenario.solver); })
        .def_property_readonly("train_file", [](const ScenarioSource& s) { return s.scenario.train_file; })
        .def_property_readonly("bridge_file", [](const ScenarioSource& s) { return s.scenario.bridge_file; })
        .def_property_readonly("points", [](const ScenarioSource& s) { return s.scenario.output.points; })
        .def("to_dict", [](const ScenarioSource& s) { return toPython(s.table); },
             "The scenario's keys as a dict, as its file has them")
        .def(
            "updated",
            [](const ScenarioSource& s, const py::dict& changes) {
                return callGuarded([&] { return updateScenarioSource(s, changes); });
            },
            py::arg("changes"),
            "A new scenario: these keys laid over this one's (tables merged key by key), its paths "
            "still relative to base_dir")
        .def("__repr__", [](const ScenarioSource& s) {
            return "<trainbridge.Scenario " + s.scenario.file + ": " +
                   tb::formatNumber(tb::msToKmh(s.scenario.run.placement.speed_m_s)) + " km/h, " +
                   tb::getSolverName(s.scenario.solver) + ">";
        });

    m.def(
        "read_scenario",
        [](const py::object& scenario, const py::object& base_dir) {
            return callGuarded([&] { return makeScenarioSource(scenario, base_dir); });
        },
        py::arg("scenario") = py::none(), py::arg("base_dir") = py::none(),
        "A scenario from a file (a path), a dict (its paths relative to base_dir, by default the "
        "working directory), or the embedded default job (None)");
    m.def("run", &run, py::arg("scenario") = py::none(), py::arg("solver") = py::none(),
          py::arg("base_dir") = py::none(),
          "Simulate the scenario (None: the default job) with its solver or the one named: "
          "{summary (as summary.json), time_s, bridge, vehicles, wheel_rail (columns as the CSV "
          "files name them), modal {q, qddot}}");
    m.def("compare", &compare, py::arg("scenario") = py::none(), py::arg("base_dir") = py::none(),
          "Every solver on the scenario: {compare (as compare.json), runs {solver: as run() returns}}");
    m.def("sweep", &sweep, py::arg("scenario") = py::none(), py::arg("from_kmh") = 250.0, py::arg("to_kmh") = 400.0,
          py::arg("step_kmh") = 5.0, py::arg("solver") = py::none(), py::arg("jobs") = 0, py::arg("cases_dir") = py::none(),
          py::arg("base_dir") = py::none(),
          "The scenario at every speed of the range, as sweep.json holds it (peaks per speed, the "
          "resonance, the critical speeds); cases run on `jobs` threads (0: every core) and are kept in "
          "cases_dir/cases when one is given, so that the same sweep resumes");
    m.def("oma", &oma, py::arg("records"), py::arg("refs"), py::arg("fs_hz"), py::arg("channels") = py::none(),
          py::arg("orders") = std::pair<int, int>{2, 80}, py::arg("block_rows") = 0, py::arg("decimate") = 1,
          py::arg("model") = py::none(), py::arg("cache_dir") = tb::kDefaultCacheDir,
          "Covariance SSI of records (a dict {channel: array}, or a 2-D array samples x channels with "
          "`channels`) at fs_hz, as `oma` runs it: {modes (as modes.json), stabilisation (as "
          "stabilisation.json)}; with a model (a bridge file), each mode's match (MAC)");
    m.def("comfort", &comfort, py::arg("records"), py::arg("fs_hz"), py::arg("channels") = py::none(),
          py::arg("vertical_weighting") = "Wb",
          "The ride-comfort indices of acceleration records (channels named ..._vertical_mps2, "
          "..._lateral_mps2, ..._longitudinal_mps2, or a run's vehicles columns), as comfort.json holds them");
    m.def("vehicle_modes", &vehicleModes, py::arg("file"),
          "The modes of one vehicle (URDF) on a rigid track, as vehicle-modes --json prints them");
    m.def("bridge_modes", &bridgeModes, py::arg("model"), py::arg("modes") = py::none(),
          py::arg("fmax_hz") = py::none(),
          "The modes of a bridge file, as bridge-modes --json prints them (default: the first 300), "
          "with shapes {rail_lines {name: {y_m, x_m, vertical_m, lateral_m}}, outputs {name: "
          "{quantity, unit, row}}} for a bridge a solver can run on");
}
