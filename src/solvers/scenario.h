// A scenario: which train crosses which bridge how fast, with which solver
// settings, and what to write. Read from TOML (keys and units in
// docs/scenario.md); paths are relative to the scenario file. Without a
// file, the embedded default: the ETR500Y at 288 km/h over the Sesia
// viaduct, 300 modes.
#pragma once

#include "bridge/modal_bridge.h"
#include "bridge/modal_solver.h"
#include "solvers/run_settings.h"

#include <map>
#include <string>
#include <vector>

namespace tb {

struct OutputSettings {
    double lowpass_hz = 30;                 // EN 1990 A2: deck accelerations up to 30 Hz
    // Displacement and acceleration rows, strain gauges, stud forces.
    std::vector<std::string> points = {"2B08Z", "2C06Z", "2C12Z"};
    std::vector<std::string> strains = {"2S16"};
    std::vector<std::string> studs = {"stud_2_quarter"};
    // Where `compare` takes the spectral difference of the filtered
    // accelerations (the study's Fig. 23: 2C12Z); one of `points`. Empty: the last.
    std::string spectrum_point;
    const std::string& findSpectrumPoint() const { return spectrum_point.empty() ? points.back() : spectrum_point; }
};

struct Scenario {
    std::string file;             // where it was read from ("(default)" when embedded)
    std::string train_file, bridge_file, cache_dir;
    ModeRequest modes;
    // One ratio for all modes, or one per mode; empty: the bridge's own.
    std::vector<double> damping_ratio;
    std::string solver = "monolithic";
    RunSettings run;
    OutputSettings output;
    // Line of each key given ("modes", "output.points", ...), for errors found
    // once the bridge is loaded; 0 when absent.
    std::map<std::string, int> key_lines;
    int findLine(const std::string& key) const {
        const auto it = key_lines.find(key);
        return it == key_lines.end() ? 0 : it->second;
    }
};

Scenario readScenario(const std::string& path);
Scenario readDefaultScenario();
// The file, or the embedded default when the path is empty (what every command takes).
Scenario readScenarioOrDefault(const std::string& path);

// The bridge as the scenario asks for it: its modes (the first N, or up to
// fmax) with the scenario's damping, checked to have the track's rail lines
// and every output named. InputError names the scenario's key and line.
ModalBridge loadScenarioBridge(const Scenario& s);

}  // namespace tb
