#include "cli/commands.h"

#include "bridge/bridge_file.h"
#include "bridge/fe_assembly.h"
#include "bridge/modal_table.h"
#include "bridge/viaduct_table1.h"
#include "cli/option_checks.h"
#include "common/units.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "io/output_set.h"
#include "output/mode_shape_files.h"
#include "output/mode_summaries.h"

#include <nlohmann/json.hpp>
#include <unsupported/Eigen/SparseExtra>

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
    std::string export_dir, vtk_dir;
    std::string output;  // modal file
};

// -o: the modal file (JSON), or the plain-text modal table for a .csv name.
void writeBridge(const ModalBridge& b, const std::string& path) {
    if (findNamed(kBridgeFileExtensions, std::filesystem::path(path).extension().string()) ==
        BridgeFileKind::ModalTable)
        writeModalTable(b, path);
    else
        writeModalFile(b, path);
}

// Closed-form bridges and modal tables computed elsewhere: nothing to solve.
void printModalBridge(const ModalBridge& b) {
    std::printf("%s: %d modes\n\n", b.name.c_str(), b.getModeCount());
    for (int i = 0; i < b.getModeCount(); ++i)
        std::printf("%4d %9.4f  %s\n", i + 1, b.frequency_hz[i], b.descriptions[i].c_str());
}

void printViaductModes(const ViaductModes& m, const nlohmann::json& j) {
    const ViaductModel& v = m.model;
    const Eigen::VectorXd f = m.solution.calcFrequencies_hz();
    std::printf("%s: %ld independent dofs; %ld modes, %.2f to %.2f Hz "
                "(Sturm count %d, %d shift windows, %.1f s)\n"
                "max |K phi - w^2 M phi| / |K phi| = %.1e, max |Phi' M Phi - I| = %.1e\n",
                v.name.c_str(), static_cast<long>(m.system.K.rows()), static_cast<long>(f.size()), f[0],
                f[f.size() - 1], m.solution.sturm_count, m.solution.windows, j["wall_time_s"].get<double>(),
                j["max_relative_residual"].get<double>(), j["max_orthonormality_error"].get<double>());
    if (v.spans > 0) std::printf("%.1f t per span\n", v.span_mass_kg[0] / 1000);
    std::printf("\n");
    for (int i = 0; i < f.size(); ++i)
        std::printf("%4d %9.4f  %s\n", i + 1, f[i], m.shapes[i].description.c_str());
    if (v.spans == 1) {
        std::printf("\nTable 4 (the study's calculated column: 4.15, 9.01, 10.27, 14.56 Hz):\n");
        for (const Table1Family& family : findTable1Families(m.shapes))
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

// Matrix Market "symmetric" files hold the lower triangle only.
void exportMatrices(const FeSystem& sys, const std::string& dir) {
    OutputSet out(dir);
    for (const auto& [name, A] : {std::pair{"K", &sys.K}, std::pair{"M", &sys.M}}) {
        const Eigen::SparseMatrix<double> lower = A->triangularView<Eigen::Lower>();
        const std::string path = out.getDir() + "/" + name + ".mtx";
        if (!Eigen::saveMarket(lower, path, Eigen::Symmetric))
            throw OutputError(dir + "/" + name + ".mtx", "the matrix file of --export-matrices");
    }
    out.commit();
}

void runBridgeModes(const Options& o) {
    checkSeparateOutputs("--export-matrices", o.export_dir, "--vtk", o.vtk_dir);
    int type_line = 0;
    if (findBridgeFileKind(o.file, &type_line) == BridgeFileKind::FeModel && !o.output.empty())
        throw InputError(o.file, type_line, "-o needs rail lines, which a type = \"fe\" model does not "
                                            "have; use a composite-viaduct model");
    ModeRequest r;
    r.count = o.modes;
    r.fmax_hz = o.fmax_hz;
    if (r.count == 0 && r.fmax_hz == 0) r.count = kDefaultModeCount;
    const BridgeModesReport report = reportBridgeModes(o.file, r);
    if (report.solved && !o.export_dir.empty()) exportMatrices(report.solved->system, o.export_dir);
    if (report.modal && !o.output.empty()) writeBridge(*report.modal, o.output);
    if (!o.vtk_dir.empty()) {
        OutputSet out(o.vtk_dir);
        writeModeShapeFiles(report, out.getDir());
        out.commit();
    }
    if (o.json)
        std::cout << report.summary.dump(2) << "\n";
    else if (report.solved)
        printViaductModes(*report.solved, report.summary);
    else
        printModalBridge(*report.modal);
}

}  // namespace

void addBridgeModesCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("bridge-modes", "Modes of a bridge model by sparse eigen-analysis");
    cmd->add_option("file", o->file,
                    "Bridge model (TOML, e.g. bridge/sesia/sesia.toml) or a modal table (.csv)")
        ->required();
    auto* modes = cmd->add_option("--modes", o->modes, "The first N modes (default 300)")->check(integerIn(1, kMaxModeCount));
    cmd->add_option("--fmax", o->fmax_hz, "Every mode up to this frequency (Hz)")->excludes(modes)
        ->check(numberIn(0, kMaxModeFrequency_hz, true));
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->add_option("-o,--output", o->output,
                    "Write the modal file (JSON) that solvers read, or a modal table (.csv)")
        ->check(kNonEmptyPath);
    cmd->add_option("--export-matrices", o->export_dir,
                    "Write K.mtx and M.mtx (Matrix Market) of the independent dofs to DIR")
        ->check(kNonEmptyPath);
    cmd->add_option("--vtk", o->vtk_dir,
                    "Write DIR/modes.vtu for ParaView: the FE mesh (or a bridge's rail lines) with every "
                    "mode's shape as point data, frequencies and labels as field data")
        ->check(kNonEmptyPath);
    cmd->callback([o] { runBridgeModes(*o); });
}

}  // namespace tb::cli
