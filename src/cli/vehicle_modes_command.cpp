#include "cli/commands.h"

#include "output/mode_summaries.h"
#include "vehicle/multibody_linearization.h"
#include "vehicle/urdf_reader.h"

#include <cstdio>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string file;
    bool json = false;
};

void runVehicleModes(const Options& o) {
    const VehicleSpec spec = readVehicleSpec(o.file);
    const std::vector<VehicleMode> modes = calcHeldVehicleModes(spec);

    if (o.json) {
        std::cout << describeVehicleModes(spec.name, modes).dump(2) << "\n";
        return;
    }
    std::printf("%s (%s): %zu modes on a rigid track (wheelsets held),\n"
                "from the Simbody model linearised about static equilibrium\n\n",
                spec.name.c_str(), o.file.c_str(), modes.size());
    std::printf("%3s %12s %12s %9s  %s\n", "#", "frequency_Hz", "damped_Hz", "zeta_%",
                "shape (kinetic energy share)");
    for (size_t i = 0; i < modes.size(); ++i)
        std::printf("%3zu %12.4f %12.4f %9.2f  %s\n", i + 1, modes[i].frequency_hz,
                    modes[i].damped_frequency_hz, 100 * modes[i].damping_ratio,
                    modes[i].description.c_str());
}

}  // namespace

void addVehicleModesCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "vehicle-modes", "Eigenfrequencies of one vehicle on a rigid track (wheelsets held)");
    cmd->add_option("file", o->file, "Vehicle URDF file")->required();
    cmd->add_flag("--json", o->json, "Print JSON: {vehicle, modes: [{frequency_hz, ...}]}");
    cmd->callback([o] { runVehicleModes(*o); });
}

}  // namespace tb::cli
