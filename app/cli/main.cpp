// gyroprint-cli: the command-line face of the Gyroprint engine (contract in docs/cli.md).
#include <iostream>

#include <CLI/CLI.hpp>
#include <H5public.h>
#include <Eigen/Core>
#include <tbb/version.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/common/error.hpp"

namespace {

std::string version_text() {
    unsigned maj = 0, min = 0, rel = 0;
    H5get_libversion(&maj, &min, &rel);
    return std::string("gyroprint-cli ") + GYROPRINT_VERSION + " (commit " + GYROPRINT_GIT_COMMIT +
           ")\nEigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
           "." + std::to_string(EIGEN_MINOR_VERSION) + ", oneTBB " + TBB_VERSION_STRING + ", HDF5 " +
           std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel) + "\n";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Gyroprint: gyro noise characterization (Allan family, IEEE-952 coefficients, "
                 "EMD and EMDAV fingerprints).\nExit status: 0 ok, 1 bad data, 2 usage error."};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text());
    const std::vector<std::pair<std::string, gp::cli::Runner>> commands = {
        {"allan", gp::cli::add_allan_command(app)},
        {"noise", gp::cli::add_noise_command(app)},
        {"emd", gp::cli::add_emd_command(app)},
        {"emdav", gp::cli::add_emdav_command(app)},
        {"batch", gp::cli::add_batch_command(app)},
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
        std::cerr << "error: out of memory\n";
        return gp::cli::kExitData;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return gp::cli::kExitData;
    }
    return gp::cli::kExitUsage;
}
