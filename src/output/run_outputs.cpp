#include "output/run_outputs.h"

#include "io/atomic_file.h"
#include "signal/lowpass.h"

#include <filesystem>
#include <iomanip>

namespace tb {
namespace {

struct Series {
    std::string column;  // header, with its unit
    Eigen::VectorXd values;
};

std::vector<Series> calcBridgeSeries(const Results& r, const ModalBridge& b, const OutputSettings& o,
                                     double rate_hz) {
    std::vector<Series> out;
    for (const std::string& p : o.points) {
        const RecoveryRow& row = b.findOutput(p);
        const Eigen::VectorXd a = r.qddot * row.row.transpose();
        out.push_back({p + "_displacement_m", r.q * row.row.transpose()});
        out.push_back({p + "_acceleration_mps2", a});
        out.push_back({p + "_acceleration_filtered_mps2", calcLowPass(a, rate_hz, o.lowpass_hz)});
    }
    for (const std::string& p : o.strains)
        out.push_back({p + "_strain", r.q * b.findOutput(p).row.transpose()});
    for (const std::string& p : o.studs)
        out.push_back({p + "_force_N", r.q * b.findOutput(p).row.transpose()});
    return out;
}

std::string getWheelName(const Results& r, int w) {
    // Two wheels per wheelset, left then right, wheelsets in order along each vehicle.
    int first = w;
    while (first > 0 && r.wheel_vehicle[first - 1] == r.wheel_vehicle[w]) --first;
    const int k = w - first;
    return "v" + std::to_string(r.wheel_vehicle[w] + 1) + "_ws" + std::to_string(k / 2 + 1) +
           (k % 2 == 0 ? "_left" : "_right");
}

void writeCsv(const std::string& path, const std::string& what, const Eigen::VectorXd& t,
              const std::vector<Series>& series) {
    writeFileAtomically(path, what, [&](std::ostream& f) {
        f << "time_s";
        for (const Series& s : series) f << "," << s.column;
        f << "\n" << std::setprecision(9);
        for (int k = 0; k < t.size(); ++k) {
            f << t[k];
            for (const Series& s : series) f << "," << s.values[k];
            f << "\n";
        }
    });
}

}  // namespace

nlohmann::json calcSummary(const Results& r, const ModalBridge& b, const OutputSettings& o,
                           double rate_hz) {
    nlohmann::json j;
    j["solver"] = r.solver;
    j["speed_kmh"] = r.speed_m_s * 3.6;
    j["modes"] = b.getModeCount();
    j["simulated_time_s"] = r.time_s.size() ? r.time_s[r.time_s.size() - 1] : 0.0;
    j["wall_time_s"] = r.wall_time_s;
    const std::vector<Series> s = calcBridgeSeries(r, b, o, rate_hz);
    auto peak = [](const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; };
    size_t k = 0;
    j["points"] = nlohmann::json::object();
    for (const std::string& p : o.points) {
        j["points"][p] = {{"max_abs_displacement_m", peak(s[k].values)},
                          {"max_abs_acceleration_mps2", peak(s[k + 1].values)},
                          {"max_abs_acceleration_filtered_mps2", peak(s[k + 2].values)}};
        k += 3;
    }
    j["strains"] = nlohmann::json::object();
    for (const std::string& p : o.strains) {
        const Eigen::VectorXd& v = s[k++].values;
        j["strains"][p] = {{"max_abs_strain", peak(v)}, {"max_strain", v.maxCoeff()},
                           {"min_strain", v.minCoeff()}};
    }
    j["studs"] = nlohmann::json::object();
    for (const std::string& p : o.studs) {
        const Eigen::VectorXd& v = s[k++].values;
        j["studs"][p] = {{"max_abs_force_N", peak(v)}};
    }
    j["vehicles"] = nlohmann::json::array();
    for (int v = 0; v < static_cast<int>(r.vehicle_type.size()); ++v) {
        double ratio = 1e300;
        for (int w = 0; w < static_cast<int>(r.wheel_vehicle.size()); ++w)
            if (r.wheel_vehicle[w] == v)
                ratio = std::min(ratio, r.wheel_normal_N.col(w).minCoeff() / r.wheel_static_N[w]);
        j["vehicles"].push_back(
            {{"index", v + 1}, {"type", r.vehicle_type[v]},
             {"max_abs_carbody_vertical_acceleration_mps2", peak(r.carbody_vertical_mps2.col(v))},
             {"max_abs_carbody_lateral_acceleration_mps2", peak(r.carbody_lateral_mps2.col(v))},
             {"min_wheel_load_ratio", ratio}});
    }
    j["lost_contact_samples"] = r.lost_contact_samples;
    j["integrator"] = {{"steps", r.steps}, {"realizations", r.realizations}};
    return j;
}

void writeRunOutputs(const Results& r, const ModalBridge& b, const Scenario& sc,
                     const std::string& dir) {
    std::filesystem::create_directories(dir);
    const double rate = sc.run.output_rate_hz;
    const nlohmann::json summary = calcSummary(r, b, sc.output, rate);
    writeCsv(dir + "/bridge.csv", "bridge time histories", r.time_s,
             calcBridgeSeries(r, b, sc.output, rate));
    std::vector<Series> vehicles;
    for (int v = 0; v < static_cast<int>(r.vehicle_type.size()); ++v) {
        const std::string name = "v" + std::to_string(v + 1) + "_carbody_";
        vehicles.push_back({name + "vertical_acceleration_mps2", r.carbody_vertical_mps2.col(v)});
        vehicles.push_back({name + "lateral_acceleration_mps2", r.carbody_lateral_mps2.col(v)});
    }
    writeCsv(dir + "/vehicles.csv", "car-body accelerations", r.time_s, vehicles);
    std::vector<Series> wheels;
    for (int w = 0; w < static_cast<int>(r.wheel_vehicle.size()); ++w) {
        const std::string name = getWheelName(r, w);
        wheels.push_back({name + "_normal_N", r.wheel_normal_N.col(w)});
        wheels.push_back({name + "_lateral_N", r.wheel_lateral_N.col(w)});
    }
    writeCsv(dir + "/wheel_rail.csv", "wheel-rail forces", r.time_s, wheels);
    // The accelerations again, named by their sensor alone: the layout that
    // `oma` reads (and `ambient` writes), for identification from a run.
    std::vector<Series> records;
    for (const std::string& p : sc.output.points)
        records.push_back({p, r.qddot * b.findOutput(p).row.transpose()});
    writeCsv(dir + "/records.csv", "acceleration records", r.time_s, records);
    writeFileAtomically(dir + "/summary.json", "the run summary",
                        [&](std::ostream& f) { f << summary.dump(2) << "\n"; });
}

}  // namespace tb
