#include "scenario/scenario.h"

#include "bridge/bridge_loader.h"
#include "common/units.h"
#include "io/input_file.h"
#include "io/toml_reader.h"
#include "scenario/default_scenario.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace tb {
namespace {

// One table's reader: the file, the root and the scenario being filled.
struct ScenarioParser {
    const TomlReader& r;
    const toml::table& root;
    Scenario& s;

    void checkStep(const toml::table& t, const char* key, const std::string& where, double step) const {
        if (step > 0.1) r.fail(t.get(key), where + " " + key + ": a step above 0.1 s cannot resolve the bridge's modes");
    }
    // `table`, if given, must be a table: its pointer, or null when absent.
    const toml::table* findTable(const char* table) const {
        const toml::node* n = root.get(table);
        if (n && !n->is_table()) r.fail(n, std::string(table) + ": expected a table [" + table + "]");
        return n ? n->as_table() : nullptr;
    }

    void noteKeyLines() const {
        auto note = [&](const toml::table& t, const std::string& prefix) {
            for (const auto& [key, node] : t)
                s.key_lines[prefix + std::string(key.str())] = static_cast<int>(node.source().begin.line);
        };
        note(root, "");
        for (const char* table : {"contact", "solver", "staggered", "moving_load", "irregularity", "output"})
            if (const toml::table* t = root[table].as_table()) note(*t, std::string(table) + ".");
    }

    void readFilesAndModes(const std::filesystem::path& dir) const {
        auto path = [&](const char* key) {
            return (dir / r.require<std::string>(root, key, "the scenario")).lexically_normal().string();
        };
        s.train_file = path("train");
        s.bridge_file = path("bridge");
        s.cache_dir = r.get<std::string>(root, "cache_dir", kDefaultCacheDir, "the scenario");
        if (root.get("modes") && root.get("fmax_hz"))
            r.fail(root.get("fmax_hz"), "give either modes or fmax_hz, not both");
        if (root.get("modes")) {
            s.modes.count = r.requireInteger(root, "modes", "the scenario", 1, kMaxModeCount);
        } else if (root.get("fmax_hz")) {
            s.modes.fmax_hz = r.requireInRange(root, "fmax_hz", "the scenario", 0, kMaxModeFrequency_hz);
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
    }

    void readPlacement() const {
        TrainPlacement& p = s.run.placement;
        const double speed_kmh = r.requirePositive(root, "speed_kmh", "the scenario");
        if (speed_kmh > kMaxSpeed_kmh)
            r.fail(root.get("speed_kmh"), "speed_kmh: expected at most " + std::to_string(static_cast<int>(kMaxSpeed_kmh)));
        p.speed_m_s = kmhToMs(speed_kmh);
        p.track = r.getInteger(root, "track", 1, "the scenario", 1, 1000);
        p.front_x0_m = -r.get<double>(root, "approach_m", 10.0, "the scenario");
        if (p.front_x0_m > 0) r.fail(root.get("approach_m"), "approach_m must be >= 0 (the train starts before the bridge)");
        s.run.free_vibration_s = r.get<double>(root, "free_vibration_s", 2.0, "the scenario");
        if (s.run.free_vibration_s < 0) r.fail(root.get("free_vibration_s"), "free_vibration_s must be >= 0");
    }

    void readContact() const {
        const toml::table* c = findTable("contact");
        if (!c) return;
        r.checkKeys(*c, {"law", "stiffness_N_m", "lateral_stiffness_N_m", "wheel_radius_m"}, "[contact]");
        ContactSettings& k = s.run.contact;
        k.law = r.getNamed(*c, "law", k.law, kContactLawNames, "[contact] law: expected " + listNames(kContactLawNames));
        if (k.law == ContactLaw::Linear) k.stiffness_N_m = r.requirePositive(*c, "stiffness_N_m", "[contact]");
        else if (c->get("stiffness_N_m"))
            r.fail(c->get("stiffness_N_m"), "[contact] stiffness_N_m is for law = \"linear\"; hertz computes it");
        if (k.law == ContactLaw::Rigid)
            for (const char* key : {"lateral_stiffness_N_m", "wheel_radius_m"})
                if (c->get(key))
                    r.fail(c->get(key), std::string("[contact] ") + key +
                                            " is for the contact springs; law = \"rigid\" has none");
        if (c->get("lateral_stiffness_N_m"))
            k.lateral_stiffness_N_m = r.requirePositive(*c, "lateral_stiffness_N_m", "[contact]", true);
        if (c->get("wheel_radius_m")) k.wheel_radius_m = r.requirePositive(*c, "wheel_radius_m", "[contact]");
    }

    // solver = "staggered" (the name alone), or a table [solver] with the
    // monolithic solver's integrator.
    void readSolver() const {
        auto solverMessage = [](const toml::node* n) {
            const std::optional<std::string> name = n ? n->value<std::string>() : std::nullopt;
            return "solver: expected " + listNames(kSolverNames) + ", not \"" + name.value_or("") + "\"";
        };
        const toml::node* n = root.get("solver");
        if (n && n->is_string()) {
            s.solver = r.getNamed(root, "solver", s.solver, kSolverNames, solverMessage(n));
            return;
        }
        if (n && !n->is_table()) r.fail(n, "solver: expected a name (\"staggered\") or a table [solver]");
        const toml::table* t = n ? n->as_table() : nullptr;
        if (!t) return;
        r.checkKeys(*t, {"name", "integrator", "accuracy", "max_step_s", "fixed_step_s", "quasi_static_above_hz"},
                    "[solver]");
        s.solver = r.getNamed(*t, "name", s.solver, kSolverNames, solverMessage(t->get("name")));
        IntegratorSettings& i = s.run.integrator;
        i.method = r.getNamed(*t, "integrator", i.method, kIntegratorNames,
                            "[solver] integrator: expected " + listNames(kIntegratorNames, ""));
        if (t->get("accuracy")) {
            i.accuracy = r.requirePositive(*t, "accuracy", "[solver]");
            if (!(i.accuracy >= 1e-12 && i.accuracy < 1))
                r.fail(t->get("accuracy"), "[solver] accuracy: expected a relative error from 1e-12 up to 1");
        }
        if (t->get("max_step_s")) i.max_step_s = r.requirePositive(*t, "max_step_s", "[solver]");
        if (t->get("fixed_step_s")) i.fixed_step_s = r.requirePositive(*t, "fixed_step_s", "[solver]", true);
        checkStep(*t, "max_step_s", "[solver]", i.max_step_s);
        checkStep(*t, "fixed_step_s", "[solver]", i.fixed_step_s);
        if (t->get("quasi_static_above_hz"))
            i.quasi_static_above_hz = r.requirePositive(*t, "quasi_static_above_hz", "[solver]");
    }

    void readStaggered() const {
        const toml::table* t = findTable("staggered");
        if (!t) return;
        r.checkKeys(*t, {"step_s", "tolerance", "max_iterations"}, "[staggered]");
        StaggeredSettings& g = s.run.staggered;
        if (t->get("step_s")) g.step_s = r.requirePositive(*t, "step_s", "[staggered]");
        checkStep(*t, "step_s", "[staggered]", g.step_s);
        if (t->get("tolerance")) {
            g.tolerance = r.requirePositive(*t, "tolerance", "[staggered]");
            if (g.tolerance >= 1) r.fail(t->get("tolerance"), "[staggered] tolerance must be below 1 (a relative change)");
        }
        g.max_iterations = r.getInteger(*t, "max_iterations", g.max_iterations, "[staggered]", 1, 10000);
    }

    void readMovingLoad() const {
        const toml::table* t = findTable("moving_load");
        if (!t) return;
        r.checkKeys(*t, {"step_s"}, "[moving_load]");
        s.run.moving_load.step_s = r.requirePositive(*t, "step_s", "[moving_load]");
        checkStep(*t, "step_s", "[moving_load]", s.run.moving_load.step_s);
    }

    // [irregularity]: spectrum (a random profile) or profile (a measured CSV).
    void readIrregularity(const std::filesystem::path& dir) const {
        const toml::table* t = findTable("irregularity");
        if (!t) return;
        r.checkKeys(*t, {"spectrum", "band_m", "seed", "profile", "fade_in_m"}, "[irregularity]");
        IrregularitySettings& g = s.irregularity;
        const bool random = t->get("spectrum"), measured = t->get("profile");
        if (random == measured)
            r.fail(root.get("irregularity"), std::string("[irregularity]: give either spectrum (a random profile) or "
                                                         "profile (a measured CSV file), ") + (random ? "not both" : "one of them"));
        if (random) {
            g.spectrum = r.getNamed(*t, "spectrum", TrackSpectrum::GermanLow, kTrackSpectrumNames,
                                  "[irregularity] spectrum: expected " + listNames(kTrackSpectrumNames));
            if (t->get("band_m")) {
                const std::vector<double> band = r.getNumbers(*t, "band_m", 2, "[irregularity]");
                if (!(band[0] > 0 && band[1] > band[0]))
                    r.fail(t->get("band_m"), "[irregularity] band_m: expected [shortest, longest] wavelengths "
                                             "in m, 0 < shortest < longest");
                g.min_wavelength_m = band[0];
                g.max_wavelength_m = band[1];
            }
            const int64_t seed = r.get<int64_t>(*t, "seed", 1, "[irregularity]");
            if (seed < 0) r.fail(t->get("seed"), "[irregularity] seed must be >= 0");
            g.seed = static_cast<std::uint64_t>(seed);
        } else {
            for (const char* key : {"band_m", "seed"})
                if (t->get(key))
                    r.fail(t->get(key), std::string("[irregularity] ") + key + " is for a random profile (spectrum)");
            g.profile_file = (dir / r.require<std::string>(*t, "profile", "[irregularity]")).lexically_normal().string();
        }
        if (t->get("fade_in_m")) g.fade_in_m = r.requirePositive(*t, "fade_in_m", "[irregularity]");
        if (!root.get("approach_m"))
            s.run.placement.front_x0_m = -calcDefaultApproach_m(g, s.run.placement.speed_m_s);
        else if (-s.run.placement.front_x0_m < g.getFadeIn_m())
            r.fail(root.get("approach_m"), "approach_m: the irregularity fades in over the approach's first " +
                                               std::to_string(g.getFadeIn_m()) + " m ([irregularity] fade_in_m); "
                                               "give a longer approach or a shorter fade-in");
    }

    void readOutput() const {
        OutputSettings& o = s.output;
        if (const toml::table* t = findTable("output")) {
            r.checkKeys(*t, {"rate_hz", "lowpass_hz", "points", "strains", "studs", "spectrum_point", "vertical_weighting"},
                        "[output]");
            o.vertical_weighting = r.getNamed(*t, "vertical_weighting", o.vertical_weighting, kVerticalWeightingNames,
                                            "[output] vertical_weighting: expected " + listNames(kVerticalWeightingNames));
            if (t->get("rate_hz")) s.run.output_rate_hz = r.requirePositive(*t, "rate_hz", "[output]");
            o.lowpass_hz = r.get<double>(*t, "lowpass_hz", o.lowpass_hz, "[output]");
            if (o.lowpass_hz <= 0) r.fail(t->get("lowpass_hz"), "[output] lowpass_hz must be > 0");
            o.points = r.getNames(*t, "points", o.points, "[output]");
            o.strains = r.getNames(*t, "strains", o.strains, "[output]");
            o.studs = r.getNames(*t, "studs", o.studs, "[output]");
            if (o.points.empty()) r.fail(t->get("points"), "[output] points: name at least one sensor");
            o.spectrum_point = r.get<std::string>(*t, "spectrum_point", "", "[output]");
            if (!o.spectrum_point.empty() &&
                std::find(o.points.begin(), o.points.end(), o.spectrum_point) == o.points.end())
                r.fail(t->get("spectrum_point"), "[output] spectrum_point: '" + o.spectrum_point +
                                                     "' is not one of [output] points");
        }
        if (2 * o.lowpass_hz > s.run.output_rate_hz)
            r.fail(root.get("output"), "[output] lowpass_hz must be below half of [output] rate_hz");
    }

    // Fixed steps must land on the output samples.
    void checkStepsDivideTheOutputInterval() const {
        auto checkDivides = [&](const char* table, double step) {
            if (step <= 0) return;
            try {
                calcStepsPerSample(step, s.run.output_rate_hz, step);
            } catch (const UnusableSettings& e) {
                r.fail(root[table]["step_s"].node() ? root[table]["step_s"].node() : &root,
                       std::string("[") + table + "] step_s: " + e.what());
            }
        };
        checkDivides("staggered", s.run.staggered.step_s);
        checkDivides("moving_load", s.run.moving_load.step_s);
    }
};

Scenario parseScenario(const TomlReader& r, const toml::table& root, const std::filesystem::path& dir) {
    r.checkKeys(root, {"train", "bridge", "speed_kmh", "modes", "fmax_hz", "damping_ratio",
                       "track", "approach_m", "free_vibration_s", "cache_dir", "contact",
                       "solver", "staggered", "moving_load", "irregularity", "output"},
                "the scenario");
    Scenario s;
    s.file = r.getPath();
    const ScenarioParser p{r, root, s};
    p.noteKeyLines();
    p.readFilesAndModes(dir);
    p.readPlacement();
    p.readContact();
    p.readSolver();
    p.readStaggered();
    p.readMovingLoad();
    p.readIrregularity(dir);
    p.readOutput();
    p.checkStepsDivideTheOutputInterval();
    return s;
}

}  // namespace

Scenario readScenario(const std::string& path) {
    const TomlReader reader(path);
    const toml::table root = reader.parse();
    Scenario s = parseScenario(reader, root, std::filesystem::path(path).parent_path());
    s.text = readInputText(path, "the scenario");
    return s;
}

Scenario parseScenarioTable(const toml::table& root, const std::string& source, const std::string& dir) {
    Scenario s = parseScenario(TomlReader(source), root, dir);
    std::ostringstream text;
    text << toml::toml_formatter(root);
    s.text = text.str();
    return s;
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
    s.text = kDefaultScenarioText;
    return s;
}

Scenario readScenarioOrDefault(const std::string& path) {
    return path.empty() ? readDefaultScenario() : readScenario(path);
}

}  // namespace tb
