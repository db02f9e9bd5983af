#include "cli/command_line.h"

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "common/result_error.h"

#include <iostream>
#include <new>

namespace tb::cli {

Outcome classifyCurrentException() {
    // A command that has already said what went wrong throws CommandFailed with its code.
    try {
        throw;
    } catch (const CommandFailed& e) {
        return {e.exit_code, e.message.empty() ? "" : "error: " + e.message};
    } catch (const InputError& e) {
        return {kExitBadInput, std::string("error: ") + e.what()};
    } catch (const ResultError& e) {
        return {kExitDiverged, std::string("error: ") + e.what() + "; nothing written"};
    } catch (const OutputError& e) {
        return {kExitOutputFailed, std::string("error: cannot write ") + e.what()};
    } catch (const std::bad_alloc&) {
        return {kExitInternalError, "internal error: out of memory (an input's size that no check "
                                    "caught: please report the command and its input files)"};
    } catch (const std::exception& e) {
        return {kExitInternalError, std::string("internal error: ") + e.what() +
                                        " (a bug: please report the command and its input files)"};
    }
}

int runGuarded(const std::function<void()>& work) {
    try {
        work();
    } catch (...) {
        const Outcome o = classifyCurrentException();
        if (!o.message.empty()) std::cerr << o.message << "\n";
        return o.exit_code;
    }
    return kExitOk;
}

int runCommandLine(int argc, const char* const* argv) {
    CLI::App app{"trainbridge: railway train-bridge dynamic interaction (Simbody)"};
    app.require_subcommand(1);
    // An option's error in the form of every other: "error: " and what was expected.
    app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
        return "error: " + CLI::FailureMessage::simple(failed, e);
    });
    addRunCommand(app);
    addCompareCommand(app);
    addSweepCommand(app);
    addVehicleModesCommand(app);
    addTrainInfoCommand(app);
    addBridgeModesCommand(app);
    addOmaCommand(app);
    addAmbientCommand(app);
    addComfortCommand(app);
    addIrregularityCommand(app);
    addCampaignCommand(app);
    int code = kExitOk;
    const int parsed = runGuarded([&] {
        try {
            app.parse(argc, argv);
        } catch (const CLI::Success& e) {
            code = app.exit(e);
        } catch (const CLI::ParseError& e) {
            app.exit(e);
            code = kExitBadInput;
        }
    });
    return parsed != kExitOk ? parsed : code;
}

int runCommandLine(const std::vector<std::string>& args) {
    std::vector<const char*> argv{"trainbridge"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    return runCommandLine(static_cast<int>(argv.size()), argv.data());
}

}  // namespace tb::cli
