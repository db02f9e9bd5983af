#include "solvers/scenario.h"

#include "bridge/bridge_loader.h"
#include "io/toml_reader.h"
#include "solvers/default_scenario.h"
#include "solvers/run_solver.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace tb {
namespace {

std::vector<std::string> getStrings(const TomlReader& r, const toml::table& t, const char* key,
                                    std::vector<std::string> fallback, const std::string& where) {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a) r.fail(n, where + "." + key + ": expected an array of names");
    std::vector<std::string> out;
    for (const toml::node& e : *a) {
        if (!e.is_string()) r.fail(&e, where + "." + key + ": expected names (strings)");
        out.push_back(*e.value<std::string>());
    }
    return out;
}

Scenario parseScenario(const TomlReader& r, const toml::table& root, const std::filesystem::path& dir) {
    r.checkKeys(root, {"train", "bridge", "speed_kmh", "modes", "fmax_hz", "damping_ratio",
                       "track", "approach_m", "free_vibration_s", "cache_dir", "contact",
                       "solver", "staggered", "moving_load", "output"},
                "the scenario");
    Scenario s;
    s.file = r.getPath();
    auto note = [&](const toml::table& t, const std::string& prefix) {
        for (const auto& [key, node] : t)
            s.key_lines[prefix + std::string(key.str())] = static_cast<int>(node.source().begin.line);
    };
    note(root, "");
    for (const char* table : {"contact", "solver", "staggered", "moving_load", "output"})
        if (const toml::table* t = root[table].as_table()) note(*t, std::string(table) + ".");
    auto path = [&](const char* key) {
        return (dir / r.require<std::string>(root, key, "the scenario")).lexically_normal().string();
    };
    s.train_file = path("train");
    s.bridge_file = path("bridge");
    s.cache_dir = r.get<std::string>(root, "cache_dir", "out/cache", "the scenario");
    const double speed_kmh = r.requirePositive(root, "speed_kmh", "the scenario");
    if (root.get("modes") && root.get("fmax_hz"))
        r.fail(root.get("fmax_hz"), "give either modes or fmax_hz, not both");
    if (root.get("modes")) {
        const int64_t m = r.require<int64_t>(root, "modes", "the scenario");
        if (m < 1) r.fail(root.get("modes"), "modes must be at least 1");
        s.modes.count = static_cast<int>(m);
    } else if (root.get("fmax_hz")) {
        s.modes.fmax_hz = r.requirePositive(root, "fmax_hz", "the scenario");
    } else {
        r.fail(&root, "the scenario needs modes (a count) or fmax_hz");
    }
    if (const toml::node* d = root.get("damping_ratio")) {
        s.damping_ratio = d->is_array() ? r.getNumbers(root, "damping_ratio", -1, "the scenario")
                                        : std::vector<double>{r.requirePositive(root, "damping_ratio", "the scenario", true)};
        for (double z : s.damping_ratio)
            if (!(z >= 0 && z < 1)) r.fail(d, "damping_ratio: every ratio must be >= 0 and below 1");
        if (s.damping_ratio.empty()) r.fail(d, "damping_ratio: an empty list");
        if (d->is_array() && s.modes.count > 0 && static_cast<int>(s.damping_ratio.size()) != s.modes.count)
            r.fail(d, "damping_ratio: " + std::to_string(s.damping_ratio.size()) + " ratios for modes = " +
                          std::to_string(s.modes.count));
    }
    TrainPlacement& p = s.run.placement;
    p.speed_m_s = speed_kmh / 3.6;
    const int64_t track = r.get<int64_t>(root, "track", 1, "the scenario");
    if (track < 1) r.fail(root.get("track"), "track must be 1 or more");
    p.track = static_cast<int>(track);
    p.front_x0_m = -r.get<double>(root, "approach_m", 10.0, "the scenario");
    if (p.front_x0_m > 0) r.fail(root.get("approach_m"), "approach_m must be >= 0 (the train starts before the bridge)");
    s.run.free_vibration_s = r.get<double>(root, "free_vibration_s", 2.0, "the scenario");
    if (s.run.free_vibration_s < 0) r.fail(root.get("free_vibration_s"), "free_vibration_s must be >= 0");

    if (const toml::table* c = root["contact"].as_table()) {
        r.checkKeys(*c, {"law", "stiffness_N_m", "lateral_stiffness_N_m", "wheel_radius_m"}, "[contact]");
        ContactSettings& k = s.run.contact;
        k.law = r.get<std::string>(*c, "law", k.law, "[contact]");
        if (k.law != "hertz" && k.law != "linear" && k.law != "rigid")
            r.fail(c->get("law"), "[contact] law: expected \"hertz\", \"linear\" or \"rigid\"");
        if (k.law == "linear") k.stiffness_N_m = r.requirePositive(*c, "stiffness_N_m", "[contact]");
        else if (c->get("stiffness_N_m"))
            r.fail(c->get("stiffness_N_m"), "[contact] stiffness_N_m is for law = \"linear\"; hertz computes it");
        if (k.law == "rigid")
            for (const char* key : {"lateral_stiffness_N_m", "wheel_radius_m"})
                if (c->get(key))
                    r.fail(c->get(key), std::string("[contact] ") + key +
                                            " is for the contact springs; law = \"rigid\" has none");
        if (c->get("lateral_stiffness_N_m"))
            k.lateral_stiffness_N_m = r.requirePositive(*c, "lateral_stiffness_N_m", "[contact]", true);
        if (c->get("wheel_radius_m")) k.wheel_radius_m = r.requirePositive(*c, "wheel_radius_m", "[contact]");
    } else if (root.get("contact")) {
        r.fail(root.get("contact"), "contact: expected a table [contact]");
    }

    auto checkSolverName = [&](const toml::node* n) {
        for (const std::string& name : getSolverNames())
            if (s.solver == name) return;
        r.fail(n, "solver: expected \"monolithic\", \"staggered\" or \"moving-load\", not \"" + s.solver + "\"");
    };
    auto checkStep = [&](const toml::table& t, const char* key, const std::string& where, double step) {
        if (step > 0.1) r.fail(t.get(key), where + " " + key + ": a step above 0.1 s cannot resolve the bridge's modes");
    };
    if (const toml::node* n = root.get("solver"); n && n->is_string()) {
        s.solver = *n->value<std::string>();  // solver = "staggered": the name alone
        checkSolverName(n);
    } else if (const toml::table* t = root["solver"].as_table()) {
        r.checkKeys(*t, {"name", "integrator", "accuracy", "max_step_s", "fixed_step_s"}, "[solver]");
        s.solver = r.get<std::string>(*t, "name", "monolithic", "[solver]");
        checkSolverName(t->get("name"));
        IntegratorSettings& i = s.run.integrator;
        i.method = r.get<std::string>(*t, "integrator", i.method, "[solver]");
        if (i.method != "rk-merson" && i.method != "rk3" && i.method != "rk-feldberg" && i.method != "verlet")
            r.fail(t->get("integrator"), "[solver] integrator: expected rk-merson, rk3, rk-feldberg or verlet");
        if (t->get("accuracy")) {
            i.accuracy = r.requirePositive(*t, "accuracy", "[solver]");
            if (i.accuracy >= 1) r.fail(t->get("accuracy"), "[solver] accuracy must be below 1 (a relative error)");
        }
        if (t->get("max_step_s")) i.max_step_s = r.requirePositive(*t, "max_step_s", "[solver]");
        if (t->get("fixed_step_s")) i.fixed_step_s = r.requirePositive(*t, "fixed_step_s", "[solver]", true);
        checkStep(*t, "max_step_s", "[solver]", i.max_step_s);
        checkStep(*t, "fixed_step_s", "[solver]", i.fixed_step_s);
    } else if (root.get("solver")) {
        r.fail(root.get("solver"), "solver: expected a name (\"staggered\") or a table [solver]");
    }
    if (const toml::table* t = root["staggered"].as_table()) {
        r.checkKeys(*t, {"step_s", "tolerance", "max_iterations"}, "[staggered]");
        StaggeredSettings& g = s.run.staggered;
        if (t->get("step_s")) g.step_s = r.requirePositive(*t, "step_s", "[staggered]");
        checkStep(*t, "step_s", "[staggered]", g.step_s);
        if (t->get("tolerance")) {
            g.tolerance = r.requirePositive(*t, "tolerance", "[staggered]");
            if (g.tolerance >= 1) r.fail(t->get("tolerance"), "[staggered] tolerance must be below 1 (a relative change)");
        }
        const int64_t it = r.get<int64_t>(*t, "max_iterations", g.max_iterations, "[staggered]");
        if (it < 1 || it > 10000) r.fail(t->get("max_iterations"), "[staggered] max_iterations: expected 1 to 10000");
        g.max_iterations = static_cast<int>(it);
    } else if (root.get("staggered")) {
        r.fail(root.get("staggered"), "staggered: expected a table [staggered]");
    }
    if (const toml::table* t = root["moving_load"].as_table()) {
        r.checkKeys(*t, {"step_s"}, "[moving_load]");
        s.run.moving_load.step_s = r.requirePositive(*t, "step_s", "[moving_load]");
        checkStep(*t, "step_s", "[moving_load]", s.run.moving_load.step_s);
    } else if (root.get("moving_load")) {
        r.fail(root.get("moving_load"), "moving_load: expected a table [moving_load]");
    }
    OutputSettings& o = s.output;
    if (const toml::table* t = root["output"].as_table()) {
        r.checkKeys(*t, {"rate_hz", "lowpass_hz", "points", "strains", "studs", "spectrum_point"}, "[output]");
        if (t->get("rate_hz")) s.run.output_rate_hz = r.requirePositive(*t, "rate_hz", "[output]");
        o.lowpass_hz = r.get<double>(*t, "lowpass_hz", o.lowpass_hz, "[output]");
        if (o.lowpass_hz <= 0) r.fail(t->get("lowpass_hz"), "[output] lowpass_hz must be > 0");
        o.points = getStrings(r, *t, "points", o.points, "[output]");
        o.strains = getStrings(r, *t, "strains", o.strains, "[output]");
        o.studs = getStrings(r, *t, "studs", o.studs, "[output]");
        if (o.points.empty()) r.fail(t->get("points"), "[output] points: name at least one sensor");
        o.spectrum_point = r.get<std::string>(*t, "spectrum_point", "", "[output]");
        if (!o.spectrum_point.empty() &&
            std::find(o.points.begin(), o.points.end(), o.spectrum_point) == o.points.end())
            r.fail(t->get("spectrum_point"), "[output] spectrum_point: '" + o.spectrum_point +
                                                 "' is not one of [output] points");
    } else if (root.get("output")) {
        r.fail(root.get("output"), "output: expected a table [output]");
    }
    if (2 * o.lowpass_hz > s.run.output_rate_hz)
        r.fail(root.get("output"), "[output] lowpass_hz must be below half of [output] rate_hz");
    // Fixed steps must land on the output samples.
    auto checkDivides = [&](const char* table, double step) {
        if (step <= 0) return;
        try {
            calcStepsPerSample(step, s.run.output_rate_hz, step);
        } catch (const std::invalid_argument& e) {
            r.fail(root[table]["step_s"].node() ? root[table]["step_s"].node() : &root,
                   std::string("[") + table + "] step_s: " + e.what());
        }
    };
    checkDivides("staggered", s.run.staggered.step_s);
    checkDivides("moving_load", s.run.moving_load.step_s);

    return s;
}

}  // namespace

Scenario readScenario(const std::string& path) {
    const TomlReader reader(path);
    const toml::table root = reader.parse();
    return parseScenario(reader, root, std::filesystem::path(path).parent_path());
}

Scenario readDefaultScenario() {
    const TomlReader reader(kDefaultScenarioPath);
    toml::table root;
    try {
        root = toml::parse(std::string_view(kDefaultScenarioText), std::string_view(kDefaultScenarioPath));
    } catch (const toml::parse_error& e) {
        throw InputError(kDefaultScenarioPath, static_cast<int>(e.source().begin.line), e.description().data());
    }
    Scenario s = parseScenario(reader, root, std::filesystem::path(kDefaultScenarioPath).parent_path());
    s.file = "(embedded default, " + std::string(kDefaultScenarioPath) + ")";
    return s;
}

Scenario readScenarioOrDefault(const std::string& path) {
    return path.empty() ? readDefaultScenario() : readScenario(path);
}

ModalBridge loadScenarioBridge(const Scenario& s) {
    ModalBridge b = loadModalBridge(s.bridge_file, s.modes, s.cache_dir);
    auto fail = [&](const std::string& key, const std::string& what) -> void {
        throw InputError(s.file, s.findLine(key), what);
    };
    // Files that carry their own modes must carry enough.
    int n = b.getModeCount();
    if (s.modes.count > 0) {
        if (s.modes.count > n)
            fail("modes", "modes = " + std::to_string(s.modes.count) + ", but the bridge " +
                              s.bridge_file + " has " + std::to_string(n));
        n = s.modes.count;
    } else {
        n = 0;
        while (n < b.getModeCount() && b.frequency_hz[n] <= s.modes.fmax_hz) ++n;
        if (n == 0) fail("fmax_hz", "fmax_hz: the bridge has no mode below it");
    }
    b = keepModes(std::move(b), n);
    if (s.damping_ratio.size() == 1) {
        b.damping_ratio.setConstant(s.damping_ratio[0]);
    } else if (!s.damping_ratio.empty()) {
        if (static_cast<int>(s.damping_ratio.size()) != n)
            fail("damping_ratio", "damping_ratio: " + std::to_string(s.damping_ratio.size()) +
                                      " ratios for " + std::to_string(n) + " modes");
        b.damping_ratio = Eigen::Map<const Eigen::VectorXd>(s.damping_ratio.data(), n);
    }

    const int track = s.run.placement.track;
    if (b.findTrackRails(track).first < 0)
        fail("track", "track = " + std::to_string(track) + ": the bridge " + s.bridge_file +
                          " has no rail lines track" + std::to_string(track) + "_left/_right");
    for (const auto& [key, names] : {std::pair{"points", &s.output.points},
                                     std::pair{"strains", &s.output.strains},
                                     std::pair{"studs", &s.output.studs}})
        for (const std::string& name : *names)
            if (!b.lookupOutput(name))
                fail(std::string("output.") + key, std::string("[output] ") + key + ": the bridge " +
                                                        s.bridge_file + " has no output '" + name + "'");
    return b;
}

}  // namespace tb
