// gyroprint-cli: the command-line face of the Gyroprint engine (contract in docs/cli.md).
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"

namespace {

// "gyroprint-cli 0.1.0 (commit abc1234)" then one "NAME VERSION" line per library (docs/cli.md).
std::string version_text() {
    std::string text =
        "gyroprint-cli " + std::string(gp::version()) + " (commit " + GYROPRINT_GIT_COMMIT + ")\n";
    for (const auto& lib : gp::core_library_versions()) text += lib.name + " " + lib.version + "\n";
    text.pop_back();   // CLI11 ends the message with its own newline
    return text;
}

}   // namespace

int main(int argc, char** argv) {
    gp::cli::install_cleanup_on_signals();
    CLI::App app{
        "Gyroprint: gyro noise characterization (Allan family, IEEE-952 coefficients, "
        "EMD and EMDAV fingerprints).\nExit status: 0 ok, 1 bad data, 2 usage error, 3 batch "
        "--spec: a recording out of spec."};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::function<std::string()>(version_text));
    const std::vector<std::pair<std::string, gp::cli::Runner>> commands = {
        {"allan", gp::cli::add_allan_command(app)}, {"noise", gp::cli::add_noise_command(app)},
        {"emd", gp::cli::add_emd_command(app)},     {"emdav", gp::cli::add_emdav_command(app)},
        {"batch", gp::cli::add_batch_command(app)}, {"psd", gp::cli::add_psd_command(app)},
    };

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : gp::cli::kExitUsage;
    }
    try {
        for (const auto& [name, run] : commands)
            if (app.got_subcommand(name)) return run();
    } catch (const gp::cli::UsageError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return gp::cli::kExitUsage;
    } catch (const gp::SettingsError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return gp::cli::kExitUsage;
    } catch (const gp::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return gp::cli::kExitData;
    } catch (const std::bad_alloc&) {
        const std::string& in = gp::cli::current_input();
        std::cerr << "error: " << (in.empty() ? std::string() : in + ": ")
                  << "out of memory while reading or analysing it; try a shorter recording, fewer "
                     "--trials or "
                     "another method\n";
        return gp::cli::kExitData;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return gp::cli::kExitData;
    }
    return gp::cli::kExitUsage;
}
