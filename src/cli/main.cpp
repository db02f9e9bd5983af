// trainbridge: railway train-bridge dynamic interaction.
#include "cli/commands.h"
#include "io/input_error.h"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"trainbridge: railway train-bridge dynamic interaction (Simbody)"};
    app.require_subcommand(1);
    tb::cli::addRunCommand(app);
    tb::cli::addCompareCommand(app);
    tb::cli::addSweepCommand(app);
    tb::cli::addVehicleModesCommand(app);
    tb::cli::addTrainInfoCommand(app);
    tb::cli::addBridgeModesCommand(app);
    tb::cli::addOmaCommand(app);
    tb::cli::addAmbientCommand(app);
    tb::cli::addComfortCommand(app);
    tb::cli::addIrregularityCommand(app);
    tb::cli::addCampaignCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    } catch (const tb::cli::CommandFailed& e) {
        return e.exit_code;
    } catch (const tb::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
