#include "output/compare_outputs.h"

#include "io/atomic_file.h"
#include "output/run_outputs.h"
#include "signal/spectrum.h"

#include <iomanip>
#include <stdexcept>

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

const Eigen::VectorXd& findFiltered(const BridgeHistories& h, const std::string& point) {
    for (const BridgeHistories::Point& p : h.points)
        if (p.name == point) return p.filtered;
    throw std::invalid_argument("compare: no history of the spectrum point " + point);
}

// Everything compare.json and the spectra are made of, computed once.
struct Comparison {
    std::vector<BridgeHistories> histories;      // per run
    std::vector<nlohmann::json> summaries;       // per run
    std::vector<std::string> spectrum_columns;   // each run's, then each pair's difference
    std::vector<AmplitudeSpectrum> spectra;
    nlohmann::json json;
};

Comparison calcComparison(const std::vector<Results>& runs, const ModalBridge& bridge, const OutputSettings& o,
                          const std::string& scenario) {
    Comparison c;
    const std::string& point = o.findSpectrumPoint();
    for (const Results& r : runs) {
        c.histories.push_back(calcBridgeHistories(r, bridge, o));
        c.summaries.push_back(summariseRun(r, c.histories.back(), o));
        c.spectrum_columns.push_back(getSolverName(r.solver) + "_amplitude_mps2");
        c.spectra.push_back(calcAmplitudeSpectrum(findFiltered(c.histories.back(), point), r.output_rate_hz));
    }
    nlohmann::json& j = c.json;
    j["scenario"] = scenario;
    j["solvers"] = nlohmann::json::object();
    for (size_t a = 0; a < runs.size(); ++a) j["solvers"][getSolverName(runs[a].solver)] = c.summaries[a];
    j["differences"] = nlohmann::json::object();
    j["spectral_difference"] = {{"point", point}, {"quantity", "acceleration_filtered_mps2"}};
    for (size_t a = 0; a < runs.size(); ++a)
        for (size_t b = a + 1; b < runs.size(); ++b) {
            const std::string A = getSolverName(runs[a].solver), B = getSolverName(runs[b].solver);
            j["differences"][B + "_vs_" + A] = {{"relative_to", A},
                                                {"points", diffGroup(c.summaries[a], c.summaries[b], "points")},
                                                {"strains", diffGroup(c.summaries[a], c.summaries[b], "strains")},
                                                {"studs", diffGroup(c.summaries[a], c.summaries[b], "studs")},
                                                {"vehicles", diffVehicles(c.summaries[a], c.summaries[b])}};
            const Eigen::VectorXd& fa = findFiltered(c.histories[a], point);
            const Eigen::VectorXd diff = findFiltered(c.histories[b], point) - fa;
            const AmplitudeSpectrum sp = calcAmplitudeSpectrum(diff, runs[b].output_rate_hz);
            int peak = 0;
            sp.amplitude.maxCoeff(&peak);
            j["spectral_difference"][B + "_vs_" + A] = {
                {"peak_frequency_hz", sp.frequency_hz[peak]},
                {"peak_amplitude_mps2", sp.amplitude[peak]},
                {"max_abs_difference_mps2", diff.cwiseAbs().maxCoeff()},
                {"rms_ratio", fa.norm() > 0 ? diff.norm() / fa.norm() : 0.0}};
            c.spectrum_columns.push_back(B + "_minus_" + A + "_amplitude_mps2");
            c.spectra.push_back(sp);
        }
    return c;
}

}  // namespace

nlohmann::json compareRuns(const std::vector<Results>& runs, const ModalBridge& bridge, const OutputSettings& o,
                           const std::string& scenario) {
    return calcComparison(runs, bridge, o, scenario).json;
}

void writeCompareOutputs(const std::vector<Results>& runs, const ModalBridge& bridge, const OutputSettings& o,
                         const std::string& scenario, const std::string& dir) {
    const Comparison c = calcComparison(runs, bridge, o, scenario);
    makeOutputDirectory(dir);
    for (size_t a = 0; a < runs.size(); ++a) writeRunOutputs(runs[a], c.histories[a], o, dir + "/" + getSolverName(runs[a].solver));
    writeFileAtomically(dir + "/spectrum_" + o.findSpectrumPoint() + ".csv", "the acceleration spectra",
                        [&](std::ostream& f) {
                            f << "frequency_hz";
                            for (const std::string& col : c.spectrum_columns) f << "," << col;
                            f << "\n" << std::setprecision(9);
                            for (int k = 0; k < c.spectra[0].frequency_hz.size(); ++k) {
                                f << c.spectra[0].frequency_hz[k];
                                for (const AmplitudeSpectrum& sp : c.spectra) f << "," << sp.amplitude[k];
                                f << "\n";
                            }
                        });
    writeJsonAtomically(dir + "/compare.json", "the comparison", c.json, 2);
}

}  // namespace tb
