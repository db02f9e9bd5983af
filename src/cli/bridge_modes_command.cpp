#include "cli/commands.h"

#include "bridge/analytic_bridge.h"
#include "bridge/bridge_file.h"
#include "bridge/bridge_loader.h"
#include "bridge/fe_assembly.h"
#include "bridge/fe_model_reader.h"
#include "bridge/modal_solver.h"
#include "bridge/modal_table.h"
#include "bridge/mode_checks.h"
#include "bridge/viaduct_modal_bridge.h"
#include "bridge/viaduct_mode_shapes.h"
#include "bridge/viaduct_model.h"
#include "bridge/viaduct_modes.h"
#include "bridge/viaduct_table1.h"
#include "cli/option_checks.h"
#include "common/units.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "io/output_set.h"

#include <nlohmann/json.hpp>
#include <unsupported/Eigen/SparseExtra>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string file;
    int modes = 0;
    double fmax_hz = 0;
    bool json = false;
    std::string export_dir;
    std::string output;  // modal file
};

// A viaduct description, or a model written element by element (no spans:
// modes are listed without the Table 1 reading).
ViaductModel readBridge(const std::string& path, BridgeFileKind kind) {
    if (kind == BridgeFileKind::CompositeViaduct) return readViaductModel(path);
    ViaductModel v;
    v.name = path;
    v.fe = readFeModel(path);
    return v;
}

nlohmann::json makeTable1Json(const std::vector<Table1Family>& families, const Eigen::VectorXd& f) {
    nlohmann::json t;
    for (const Table1Family& family : families) {
        if (family.symmetric_mode < 0) {
            t[family.key] = nullptr;  // no mode of this kind in the range computed
            continue;
        }
        t[family.key] = {{"symmetric_hz", f[family.symmetric_mode]},
                         {"antisymmetric_hz", f[family.antisymmetric_mode]},
                         {"symmetric_mode", family.symmetric_mode + 1},
                         {"antisymmetric_mode", family.antisymmetric_mode + 1}};
    }
    return t;
}

// Table 4 (the study's span model): one member per family, the lowest.
nlohmann::json makeTable4Json(const std::vector<Table1Family>& families, const Eigen::VectorXd& f) {
    nlohmann::json t;
    for (const Table1Family& family : families)
        t[family.key + "_hz"] = family.symmetric_mode < 0 ? nlohmann::json() : nlohmann::json(f[family.symmetric_mode]);
    return t;
}

// -o: the modal file (JSON), or the plain-text modal table for a .csv name.
void writeBridge(const ModalBridge& b, const std::string& path) {
    if (findNamed(kBridgeFileExtensions, std::filesystem::path(path).extension().string()) ==
        BridgeFileKind::ModalTable)
        writeModalTable(b, path);
    else
        writeModalFile(b, path);
}

// Closed-form bridges and modal tables computed elsewhere: nothing to solve.
void runWithoutSolve(const Options& o, const ModalBridge& b) {
    if (!o.output.empty()) writeBridge(b, o.output);
    nlohmann::json j;
    j["bridge"] = b.name;
    j["modes"] = nlohmann::json::array();
    for (int i = 0; i < b.getModeCount(); ++i)
        j["modes"].push_back({{"frequency_hz", b.frequency_hz[i]},
                              {"damping_ratio", b.damping_ratio[i]},
                              {"description", b.descriptions[i]}});
    if (o.json) {
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::printf("%s: %d modes\n\n", b.name.c_str(), b.getModeCount());
    for (int i = 0; i < b.getModeCount(); ++i)
        std::printf("%4d %9.4f  %s\n", i + 1, b.frequency_hz[i], b.descriptions[i].c_str());
}

void runBridgeModes(const Options& o) {
    int type_line = 0;
    const BridgeFileKind kind = findBridgeFileKind(o.file, &type_line);
    switch (kind) {
    case BridgeFileKind::ModalFile: return runWithoutSolve(o, readModalFile(o.file));
    case BridgeFileKind::ModalTable: return runWithoutSolve(o, readModalTable(o.file));
    case BridgeFileKind::SimplySupportedBeam:
    case BridgeFileKind::SimplySupportedChain: return runWithoutSolve(o, readAnalyticBridge(o.file));
    case BridgeFileKind::FeModel:
        if (!o.output.empty())
            throw InputError(o.file, type_line, "-o needs rail lines, which a type = \"fe\" model does not "
                                        "have; use a composite-viaduct model");
        break;
    case BridgeFileKind::CompositeViaduct: break;
    }
    const auto start = std::chrono::steady_clock::now();
    ModeRequest r;
    r.count = o.modes;
    r.fmax_hz = o.fmax_hz;
    if (r.count == 0 && r.fmax_hz == 0) r.count = 300;
    const ViaductModes m = solveViaductModes(readBridge(o.file, kind), r);
    const ViaductModel& v = m.model;
    const FeSystem& sys = m.system;
    const ModalSolution& sol = m.solution;
    const std::vector<ViaductModeShape>& shapes = m.shapes;
    if (!o.export_dir.empty()) {
        // Matrix Market "symmetric" files hold the lower triangle only.
        OutputSet out(o.export_dir);
        for (const auto& [name, A] : {std::pair{"K", &sys.K}, std::pair{"M", &sys.M}}) {
            const Eigen::SparseMatrix<double> lower = A->triangularView<Eigen::Lower>();
            const std::string path = out.getDir() + "/" + name + ".mtx";
            if (!Eigen::saveMarket(lower, path, Eigen::Symmetric))
                throw OutputError(o.export_dir + "/" + name + ".mtx", "the matrix file of --export-matrices");
        }
        out.commit();
    }
    const Eigen::VectorXd f = sol.omega2.cwiseSqrt() / kTwoPi;
    // The proof of the solve: residuals and M-orthonormality of what came out.
    const double residual = calcMaxRelativeResidual(sys.K, sys.M, sol.omega2, sol.shapes);
    const double orthonormality = calcMaxOrthonormalityError(sys.M, sol.shapes);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    nlohmann::json j;
    j["bridge"] = v.name;
    j["dofs"] = sys.K.rows();
    if (v.spans > 0) j["span_mass_t"] = v.span_mass_kg[0] / 1000;
    j["sturm_count"] = sol.sturm_count;
    j["windows"] = sol.windows;
    j["max_relative_residual"] = residual;
    j["max_orthonormality_error"] = orthonormality;
    j["wall_time_s"] = seconds;
    j["modes"] = nlohmann::json::array();
    for (int i = 0; i < f.size(); ++i)
        j["modes"].push_back(
            {{"frequency_hz", f[i]}, {"damping_ratio", kDefaultDampingRatio},
             {"description", shapes[i].description}});
    // Table 1's two patterns need neighbouring spans; one span alone is Table 4's model.
    const std::vector<Table1Family> families = findTable1Families(shapes);
    if (v.spans > 1) j["paper_table1"] = makeTable1Json(families, f);
    if (v.spans == 1) j["paper_table4"] = makeTable4Json(families, f);
    if (!o.output.empty()) {
        std::vector<std::string> descriptions;
        for (const ViaductModeShape& s : shapes) descriptions.push_back(s.description);
        writeBridge(makeViaductModalBridge(v, sys, sol, descriptions, kDefaultDampingRatio),
                       o.output);
    }
    if (o.json) {
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::printf("%s: %ld independent dofs; %ld modes, %.2f to %.2f Hz "
                "(Sturm count %d, %d shift windows, %.1f s)\n"
                "max |K phi - w^2 M phi| / |K phi| = %.1e, max |Phi' M Phi - I| = %.1e\n",
                v.name.c_str(), static_cast<long>(sys.K.rows()), static_cast<long>(f.size()), f[0],
                f[f.size() - 1], sol.sturm_count, sol.windows, seconds, residual, orthonormality);
    if (v.spans > 0) std::printf("%.1f t per span\n", v.span_mass_kg[0] / 1000);
    std::printf("\n");
    for (int i = 0; i < f.size(); ++i)
        std::printf("%4d %9.4f  %s\n", i + 1, f[i], shapes[i].description.c_str());
    if (v.spans == 1) {
        std::printf("\nTable 4 (the study's calculated column: 4.15, 9.01, 10.27, 14.56 Hz):\n");
        for (const Table1Family& family : families)
            if (family.symmetric_mode < 0)
                std::printf("  %-26s none in the computed range\n", family.key.c_str());
            else
                std::printf("  %-26s %.3f Hz (mode %d)\n", family.key.c_str(), f[family.symmetric_mode],
                            family.symmetric_mode + 1);
    }
    if (v.spans < 2) return;
    std::printf("\nTable 1 families (symmetrical = spans 1-3 mirror images of each other about the piers):\n");
    for (const auto& [key, val] : j["paper_table1"].items())
        if (val.is_null())
            std::printf("  %-26s none in the computed range\n", key.c_str());
        else
            std::printf("  %-26s symmetric %.3f Hz (mode %d), anti-symmetric %.3f Hz (mode %d)\n",
                        key.c_str(), val["symmetric_hz"].get<double>(),
                        val["symmetric_mode"].get<int>(), val["antisymmetric_hz"].get<double>(),
                        val["antisymmetric_mode"].get<int>());
}

}  // namespace

void addBridgeModesCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("bridge-modes", "Modes of a bridge model by sparse eigen-analysis");
    cmd->add_option("file", o->file,
                    "Bridge model (TOML, e.g. bridge/sesia/sesia.toml) or a modal table (.csv)")
        ->required();
    auto* modes = cmd->add_option("--modes", o->modes, "The first N modes (default 300)")->check(integerIn(1, 100000));
    cmd->add_option("--fmax", o->fmax_hz, "Every mode up to this frequency (Hz)")->excludes(modes)
        ->check(numberIn(0, 1e5, true));
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->add_option("-o,--output", o->output,
                    "Write the modal file (JSON) that solvers read, or a modal table (.csv)")
        ->check(kNonEmptyPath);
    cmd->add_option("--export-matrices", o->export_dir,
                    "Write K.mtx and M.mtx (Matrix Market) of the independent dofs to DIR")
        ->check(kNonEmptyPath);
    cmd->callback([o] { runBridgeModes(*o); });
}

}  // namespace tb::cli
