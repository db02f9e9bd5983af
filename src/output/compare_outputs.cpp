#include "output/compare_outputs.h"

#include "io/atomic_file.h"
#include "output/run_outputs.h"
#include "signal/spectrum.h"

#include <filesystem>
#include <iomanip>

namespace tb {
namespace {

double calcRelative(double value, double reference) {
    return reference != 0 ? value / reference - 1 : (value == 0 ? 0.0 : INFINITY);
}

// b against a, leaf by leaf, for the numbers both summaries have under `group`.
nlohmann::json diffGroup(const nlohmann::json& a, const nlohmann::json& b, const char* group) {
    nlohmann::json d = nlohmann::json::object();
    for (const auto& [name, fields] : a[group].items()) {
        if (!b[group].contains(name)) continue;
        for (const auto& [field, value] : fields.items())
            if (value.is_number() && b[group][name].contains(field))
                d[name][field] = calcRelative(b[group][name][field].get<double>(), value.get<double>());
    }
    return d;
}

// The train's largest car-body acceleration (over all vehicles), b against a.
nlohmann::json diffVehicles(const nlohmann::json& a, const nlohmann::json& b) {
    nlohmann::json d = nlohmann::json::object();
    if (a["vehicles"].empty() || b["vehicles"].empty()) return d;
    for (const char* field : {"max_abs_carbody_vertical_acceleration_mps2",
                              "max_abs_carbody_lateral_acceleration_mps2"}) {
        double pa = 0, pb = 0;
        for (const nlohmann::json& v : a["vehicles"]) pa = std::max(pa, v[field].get<double>());
        for (const nlohmann::json& v : b["vehicles"]) pb = std::max(pb, v[field].get<double>());
        d[field] = calcRelative(pb, pa);
    }
    return d;
}

Eigen::VectorXd findFiltered(const BridgeHistories& h, const std::string& point) {
    for (const BridgeHistories::Point& p : h.points)
        if (p.name == point) return p.filtered;
    return {};
}

struct SolverRecord {
    const Results* run;
    nlohmann::json summary;
    Eigen::VectorXd filtered;  // at the spectrum point
};

}  // namespace

nlohmann::json compareRuns(const std::vector<Results>& runs, const ModalBridge& bridge, const Scenario& s) {
    const std::string& point = s.output.findSpectrumPoint();
    std::vector<SolverRecord> records;
    for (const Results& r : runs) {
        const BridgeHistories h = calcBridgeHistories(r, bridge, s);
        records.push_back({&r, summariseRun(r, h), findFiltered(h, point)});
    }
    nlohmann::json j;
    j["scenario"] = s.file;
    j["solvers"] = nlohmann::json::object();
    for (const SolverRecord& rec : records) j["solvers"][rec.run->solver] = rec.summary;
    j["differences"] = nlohmann::json::object();
    j["spectral_difference"] = {{"point", point}, {"quantity", "acceleration_filtered_mps2"}};
    for (size_t a = 0; a < records.size(); ++a)
        for (size_t b = a + 1; b < records.size(); ++b) {
            const SolverRecord &A = records[a], &B = records[b];
            const std::string pair = B.run->solver + "_vs_" + A.run->solver;
            j["differences"][pair] = {{"relative_to", A.run->solver},
                                      {"points", diffGroup(A.summary, B.summary, "points")},
                                      {"strains", diffGroup(A.summary, B.summary, "strains")},
                                      {"studs", diffGroup(A.summary, B.summary, "studs")},
                                      {"vehicles", diffVehicles(A.summary, B.summary)}};
            const Eigen::VectorXd diff = B.filtered - A.filtered;
            const AmplitudeSpectrum sp = calcAmplitudeSpectrum(diff, s.run.output_rate_hz);
            int peak = 0;
            sp.amplitude.maxCoeff(&peak);
            const double ref = A.filtered.norm();
            j["spectral_difference"][pair] = {
                {"peak_frequency_hz", sp.frequency_hz[peak]},
                {"peak_amplitude_mps2", sp.amplitude[peak]},
                {"max_abs_difference_mps2", diff.cwiseAbs().maxCoeff()},
                {"rms_ratio", ref > 0 ? diff.norm() / ref : 0.0}};
        }
    return j;
}

void writeCompareOutputs(const std::vector<Results>& runs, const ModalBridge& bridge, const Scenario& s,
                         const std::string& dir) {
    const nlohmann::json j = compareRuns(runs, bridge, s);
    std::filesystem::create_directories(dir);
    for (const Results& r : runs) writeRunOutputs(r, bridge, s, dir + "/" + r.solver);

    // The spectra: each solver's, and each pair's difference.
    const std::string& point = s.output.findSpectrumPoint();
    std::vector<std::string> columns;
    std::vector<Eigen::VectorXd> filtered;
    for (const Results& r : runs) filtered.push_back(findFiltered(calcBridgeHistories(r, bridge, s), point));
    std::vector<AmplitudeSpectrum> spectra;
    for (size_t a = 0; a < runs.size(); ++a) {
        columns.push_back(runs[a].solver + "_amplitude_mps2");
        spectra.push_back(calcAmplitudeSpectrum(filtered[a], s.run.output_rate_hz));
    }
    for (size_t a = 0; a < runs.size(); ++a)
        for (size_t b = a + 1; b < runs.size(); ++b) {
            columns.push_back(runs[b].solver + "_minus_" + runs[a].solver + "_amplitude_mps2");
            spectra.push_back(calcAmplitudeSpectrum(filtered[b] - filtered[a], s.run.output_rate_hz));
        }
    writeFileAtomically(dir + "/spectrum_" + point + ".csv", "the acceleration spectra", [&](std::ostream& f) {
        f << "frequency_hz";
        for (const std::string& c : columns) f << "," << c;
        f << "\n" << std::setprecision(9);
        for (int k = 0; k < spectra[0].frequency_hz.size(); ++k) {
            f << spectra[0].frequency_hz[k];
            for (const AmplitudeSpectrum& sp : spectra) f << "," << sp.amplitude[k];
            f << "\n";
        }
    });
    writeFileAtomically(dir + "/compare.json", "the comparison",
                        [&](std::ostream& f) { f << j.dump(2) << "\n"; });
}

}  // namespace tb
