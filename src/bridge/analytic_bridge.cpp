#include "bridge/analytic_bridge.h"

#include "common/units.h"
#include "io/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tb {

ModalBridge makeSimplySupportedBridge(const SimplySupportedSpans& s) {
    const double L = s.length_m, mu = s.mass_per_length_kg_m;
    const int n = s.modes_per_span * s.spans;
    // Mode k = (order, span), listed by frequency: every span's first, then second, ...
    ModalBridge b;
    b.name = s.spans == 1 ? "simply supported beam" : "chain of simply supported spans";
    b.length_m = L * s.spans;
    b.frequency_hz.resize(n);
    b.damping_ratio = Eigen::VectorXd::Constant(n, s.damping_ratio);
    RailLine line;
    line.name = "centre";
    for (int sp = 0; sp < s.spans; ++sp)
        for (int i = (sp == 0 ? 0 : 1); i < s.nodes_per_span; ++i)
            line.x_m.push_back(sp * L + L * i / (s.nodes_per_span - 1));
    line.vertical_m = Eigen::MatrixXd::Zero(line.x_m.size(), n);
    line.lateral_m = Eigen::MatrixXd::Zero(line.x_m.size(), n);
    const double amplitude = std::sqrt(2 / (mu * L));
    for (int order = 1; order <= s.modes_per_span; ++order)
        for (int sp = 0; sp < s.spans; ++sp) {
            const int k = (order - 1) * s.spans + sp;
            b.frequency_hz[k] =
                std::pow(order * kPi / L, 2) * std::sqrt(s.EI_Nm2 / mu) / kTwoPi;
            b.descriptions.push_back("bending " + std::to_string(order) + " of span " +
                                     std::to_string(sp + 1));
            for (size_t i = 0; i < line.x_m.size(); ++i) {
                const double xi = line.x_m[i] / L - sp;
                if (xi >= 0 && xi <= 1)
                    line.vertical_m(i, k) = amplitude * std::sin(order * kPi * xi);
            }
        }
    b.rail_lines.push_back(line);
    for (int sp = 0; sp < s.spans; ++sp) {
        RecoveryRow r;
        r.name = s.spans == 1 ? "midspan" : "span" + std::to_string(sp + 1) + "_midspan";
        r.quantity = "displacement";
        r.unit = "m";
        r.row = b.calcVerticalShapesAt(0, (sp + 0.5) * L);
        b.outputs.push_back(r);
    }
    return b;
}

ModalBridge readAnalyticBridge(const std::string& path) {
    const TomlReader reader(path);
    const toml::table root = reader.parse();
    const std::string type = reader.require<std::string>(root, "type", "the bridge");
    const bool chain = type == "simply-supported-chain";
    if (!chain && type != "simply-supported-beam")
        reader.fail(root.get("type"), "expected type = \"simply-supported-beam\" or "
                                      "\"simply-supported-chain\"");
    std::vector<std::string> keys{"type", "length_m", "EI_Nm2", "mass_per_length_kg_m",
                                  "damping_ratio", "modes"};
    if (chain) keys.push_back("spans");
    reader.checkKeys(root, keys, "the bridge");
    SimplySupportedSpans s;
    s.length_m = reader.requirePositive(root, "length_m", "the bridge");
    s.EI_Nm2 = reader.requirePositive(root, "EI_Nm2", "the bridge");
    s.mass_per_length_kg_m = reader.requirePositive(root, "mass_per_length_kg_m", "the bridge");
    s.damping_ratio = reader.requirePositive(root, "damping_ratio", "the bridge", true);
    if (s.damping_ratio >= 1) reader.fail(root.get("damping_ratio"), "damping_ratio must be below 1");
    s.modes_per_span = reader.requireInteger(root, "modes", "the bridge", 1, 10000);
    if (chain) {
        s.spans = reader.requireInteger(root, "spans", "the bridge", 1, 1000);
    }
    ModalBridge b = makeSimplySupportedBridge(s);
    b.name = path;
    checkModalRanges(b, path);  // EI and the mass give the frequencies: 1e308 N m2 is no beam
    return b;
}

}  // namespace tb
