#include "bridge/modal_table.h"

#include "io/atomic_file.h"
#include "io/csv_line.h"
#include "io/input_error.h"
#include "io/input_file.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace tb {
namespace {

struct Node {
    double x_m;
    Eigen::RowVectorXd z, y;
};

}  // namespace

ModalBridge readModalTable(const std::string& path) {
    std::istringstream in(readInputText(path, "the modal table"));
    ModalBridge b;
    b.name = path;
    int modes = -1, line_no = 0;
    struct Line {
        double y_m;
        std::map<double, Node> nodes;
    };
    std::map<std::string, Line> lines;
    std::vector<std::string> order;
    auto fail = [&](const std::string& what) { throw InputError(path, line_no, what); };
    auto numbers = [&](const std::vector<std::string>& c, size_t first, bool per_mode = true) {
        if (per_mode && modes >= 0 && c.size() - first != static_cast<size_t>(modes))
            fail("expected " + std::to_string(modes) + " values, one per mode, got " +
                 std::to_string(c.size() - first));
        Eigen::RowVectorXd v(c.size() - first);
        for (size_t i = first; i < c.size(); ++i) {
            if (!parseCsvNumber(c[i], &v[i - first]) || !std::isfinite(v[i - first]))
                fail("cell " + std::to_string(i + 1) + " '" + c[i] + "': expected a number");
        }
        return v;
    };
    for (std::string text; std::getline(in, text);) {
        ++line_no;
        const std::vector<std::string> c = splitCsvLine(text);
        if (c.empty() || c[0].empty() || c[0][0] == '#') continue;
        if (c[0] == "frequency_hz") {
            if (modes >= 0) fail("frequency_hz given twice");
            const Eigen::RowVectorXd f = numbers(c, 1);
            if (f.size() == 0 || (f.array() <= 0).any()) fail("frequencies must be positive");
            b.frequency_hz = f.transpose();
            modes = f.size();
        } else if (modes < 0) {
            fail("the first row must be frequency_hz,f1,...,fN");
        } else if (c[0] == "damping_ratio") {
            const Eigen::RowVectorXd z = numbers(c, 1);
            if ((z.array() < 0).any() || (z.array() >= 1).any())
                fail("damping ratios must lie in [0, 1)");
            b.damping_ratio = z.transpose();
        } else if (c[0] == "rail") {
            if (c.size() < 6) fail("rail rows: rail,NAME,y_m,x_m,z|y,values...");
            const Eigen::RowVectorXd yx = numbers({"", c[2], c[3]}, 1, false);
            if (c[4] != "z" && c[4] != "y") fail("direction '" + c[4] + "': expected z or y");
            if (!lines.count(c[1])) {
                lines[c[1]].y_m = yx[0];
                order.push_back(c[1]);
            } else if (lines[c[1]].y_m != yx[0]) {
                fail("rail line '" + c[1] + "' given at two lateral positions");
            }
            Node& node = lines[c[1]].nodes[yx[1]];
            node.x_m = yx[1];
            Eigen::RowVectorXd& target = c[4] == "z" ? node.z : node.y;
            if (target.size()) fail("rail " + c[1] + " at x = " + c[3] + " given twice");
            target = numbers(c, 5);
        } else if (c[0] == "output") {
            if (c.size() < 5) fail("output rows: output,NAME,QUANTITY,UNIT,values...");
            b.outputs.push_back({c[1], c[2], c[3], numbers(c, 4)});
        } else {
            fail("unknown row '" + c[0] + "': expected frequency_hz, damping_ratio, rail or output");
        }
    }
    if (modes < 0) fail("no frequency_hz row");
    if (b.damping_ratio.size() == 0) fail("no damping_ratio row");
    for (const std::string& name : order) {
        const Line& l = lines[name];
        RailLine r;
        r.name = name;
        r.y_m = l.y_m;
        if (l.nodes.size() < 2) throw InputError(path, 0, "rail line '" + name + "' needs two or more nodes");
        r.vertical_m = Eigen::MatrixXd::Zero(l.nodes.size(), modes);
        r.lateral_m = Eigen::MatrixXd::Zero(l.nodes.size(), modes);
        for (const auto& [x, node] : l.nodes) {
            if (node.z.size()) r.vertical_m.row(r.x_m.size()) = node.z;
            if (node.y.size()) r.lateral_m.row(r.x_m.size()) = node.y;
            r.x_m.push_back(x);
        }
        b.length_m = std::max(b.length_m, r.x_m.back());
        b.rail_lines.push_back(r);
    }
    b.descriptions.assign(modes, "");
    checkModalRanges(b, path);
    return b;
}

void writeModalTable(const ModalBridge& b, const std::string& path) {
    writeFileAtomically(path, "the modal table", [&](std::ostream& out) {
        out.precision(17);
        auto row = [&](const auto& v) {
            for (int i = 0; i < v.size(); ++i) out << "," << v[i];
            out << "\n";
        };
        out << "# trainbridge modal table: " << b.name << "\nfrequency_hz";
        row(b.frequency_hz);
        out << "damping_ratio";
        row(b.damping_ratio);
        for (const RailLine& r : b.rail_lines)
            for (size_t i = 0; i < r.x_m.size(); ++i)
                for (const auto& [dir, shapes] :
                     {std::pair{"z", &r.vertical_m}, std::pair{"y", &r.lateral_m}}) {
                    out << "rail," << r.name << "," << r.y_m << "," << r.x_m[i] << "," << dir;
                    row(shapes->row(i));
                }
        for (const RecoveryRow& o : b.outputs) {
            out << "output," << o.name << "," << o.quantity << "," << o.unit;
            row(o.row);
        }
    });
}

}  // namespace tb
