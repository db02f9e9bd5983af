#include "output/sweep_outputs.h"

#include "common/units.h"
#include "io/atomic_file.h"
#include "vehicle/floor_points.h"

#include <iomanip>

namespace tb {
namespace {

// The floor centre's indices a sweep reports for the worst vehicle at each
// speed (summary.json's names: axis, then the channel's field).
struct SweepComfortField {
    const char *axis, *field;
    std::string getName() const { return std::string(field) + "_" + axis; }
};
constexpr SweepComfortField kSweepComfortFields[] = {{"vertical", "weighted_rms_mps2"},
                                                     {"lateral", "weighted_rms_mps2"},
                                                     {"vertical", "sperling_wz"},
                                                     {"lateral", "sperling_wz"}};

}  // namespace

nlohmann::json summariseSweep(const std::vector<nlohmann::json>& summaries, const std::string& point,
                              const ModalBridge& bridge, double regular_spacing_m,
                              const std::vector<CriticalSpeed>& critical) {
    nlohmann::json j;
    j["solver"] = summaries.front()["solver"];
    j["speeds_kmh"] = nlohmann::json::array();
    j["wall_time_s"] = 0.0;
    for (const char* group : {"points", "strains", "studs"}) j[group] = nlohmann::json::object();
    const bool vehicles = !summaries.front()["vehicles"].empty();
    for (const nlohmann::json& s : summaries) {
        j["speeds_kmh"].push_back(s["speed_kmh"]);
        j["wall_time_s"] = j["wall_time_s"].get<double>() + s["wall_time_s"].get<double>();
        for (const char* group : {"points", "strains", "studs"})
            for (const auto& [name, fields] : s[group].items())
                for (const auto& [field, value] : fields.items()) j[group][name][field].push_back(value);
        if (vehicles) {
            double peak = 0;
            for (const nlohmann::json& v : s["vehicles"])
                peak = std::max(peak, v["max_abs_carbody_vertical_acceleration_mps2"].get<double>());
            j["max_abs_carbody_vertical_acceleration_mps2"].push_back(peak);
            // The worst vehicle (summary.json comfort.worst_vehicle) and its floor centre's indices.
            const nlohmann::json& worst = s["comfort"]["worst_vehicle"];
            const nlohmann::json& comfort = s["vehicles"][worst["index"].get<int>() - 1]["comfort"];
            nlohmann::json& out = j["comfort"];
            out["worst_vehicle"].push_back(worst["index"]);
            out["peak_floor_vertical_acceleration_mps2"].push_back(worst["peak_floor_vertical_acceleration_mps2"]);
            out["en1990_comfort_level"].push_back(worst["en1990_comfort_level"]);
            const nlohmann::json& centre =
                comfort["floor_points"]["v" + std::to_string(worst["index"].get<int>()) + "_" + kFloorCentreName];
            for (const SweepComfortField& f : kSweepComfortFields) out[f.getName()].push_back(centre[f.axis][f.field]);
        }
    }
    // Fig. 21: the peak displacement at a mid-span sensor against the speed.
    const nlohmann::json& disp = j["points"][point]["max_abs_displacement_m"];
    size_t best = 0;
    for (size_t k = 1; k < disp.size(); ++k)
        if (disp[k].get<double>() > disp[best].get<double>()) best = k;
    j["resonance"] = {{"point", point},
                      {"speed_kmh", j["speeds_kmh"][best]},
                      {"max_abs_displacement_m", disp[best]},
                      {"at_range_end", best == 0 || best + 1 == disp.size()}};
    j["regular_spacing_m"] = regular_spacing_m;
    j["critical_speeds"] = nlohmann::json::array();
    for (const CriticalSpeed& c : critical)
        j["critical_speeds"].push_back({{"mode", c.mode + 1},
                                        {"description", bridge.descriptions.empty() ? "" : bridge.descriptions[c.mode]},
                                        {"frequency_hz", c.frequency_hz},
                                        {"i", c.i},
                                        {"speed_kmh", msToKmh(c.speed_m_s)}});
    return j;
}

void writeSweepOutputs(const nlohmann::json& sweep, const std::string& dir) {
    makeOutputDirectory(dir);
    std::vector<std::string> columns;
    std::vector<const nlohmann::json*> values;
    for (const char* group : {"points", "strains", "studs"})
        for (const auto& [name, fields] : sweep[group].items())
            for (const auto& [field, series] : fields.items()) {
                columns.push_back(name + "_" + field);
                values.push_back(&series);
            }
    if (sweep.contains("max_abs_carbody_vertical_acceleration_mps2")) {
        columns.push_back("max_abs_carbody_vertical_acceleration_mps2");
        values.push_back(&sweep["max_abs_carbody_vertical_acceleration_mps2"]);
        columns.push_back("worst_vehicle_index");
        values.push_back(&sweep["comfort"]["worst_vehicle"]);
        columns.push_back("worst_vehicle_peak_floor_vertical_acceleration_mps2");
        values.push_back(&sweep["comfort"]["peak_floor_vertical_acceleration_mps2"]);
        for (const SweepComfortField& f : kSweepComfortFields) {
            columns.push_back("worst_vehicle_floor_centre_" + f.getName());
            values.push_back(&sweep["comfort"][f.getName()]);
        }
    }
    writeFileAtomically(dir + "/sweep.csv", "the speed sweep", [&](std::ostream& f) {
        f << "speed_kmh";
        for (const std::string& c : columns) f << "," << c;
        f << "\n" << std::setprecision(9);
        for (size_t k = 0; k < sweep["speeds_kmh"].size(); ++k) {
            f << sweep["speeds_kmh"][k].get<double>();
            for (const nlohmann::json* v : values) f << "," << (*v)[k].get<double>();
            f << "\n";
        }
    });
    writeJsonAtomically(dir + "/sweep.json", "the speed sweep", sweep, 2);
}

}  // namespace tb
