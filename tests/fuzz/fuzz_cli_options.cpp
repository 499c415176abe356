// libFuzzer: the gyroprint-cli option parser. The input is split at '\n' (or NUL) into argv
// and parsed by the very CLI11 app main.cpp builds (the add_*_command functions of app/cli);
// the runners are not executed (they would read INPUT). The first line is also fed to the
// value parsers the runners use: parse_tau_grid + make_tau_grid, parse_estimator,
// parse_rate_unit, parse_noise_method, parse_time_unit.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/recording/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 4096) return -1;
    std::vector<std::string> args{"gyroprint-cli"};
    std::string cur;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n' || c == '\0') {
            args.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    args.push_back(cur);
    if (args.size() > 64) return -1;

    // Value parsers on the first argument.
    const std::string& v = args.size() > 1 ? args[1] : args[0];
    try {
        gp::TauGridSpec spec = gp::parse_tau_grid(v);
        auto ms = gp::make_tau_grid(spec, 1000);
        for (std::size_t i = 1; i < ms.size(); ++i)
            if (!(ms[i - 1] < ms[i])) std::abort();   // documented: sorted, unique
        for (std::size_t m : ms)
            if (m == 0 || m > 1000) std::abort();
    } catch (const gp::SettingsError&) {}
    (void)gp::parse_estimator(v);
    (void)gp::parse_rate_unit(v);
    (void)gp::parse_time_unit(v);
    (void)gp::parse_noise_method(v);

    // The real app, parse only.
    CLI::App app{"gyroprint-cli (fuzz)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "fuzz");
    // The runners own the option storage (shared_ptr captured in the lambda): keep them alive
    // for as long as the app parses, as main() does. (Dropping them was this harness's first
    // "finding": a heap-use-after-free in CLI11's option callbacks.)
    const gp::cli::Runner runners[] = {
        gp::cli::add_allan_command(app), gp::cli::add_noise_command(app),
        gp::cli::add_emd_command(app), gp::cli::add_emdav_command(app)};
    (void)runners;
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        std::ostringstream out, err;
        app.exit(e, out, err);   // renders --help / error text like main() does
    }
    return 0;
}
