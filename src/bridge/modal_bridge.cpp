#include "bridge/modal_bridge.h"

#include "bridge/modal_solver.h"
#include "common/format_number.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/input_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace tb {
namespace {

constexpr const char* kFormat = "trainbridge-modal";
constexpr int kVersion = 1;

nlohmann::json toJson(const Eigen::MatrixXd& A) {  // one array per row
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < A.rows(); ++i) {
        std::vector<double> r(A.cols());
        for (int k = 0; k < A.cols(); ++k) r[k] = A(i, k);
        rows.push_back(r);
    }
    return rows;
}

class ModalFileReader {
public:
    explicit ModalFileReader(std::string path) : path_(std::move(path)) {}
    ModalBridge read(const std::string& text);

private:
    ModalBridge readDocument(const nlohmann::json& j);
    [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, 0, what); }
    const nlohmann::json& require(const nlohmann::json& j, const char* key,
                                  const std::string& where) const {
        if (!j.is_object() || !j.contains(key)) fail(where + " needs '" + key + "'");
        return j[key];
    }
    double number(const nlohmann::json& j, const std::string& where) const {
        if (!j.is_number()) fail(where + ": expected a number");
        return j.get<double>();
    }
    Eigen::MatrixXd matrix(const nlohmann::json& j, int rows, int cols,
                           const std::string& where) const {
        if (!j.is_array() || static_cast<int>(j.size()) != rows)
            fail(where + ": expected " + std::to_string(rows) + " rows");
        Eigen::MatrixXd A(rows, cols);
        for (int i = 0; i < rows; ++i) {
            if (!j[i].is_array() || static_cast<int>(j[i].size()) != cols)
                fail(where + "[" + std::to_string(i) + "]: expected " + std::to_string(cols) +
                     " values, one per mode");
            for (int k = 0; k < cols; ++k) A(i, k) = number(j[i][k], where);
        }
        return A;
    }
    std::string path_;
};

ModalBridge ModalFileReader::read(const std::string& text) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);  // the whole file: nothing may follow the document
    } catch (const nlohmann::json::exception& e) {
        fail(std::string("not valid JSON: ") + e.what());
    }
    // A value of the wrong type where a name or a list is read.
    try {
        return readDocument(j);
    } catch (const nlohmann::json::exception& e) {
        fail(std::string("unexpected value: ") + e.what());
    }
}

ModalBridge ModalFileReader::readDocument(const nlohmann::json& j) {
    if (require(j, "format", "the modal file") != kFormat)
        fail(std::string("not a modal file: 'format' must be \"") + kFormat + "\"");
    if (require(j, "version", "the modal file") != kVersion)
        fail("modal file version " + require(j, "version", "").dump() + ", this build reads " +
             std::to_string(kVersion));
    ModalBridge b;
    b.name = require(j, "name", "the modal file").get<std::string>();
    b.length_m = number(require(j, "length_m", "the modal file"), "length_m");
    const nlohmann::json& modes = require(j, "modes", "the modal file");
    if (!modes.is_array() || modes.empty()) fail("'modes' must be a non-empty array");
    const int n = modes.size();
    b.frequency_hz.resize(n);
    b.damping_ratio.resize(n);
    for (int i = 0; i < n; ++i) {
        const std::string where = "modes[" + std::to_string(i) + "]";
        b.frequency_hz[i] = number(require(modes[i], "frequency_hz", where), where);
        b.damping_ratio[i] = number(require(modes[i], "damping_ratio", where), where);
        if (!(b.frequency_hz[i] > 0) || b.damping_ratio[i] < 0 || b.damping_ratio[i] >= 1)
            fail(where + ": frequency must be positive and damping ratio in [0, 1)");
        b.descriptions.push_back(modes[i].value("description", ""));
    }
    for (const nlohmann::json& l : require(j, "rail_lines", "the modal file")) {
        RailLine r;
        r.name = require(l, "name", "rail line").get<std::string>();
        const std::string where = "rail line '" + r.name + "'";
        r.y_m = number(require(l, "y_m", where), where + ".y_m");
        for (const nlohmann::json& x : require(l, "x_m", where)) r.x_m.push_back(number(x, where));
        if (r.x_m.size() < 2 || !std::is_sorted(r.x_m.begin(), r.x_m.end()))
            fail(where + ": x_m must hold two or more ascending positions");
        r.vertical_m = matrix(require(l, "vertical_m", where), r.x_m.size(), n, where + ".vertical_m");
        r.lateral_m = matrix(require(l, "lateral_m", where), r.x_m.size(), n, where + ".lateral_m");
        b.rail_lines.push_back(r);
    }
    for (const nlohmann::json& o : require(j, "outputs", "the modal file")) {
        RecoveryRow r;
        r.name = require(o, "name", "output").get<std::string>();
        r.quantity = require(o, "quantity", "output " + r.name).get<std::string>();
        r.unit = require(o, "unit", "output " + r.name).get<std::string>();
        r.row = matrix(nlohmann::json::array({require(o, "row", "output " + r.name)}), 1, n,
                       "output " + r.name);
        b.outputs.push_back(r);
    }
    checkModalRanges(b, path_);
    return b;
}

}  // namespace

RailSegment findRailSegment(const RailLine& r, double x) {
    if (x <= r.x_m.front() || x >= r.x_m.back()) return {};
    const int k = std::upper_bound(r.x_m.begin(), r.x_m.end(), x) - r.x_m.begin();
    const double d1 = x - r.x_m[k - 1], d2 = r.x_m[k] - x;
    return {true, k - 1, d2 / (d1 + d2), d1 / (d1 + d2)};
}

namespace {

Eigen::RowVectorXd interpolateRailLine(const RailLine& r, const Eigen::MatrixXd& shapes, double x) {
    const RailSegment s = findRailSegment(r, x);
    if (!s.on_line) return Eigen::RowVectorXd::Zero(shapes.cols());
    return s.alpha1 * shapes.row(s.node) + s.alpha2 * shapes.row(s.node + 1);
}

}  // namespace

const RailLine& ModalBridge::getRailLine(int line) const {
    if (line < 0 || line >= static_cast<int>(rail_lines.size()))
        throw std::out_of_range("ModalBridge '" + name + "': rail line " + std::to_string(line) + " of " +
                                std::to_string(rail_lines.size()));
    return rail_lines[line];
}

Eigen::RowVectorXd ModalBridge::calcVerticalShapesAt(int line, double x) const {
    return interpolateRailLine(getRailLine(line), getRailLine(line).vertical_m, x);
}

Eigen::RowVectorXd ModalBridge::calcLateralShapesAt(int line, double x) const {
    return interpolateRailLine(getRailLine(line), getRailLine(line).lateral_m, x);
}

int ModalBridge::findRailLine(const std::string& line) const {
    for (size_t i = 0; i < rail_lines.size(); ++i)
        if (rail_lines[i].name == line) return i;
    return -1;
}

std::pair<int, int> ModalBridge::findTrackRails(int track) const {
    const std::string t = "track" + std::to_string(track);
    const int left = findRailLine(t + "_left"), right = findRailLine(t + "_right");
    if (left >= 0 && right >= 0) return {left, right};
    if (rail_lines.size() == 1 && track == 1) return {0, 0};
    return {-1, -1};
}

const RecoveryRow* ModalBridge::lookupOutput(const std::string& output) const {
    for (const RecoveryRow& r : outputs)
        if (r.name == output) return &r;
    return nullptr;
}

const RecoveryRow& ModalBridge::findOutput(const std::string& output) const {
    if (const RecoveryRow* r = lookupOutput(output)) return *r;
    throw InputError(name, 0, "no output named '" + output + "' in the bridge");
}

void checkModalRanges(const ModalBridge& b, const std::string& source) {
    for (int i = 0; i < b.getModeCount(); ++i)
        if (!(b.frequency_hz[i] > 0 && b.frequency_hz[i] <= kMaxModeFrequency_hz) || !(b.damping_ratio[i] >= 0 && b.damping_ratio[i] < 1))
            throw InputError(source, 0, "mode " + std::to_string(i + 1) + ": expected a frequency above 0 up to " +
                                            formatNumber(kMaxModeFrequency_hz / 1e3) +
                                            " kHz and a damping ratio from 0 up to 1");
    auto checkValues = [&](const Eigen::MatrixXd& A, const std::string& what) {
        if (!(A.array().abs() <= 1e10).all())
            throw InputError(source, 0, what + ": a value that is not a finite number of at most 1e10");
    };
    for (const RailLine& r : b.rail_lines) {
        checkValues(r.vertical_m, "rail line " + r.name + " (vertical)");
        checkValues(r.lateral_m, "rail line " + r.name + " (lateral)");
    }
    for (const RecoveryRow& o : b.outputs) checkValues(o.row, "output " + o.name);
}

ModalBridge keepModes(ModalBridge b, int n) {
    if (n < 1 || n > b.getModeCount())
        throw std::invalid_argument("keepModes: " + std::to_string(n) + " modes of '" + b.name + "', which has " +
                                    std::to_string(b.getModeCount()));
    std::vector<int> first(n);
    std::iota(first.begin(), first.end(), 0);
    return selectModes(b, first);
}

ModalBridge selectModes(const ModalBridge& b, const std::vector<int>& modes) {
    for (int k : modes)
        if (k < 0 || k >= b.getModeCount())
            throw std::invalid_argument("selectModes: mode " + std::to_string(k + 1) + " of '" + b.name +
                                        "', which has " + std::to_string(b.getModeCount()));
    const Eigen::Map<const Eigen::VectorXi> index(modes.data(), modes.size());
    ModalBridge s = b;  // every field; the per-mode ones cut below
    s.frequency_hz = b.frequency_hz(index);
    s.damping_ratio = b.damping_ratio(index);
    s.descriptions.clear();
    for (int k : modes)
        if (k < static_cast<int>(b.descriptions.size())) s.descriptions.push_back(b.descriptions[k]);
    for (size_t l = 0; l < b.rail_lines.size(); ++l) {
        s.rail_lines[l].vertical_m = b.rail_lines[l].vertical_m(Eigen::all, index);
        s.rail_lines[l].lateral_m = b.rail_lines[l].lateral_m(Eigen::all, index);
    }
    for (size_t r = 0; r < b.outputs.size(); ++r) s.outputs[r].row = b.outputs[r].row(index);
    return s;
}

namespace {

nlohmann::json toModalJson(const ModalBridge& b) {
    nlohmann::json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["units"] = {{"x_m", "m"}, {"frequency_hz", "Hz"},
                  {"shapes", "m per unit modal coordinate; shapes are mass-normalised (kg^-1/2)"}};
    j["name"] = b.name;
    j["length_m"] = b.length_m;
    for (int i = 0; i < b.getModeCount(); ++i)
        j["modes"].push_back({{"frequency_hz", b.frequency_hz[i]},
                              {"damping_ratio", b.damping_ratio[i]},
                              {"description", i < static_cast<int>(b.descriptions.size())
                                                  ? b.descriptions[i] : ""}});
    j["rail_lines"] = nlohmann::json::array();
    for (const RailLine& r : b.rail_lines)
        j["rail_lines"].push_back({{"name", r.name}, {"y_m", r.y_m}, {"x_m", r.x_m},
                                   {"vertical_m", toJson(r.vertical_m)},
                                   {"lateral_m", toJson(r.lateral_m)}});
    j["outputs"] = nlohmann::json::array();
    for (const RecoveryRow& r : b.outputs)
        j["outputs"].push_back({{"name", r.name}, {"quantity", r.quantity}, {"unit", r.unit},
                                {"row", std::vector<double>(r.row.data(), r.row.data() + r.row.size())}});
    return j;
}

}  // namespace

std::string formatModalText(const ModalBridge& b) { return toModalJson(b).dump() + "\n"; }

void writeModalFile(const ModalBridge& b, const std::string& path) {
    writeJsonAtomically(path, "the modal file", toModalJson(b), -1);
}

ModalBridge readModalFile(const std::string& path) {
    return ModalFileReader(path).read(readInputText(path, "the modal file"));
}

ModalBridge parseModalText(const std::string& text, const std::string& source) {
    return ModalFileReader(source).read(text);
}

}  // namespace tb
