#include "output/run_outputs.h"

#include "common/units.h"
#include "io/atomic_file.h"
#include "output/comfort_summary.h"
#include "signal/lowpass.h"
#include "signal/third_octave.h"
#include "track/irregularity_profile.h"

#include <iomanip>

namespace tb {
namespace {

double calcPeak(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

BridgeHistories calcBridgeHistories(const Results& r, const ModalBridge& b, const OutputSettings& o) {
    BridgeHistories h;
    for (const std::string& p : o.points) {
        const Eigen::VectorXd row = b.findOutput(p).row.transpose();
        const Eigen::VectorXd a = r.qddot * row;
        h.points.push_back({p, r.q * row, a, calcLowPass(a, r.output_rate_hz, o.lowpass_hz)});
    }
    for (const std::string& p : o.strains) h.strains.push_back({p, r.q * b.findOutput(p).row.transpose()});
    for (const std::string& p : o.studs) h.studs.push_back({p, r.q * b.findOutput(p).row.transpose()});
    return h;
}

nlohmann::json summariseRun(const Results& r, const BridgeHistories& h, const OutputSettings& o) {
    nlohmann::json j;
    j["solver"] = getSolverName(r.solver);
    j["speed_kmh"] = msToKmh(r.speed_m_s);
    j["track"] = r.irregular_track ? "irregular" : "smooth";
    j["modes"] = r.q.cols();
    j["simulated_time_s"] = r.time_s.size() ? r.time_s[r.time_s.size() - 1] : 0.0;
    j["wall_time_s"] = r.wall_time_s;
    j["points"] = nlohmann::json::object();
    for (const BridgeHistories::Point& p : h.points)
        j["points"][p.name] = {{"max_abs_displacement_m", calcPeak(p.displacement)},
                               {"max_abs_acceleration_mps2", calcPeak(p.acceleration)},
                               {"max_abs_acceleration_filtered_mps2", calcPeak(p.filtered)}};
    j["strains"] = nlohmann::json::object();
    for (const Series& e : h.strains)
        j["strains"][e.column] = {{"max_abs_strain", calcPeak(e.values)},
                                  {"max_strain", e.values.maxCoeff()},
                                  {"min_strain", e.values.minCoeff()}};
    j["studs"] = nlohmann::json::object();
    for (const Series& f : h.studs) j["studs"][f.column] = {{"max_abs_force_N", calcPeak(f.values)}};
    j["vehicles"] = nlohmann::json::array();
    for (int v = 0; v < static_cast<int>(r.vehicle_type.size()); ++v) {
        double ratio = 1e300;
        for (int w = 0; w < static_cast<int>(r.wheel_vehicle.size()); ++w)
            if (r.wheel_vehicle[w] == v)
                ratio = std::min(ratio, r.wheel_normal_N.col(w).minCoeff() / r.wheel_static_N[w]);
        j["vehicles"].push_back(
            {{"index", v + 1}, {"type", r.vehicle_type[v]},
             {"max_abs_carbody_vertical_acceleration_mps2", calcPeak(r.carbody_vertical_mps2.col(v))},
             {"max_abs_carbody_lateral_acceleration_mps2", calcPeak(r.carbody_lateral_mps2.col(v))},
             {"min_wheel_load_ratio", ratio},
             {"comfort", summariseVehicleComfort(r, v, o.vertical_weighting)}});
    }
    j["comfort"] = summariseTrainComfort(r, j["vehicles"]);
    j["lost_contact_samples"] = r.lost_contact_samples;
    j["integrator"] = {{"steps", r.steps}, {"realizations", r.realizations}};
    if (r.solver == SolverKind::Monolithic) {
        j["integrator"]["quasi_static_modes"] = r.quasi_static_modes;
        j["integrator"]["quasi_static_above_hz"] = r.quasi_static_above_hz;
    }
    if (r.solver == SolverKind::Staggered)
        j["iterations"] = {{"mean_per_step", r.steps ? double(r.iterations) / r.steps : 0.0},
                           {"max_per_step", r.max_step_iterations},
                           {"unconverged_steps", r.unconverged_steps},
                           {"first_unconverged_time_s", r.unconverged_steps ? nlohmann::json(r.first_unconverged_time_s)
                                                                            : nlohmann::json(nullptr)}};
    return j;
}

namespace {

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

void writeThirdOctave(const std::string& path, double sample_rate_hz, const std::vector<Series>& series) {
    if (series.empty() || series.front().values.size() < 2) return;
    std::vector<ThirdOctaveSpectrum> spectra;
    for (const Series& s : series) spectra.push_back(calcThirdOctaveRms(s.values, sample_rate_hz));
    writeFileAtomically(path, "one-third-octave spectra", [&](std::ostream& f) {
        f << "band_centre_hz";
        for (const Series& s : series) f << "," << s.column;
        f << "\n" << std::setprecision(9);
        for (size_t b = 0; b < spectra.front().bands.size(); ++b) {
            f << spectra.front().bands[b].centre_hz;
            for (const ThirdOctaveSpectrum& s : spectra) f << "," << s.rms[b];
            f << "\n";
        }
    });
}

void writeIrregularity(const IrregularityProfile& profile, const std::string& dir) {
    makeOutputDirectory(dir);
    writeFileAtomically(dir + "/irregularity.csv", "the irregularity profile",
                        [&](std::ostream& f) { writeProfileCsv(f, profile.getSamples()); });
}

void writeRunOutputs(const Results& r, const ModalBridge& b, const OutputSettings& o,
                     const std::string& dir) {
    writeRunOutputs(r, calcBridgeHistories(r, b, o), o, dir);
}

std::vector<Series> listBridgeSeries(const BridgeHistories& h) {
    std::vector<Series> bridge;
    for (const BridgeHistories::Point& p : h.points) {
        bridge.push_back({p.name + "_displacement_m", p.displacement});
        bridge.push_back({p.name + "_acceleration_mps2", p.acceleration});
        bridge.push_back({p.name + "_acceleration_filtered_mps2", p.filtered});
    }
    for (const Series& e : h.strains) bridge.push_back({e.column + "_strain", e.values});
    for (const Series& f : h.studs) bridge.push_back({f.column + "_force_N", f.values});
    return bridge;
}

std::vector<Series> listVehicleSeries(const Results& r) {
    std::vector<Series> vehicles;
    for (int v = 0; v < static_cast<int>(r.vehicle_type.size()); ++v) {
        const std::string name = "v" + std::to_string(v + 1) + "_carbody_";
        vehicles.push_back({name + "vertical_acceleration_mps2", r.carbody_vertical_mps2.col(v)});
        vehicles.push_back({name + "lateral_acceleration_mps2", r.carbody_lateral_mps2.col(v)});
        for (size_t p = 0; p < r.floor_point_names.size(); ++p) {
            if (r.floor_point_vehicle[p] != v) continue;
            vehicles.push_back({r.floor_point_names[p] + "_vertical_acceleration_mps2", r.floor_vertical_mps2.col(p)});
            vehicles.push_back({r.floor_point_names[p] + "_lateral_acceleration_mps2", r.floor_lateral_mps2.col(p)});
        }
    }
    return vehicles;
}

std::vector<Series> listWheelSeries(const Results& r) {
    std::vector<Series> wheels;
    for (size_t w = 0; w < r.wheel_names.size(); ++w) {
        wheels.push_back({r.wheel_names[w] + "_normal_N", r.wheel_normal_N.col(w)});
        wheels.push_back({r.wheel_names[w] + "_lateral_N", r.wheel_lateral_N.col(w)});
    }
    return wheels;
}

void writeRunOutputs(const Results& r, const BridgeHistories& h, const OutputSettings& o, const std::string& dir) {
    makeOutputDirectory(dir);
    // The accelerations again, named by their sensor alone: the layout that
    // `oma` reads (and `ambient` writes), for identification from a run.
    std::vector<Series> records;
    for (const BridgeHistories::Point& p : h.points) records.push_back({p.name, p.acceleration});
    writeCsv(dir + "/bridge.csv", "bridge time histories", r.time_s, listBridgeSeries(h));
    writeCsv(dir + "/records.csv", "acceleration records", r.time_s, records);
    const std::vector<Series> vehicles = listVehicleSeries(r);
    if (!vehicles.empty())  // the moving-load model has no vehicles to write
        writeCsv(dir + "/vehicles.csv", "car-body accelerations", r.time_s, vehicles);
    writeCsv(dir + "/wheel_rail.csv", "wheel-rail forces", r.time_s, listWheelSeries(r));
    // The study's Figs. 16c, 17c and 22c for the bridge, and the same for the floors.
    std::vector<Series> third_octave;
    for (const BridgeHistories::Point& p : h.points) third_octave.push_back({p.name + "_acceleration_mps2", p.acceleration});
    for (size_t p = 0; p < r.floor_point_names.size(); ++p) {
        third_octave.push_back({r.floor_point_names[p] + "_vertical_acceleration_mps2", r.floor_vertical_mps2.col(p)});
        third_octave.push_back({r.floor_point_names[p] + "_lateral_acceleration_mps2", r.floor_lateral_mps2.col(p)});
    }
    writeThirdOctave(dir + "/third_octave.csv", r.output_rate_hz, third_octave);
    const nlohmann::json summary = summariseRun(r, h, o);
    writeJsonAtomically(dir + "/summary.json", "the run summary", summary, 2);
}

}  // namespace tb
