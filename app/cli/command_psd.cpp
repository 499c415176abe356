// gyroprint-cli psd: one-sided Welch power spectral density of one column as CSV.
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/spectrum/welch_psd.hpp"

namespace gp::cli {

Runner add_psd_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        std::size_t segment = 4096;
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand(
        "psd",
        "One-sided power spectral density of the rate (Welch: Hann window, 50 % overlap, segment "
        "means removed). Output CSV: freq_hz,psd in (input unit)^2/Hz, no DC bin");
    add_input_options(*cmd, o->in, true, false);
    cmd->add_option("--segment", o->segment,
                    "Segment length in samples, rounded down to a power of two (default 4096)")
        ->check(CLI::Range(std::size_t(16), std::size_t(1) << 26));
    cmd->add_option("--output,-o", o->output, "Output CSV file (default: standard output)");

    return [o]() {
        check_outputs(o->in, {{o->output, "--output"}});
        auto ch = load_channel(o->in);
        const auto s = welch_psd(ch.samples(), ch.recording.sample_rate_hz, o->segment);
        std::string text = "freq_hz,psd\n";
        for (std::size_t k = 0; k < s.psd.size(); ++k) {
            append_number(text, s.freq_hz[k]);
            text += ',';
            append_number(text, s.psd[k]);
            text += '\n';
        }
        emit(o->output, text);
        return 0;
    };
}

}   // namespace gp::cli
