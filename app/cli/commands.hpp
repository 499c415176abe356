#pragma once
// The gyroprint-cli subcommands; each registers its options and returns its runner.
#include <functional>

#include <CLI/CLI.hpp>

namespace gp::cli {

using Runner = std::function<int()>;

Runner add_allan_command(CLI::App& app);
Runner add_noise_command(CLI::App& app);
Runner add_emd_command(CLI::App& app);
Runner add_emdav_command(CLI::App& app);
Runner add_batch_command(CLI::App& app);
Runner add_psd_command(CLI::App& app);

}   // namespace gp::cli
