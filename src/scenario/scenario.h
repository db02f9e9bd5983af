// A scenario: which train crosses which bridge how fast, with which solver
// settings, and what to write. Read from TOML (keys and units in
// docs/scenario.md); paths are relative to the scenario file. Without a
// file, the embedded default: the ETR500Y at 288 km/h over the Sesia
// viaduct, 300 modes.
#pragma once

#include "bridge/modal_solver.h"
#include "output/output_settings.h"
#include "scenario/scenario_track.h"
#include "solvers/run_settings.h"
#include "solvers/solver_kind.h"

#include <toml++/toml.h>

#include <map>
#include <string>
#include <vector>

namespace tb {

struct Scenario {
    std::string file;             // where it was read from ("(embedded default, PATH)" when embedded)
    std::string text;             // the file as read: what a campaign's stored cases are keyed on
    std::string train_file, bridge_file, cache_dir;
    ModeRequest modes;
    // One ratio for all modes, or one per mode; empty: the bridge's own.
    std::vector<double> damping_ratio;
    SolverKind solver = SolverKind::Monolithic;
    RunSettings run;  // its irregularity is made from `irregularity` once the train and bridge are known
    IrregularitySettings irregularity;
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
// A scenario built as a table elsewhere (the Python module's dicts): errors
// name `source` and the key, paths are relative to `dir`; its text is the
// table written as TOML.
Scenario parseScenarioTable(const toml::table& root, const std::string& source, const std::string& dir);
Scenario readDefaultScenario();
// The file, or the embedded default when the path is empty (what every command takes).
Scenario readScenarioOrDefault(const std::string& path);

}  // namespace tb
