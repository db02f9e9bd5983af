#include "campaign/campaign.h"

#include "io/toml_reader.h"
#include "scenario/default_scenario.h"

#include <cmath>
#include <filesystem>

namespace tb {
namespace {

constexpr const char* kEn1991Rule = "en1991-2";

class CampaignReader : public TomlReader {
public:
    using TomlReader::TomlReader;
    Campaign read();

private:
    std::string findPath(const toml::table& t, const char* key, const std::string& where) const {
        const std::filesystem::path p = dir_ / require<std::string>(t, key, where);
        std::error_code ec;  // a name too long, a directory it cannot search
        if (!std::filesystem::is_regular_file(p, ec))
            fail(t.get(key), where + "." + key + ": no file " + p.lexically_normal().string() +
                                 (ec ? " (" + ec.message() + ")" : ""));
        return p.lexically_normal().string();
    }
    const toml::array* findArrayOfTables(const toml::table& root, const char* key) const {
        const toml::node* n = root.get(key);
        if (!n || !n->is_array_of_tables() || n->as_array()->empty())
            fail(n ? n : &root, std::string("expected one or more [[") + key + "]] tables");
        return n->as_array();
    }
    const toml::table& requireTable(const toml::table& root, const char* key) const {
        const toml::node* n = root.get(key);
        if (!n || !n->is_table()) fail(n ? n : &root, std::string("expected a table [") + key + "]");
        return *n->as_table();
    }

    void readRunSettings(const toml::table& root, Campaign& c) const;
    void readBridges(const toml::table& root, Campaign& c) const;
    void readTrains(const toml::table& root, Campaign& c) const;
    void readSpeeds(const toml::table& root, Campaign& c) const;

    std::filesystem::path dir_ = std::filesystem::path(getPath()).parent_path();
};

void CampaignReader::readRunSettings(const toml::table& root, Campaign& c) const {
    c.base = root.get("scenario") ? readScenario(findPath(root, "scenario", "the campaign")) : readDefaultScenario();
    // The base's own irregularity is made per train, as in a sweep; its
    // bridge and train are the campaign's.
    if (const toml::node* d = root.get("damping")) {
        if (root.get("damping_ratio")) fail(d, "give either damping or damping_ratio, not both");
        if (d->value<std::string>() != std::optional<std::string>(kEn1991Rule))
            fail(d, std::string("damping: expected \"") + kEn1991Rule +
                        "\" (EN 1991-2 Table 6.6 with eq. 6.13), or a ratio as damping_ratio = 0.02");
    } else if (root.get("damping_ratio")) {
        const double z = requirePositive(root, "damping_ratio", "the campaign", true);
        if (z >= 1) fail(root.get("damping_ratio"), "damping_ratio must be below 1");
        c.en1991_damping = false;
        c.base.damping_ratio = {z};
    }
    if (const toml::node* m = root.get("modes")) {
        if (root.get("fmax_hz")) fail(m, "give either modes or fmax_hz, not both");
        if (m->is_string()) {
            if (m->value<std::string>() != std::optional<std::string>(kEn1991Rule))
                fail(m, std::string("modes: expected \"") + kEn1991Rule +
                            "\" (up to max(30 Hz, 1.5 n0, n3)), a count, or fmax_hz");
        } else {
            c.en1991_modes = false;
            c.base.modes = ModeRequest{};
            c.base.modes.count = requireInteger(root, "modes", "the campaign", 1, kMaxModeCount);
        }
    } else if (root.get("fmax_hz")) {
        c.en1991_modes = false;
        c.base.modes = ModeRequest{};
        c.base.modes.fmax_hz = requireInRange(root, "fmax_hz", "the campaign", 0, kMaxModeFrequency_hz);
    }
    if (root.get("limits")) {
        const toml::table& l = requireTable(root, "limits");
        checkKeys(l, {"deck_acceleration_mps2", "deflection_m"}, "[limits]");
        if (l.get("deck_acceleration_mps2"))
            c.deck_acceleration_limit_mps2 = requirePositive(l, "deck_acceleration_mps2", "[limits]");
        if (l.get("deflection_m")) c.deflection_limit_m = requirePositive(l, "deflection_m", "[limits]");
    }
}

void CampaignReader::readBridges(const toml::table& root, Campaign& c) const {
    const toml::array* bridges = findArrayOfTables(root, "bridges");
    for (const toml::node& n : *bridges) {
        const toml::table& t = *n.as_table();
        const std::string where = "bridges[" + std::to_string(c.bridges.size() + 1) + "]";
        checkKeys(t, {"file", "name", "type", "span_m", "track", "points", "strains", "studs"}, where);
        CampaignBridge b;
        b.line = static_cast<int>(t.source().begin.line);
        b.file = findPath(t, "file", where);
        b.name = get<std::string>(t, "name", std::filesystem::path(b.file).stem().string(), where);
        for (const CampaignBridge& other : c.bridges)
            if (other.name == b.name)
                fail(&t, where + ": a second bridge named '" + b.name + "' (give each a name)");
        b.type = getNamed(t, "type", BridgeType::SteelComposite, kBridgeTypeNames,
                          where + ".type: expected one of " + listNames(kBridgeTypeNames, "\"", ", "));
        if (c.en1991_damping) {
            if (!t.get("type"))
                fail(&t, where + " needs the key 'type' (a row of EN 1991-2 Table 6.6: " +
                             listNames(kBridgeTypeNames, "\"", ", ") + ") for its damping");
            b.span_m = requirePositive(t, "span_m", where);
        } else if (t.get("span_m")) {
            b.span_m = requirePositive(t, "span_m", where);
        }
        b.track = getNamed(t, "track", TrackType::Ballasted, kTrackTypeNames,
                           where + ".track: expected one of " + listNames(kTrackTypeNames, "\"", ", "));
        b.output = c.base.output;
        b.output.points = getNames(t, "points", c.base.output.points, where);
        if (b.output.points.empty())
            fail(t.get("points") ? t.get("points") : &t, where + ".points: name at least one output point");
        b.output.strains = getNames(t, "strains", {}, where);
        b.output.studs = getNames(t, "studs", {}, where);
        b.output.spectrum_point.clear();
        for (const char* key : {"points", "strains", "studs"}) {
            const toml::node* k = t.get(key);
            b.key_lines[std::string("output.") + key] = k ? static_cast<int>(k->source().begin.line) : b.line;
        }
        b.key_lines["modes"] = b.key_lines["fmax_hz"] = b.key_lines["track"] = b.line;
        c.bridges.push_back(std::move(b));
    }
}

void CampaignReader::readTrains(const toml::table& root, Campaign& c) const {
    const toml::array* trains = findArrayOfTables(root, "trains");
    int k = 0;
    for (const toml::node& n : *trains) {
        const toml::table& t = *n.as_table();
        const std::string where = "trains[" + std::to_string(++k) + "]";
        checkKeys(t, {"hslm", "file", "name", "solver"}, where);
        const int line = static_cast<int>(t.source().begin.line);
        const toml::node* hslm = t.get("hslm");
        if (hslm && t.get("file")) fail(hslm, where + ": give either hslm or file, not both");
        if (!hslm && !t.get("file")) fail(&t, where + " needs hslm = \"all\" (or [\"A1\", ...]) or file = \"...\"");
        const bool solver_given = t.get("solver") != nullptr;
        const SolverKind solver = getNamed(t, "solver", SolverKind::MovingLoad, kSolverNames,
                                            where + ".solver: expected one of " + listNames(kSolverNames, "\"", ", "));
        if (!hslm) {
            CampaignTrain train;
            train.file = findPath(t, "file", where);
            train.name = get<std::string>(t, "name", "", where);  // empty: the train file's own
            train.solver = solver_given ? solver : c.base.solver;
            train.line = line;
            c.trains.push_back(train);
            continue;
        }
        if (t.get("name")) fail(t.get("name"), where + ": the HSLM trains carry their own names");
        std::vector<int> numbers;
        if (hslm->value<std::string>() == std::optional<std::string>("all")) {
            for (int i = 1; i <= 10; ++i) numbers.push_back(i);
        } else {
            const toml::array* a = hslm->as_array();
            if (!a || a->empty()) fail(hslm, where + ".hslm: expected \"all\" or a list such as [\"A1\", \"A5\"]");
            for (const toml::node& e : *a) {
                const std::optional<std::string> s = e.value<std::string>();
                int i = 0;
                for (int j = 1; j <= 10; ++j)
                    if (s == "A" + std::to_string(j)) i = j;
                if (!i) fail(&e, where + ".hslm: no HSLM train '" + s.value_or("?") + "': EN 1991-2 has A1 to A10");
                numbers.push_back(i);
            }
        }
        for (int i : numbers) {
            CampaignTrain train;
            train.file = findHslmTrainFile(i);
            train.name = "HSLM-A" + std::to_string(i);
            train.solver = solver;
            train.line = line;
            c.trains.push_back(train);
        }
    }
}

void CampaignReader::readSpeeds(const toml::table& root, Campaign& c) const {
    const toml::table& s = requireTable(root, "speeds");
    checkKeys(s, {"from_kmh", "to_kmh", "step_kmh"}, "[speeds]");
    const double from = requirePositive(s, "from_kmh", "[speeds]");
    const double to = requirePositive(s, "to_kmh", "[speeds]");
    const double step = requirePositive(s, "step_kmh", "[speeds]");
    if (to > kMaxSpeed_kmh)
        fail(s.get("to_kmh"), "[speeds] to_kmh: expected at most " + std::to_string(static_cast<int>(kMaxSpeed_kmh)));
    if (to < from) fail(s.get("to_kmh"), "[speeds] to_kmh = " + std::to_string(to) + " is below from_kmh = " +
                                             std::to_string(from) + ": an empty range");
    const double count = countSpeeds(from, to, step);
    if (count > kMaxSpeeds)
        fail(s.get("step_kmh"), "[speeds]: " + std::to_string(static_cast<long>(count)) + " speeds; at most " +
                                    std::to_string(kMaxSpeeds));
    c.speeds_kmh = makeSpeeds(from, to, step);
}

Campaign CampaignReader::read() {
    const toml::table root = parse();
    checkKeys(root, {"name", "scenario", "damping", "damping_ratio", "modes", "fmax_hz", "limits", "bridges",
                     "trains", "speeds"},
              "the campaign");
    Campaign c;
    c.file = getPath();
    c.name = require<std::string>(root, "name", "the campaign");
    readRunSettings(root, c);
    readBridges(root, c);
    readTrains(root, c);
    readSpeeds(root, c);
    return c;
}

}  // namespace

double countSpeeds(double from_kmh, double to_kmh, double step_kmh) {
    return std::floor((to_kmh - from_kmh) / step_kmh + 1e-9) + 1;
}

std::vector<double> makeSpeeds(double from_kmh, double to_kmh, double step_kmh) {
    std::vector<double> v;
    for (int k = 0; k < static_cast<int>(countSpeeds(from_kmh, to_kmh, step_kmh)); ++k)
        v.push_back(from_kmh + k * step_kmh);
    return v;
}

std::string findHslmTrainFile(int number) {
    return std::string(kShippedVehiclesDir) + "/hslm_a" + std::to_string(number) + ".toml";
}

Campaign readCampaign(const std::string& path) { return CampaignReader(path).read(); }

Campaign makeSweepCampaign(const Scenario& s, const std::vector<double>& speeds_kmh) {
    Campaign c;
    c.file = s.file;
    c.name = "sweep";
    c.base = s;
    c.en1991_damping = c.en1991_modes = false;
    CampaignBridge b;
    b.file = s.bridge_file;
    b.name = std::filesystem::path(s.bridge_file).stem().string();
    b.output = s.output;
    b.key_lines = s.key_lines;
    c.bridges.push_back(b);
    CampaignTrain t;
    t.file = s.train_file;
    t.solver = s.solver;
    t.line = s.findLine("train");
    c.trains.push_back(t);
    c.speeds_kmh = speeds_kmh;
    return c;
}

}  // namespace tb
