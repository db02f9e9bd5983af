#include "scenario/scenario_bridge.h"

#include "bridge/bridge_loader.h"
#include "io/input_error.h"

namespace tb {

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
    // Each list takes the outputs of its own quantity: a displacement row read as a strain is nonsense.
    struct List {
        const char* key;
        const std::vector<std::string>* names;
        const char* quantity;
    };
    for (const List& l : {List{"points", &s.output.points, "displacement"}, List{"strains", &s.output.strains, "strain"},
                          List{"studs", &s.output.studs, "force"}})
        for (const std::string& name : *l.names) {
            const RecoveryRow* row = b.lookupOutput(name);
            if (!row)
                fail(std::string("output.") + l.key, std::string("[output] ") + l.key + ": the bridge " +
                                                          s.bridge_file + " has no output '" + name + "'");
            if (row->quantity != l.quantity)
                fail(std::string("output.") + l.key, std::string("[output] ") + l.key + ": '" + name + "' of " +
                                                          s.bridge_file + " is a " + row->quantity + ", not a " +
                                                          l.quantity);
        }
    return b;
}

}  // namespace tb
