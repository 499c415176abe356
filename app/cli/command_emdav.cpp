// gyroprint-cli emdav: the full pipeline into a folder (av.csv, coefficients.csv, summary.json).
#include <filesystem>
#include <memory>

#include "analysis_options.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/file_set.hpp"
#include "gyroprint/io/results_writer.hpp"

namespace gp::cli {
namespace {
// Every file the folder's set can hold; summary.json, written last, marks a complete set.
constexpr const char* kSetFiles[] = {"av.csv", "coefficients.csv", "imfs.csv", "summary.json"};
}   // namespace

Runner add_emdav_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        AnalysisOptions analysis;
        std::string output;
        bool imfs = false;
        std::string results;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand(
        "emdav",
        "EMDAV: EMD, then the Allan variance of the original signal (level 0) and of every IMF "
        "(levels 1..K) on one tau grid, with per-level IEEE-952 coefficients. Writes "
        "DIR/av.csv (level,tau_s,m,n,avar,adev; avar in unit^2), DIR/coefficients.csv "
        "(level,mean_freq_hz,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,"
        "R_deg_per_h2; empty = not observable) and DIR/summary.json");
    add_input_options(*cmd, o->in, true, true);
    add_analysis_options(*cmd, o->analysis);
    cmd->add_flag("--imfs", o->imfs, "Also write DIR/imfs.csv (imf1..imfK,residue)");
    cmd->add_option(
        "--results", o->results,
        "Also write the whole analysis as a Gyroprint results HDF5 file (reopened by the "
        "GUI as a session; layout in docs/hdf5-layout.md)");
    cmd->add_option("--output,-o", o->output, "Output folder (created if missing)")->required();

    return [o]() {
        EmdavSettings s = make_emdav_settings(o->analysis);
        s.keep_imfs = o->imfs || !o->results.empty();
        const std::filesystem::path dir(o->output);
        std::vector<NamedOutput> outputs;
        for (const char* name : kSetFiles)
            outputs.push_back({(dir / name).string(), "--output " + o->output + ":"});
        if (!o->results.empty()) outputs.push_back({o->results, "--results"});
        check_outputs(o->in, outputs);
        auto ch = load_channel(o->in);
        // Too short a recording is bad data (exit 1, naming the file), not a usage error:
        // run_emdav's own check throws SettingsError, which main() maps to exit 2.
        constexpr std::size_t kMinEmdavSamples = 16;   // as checked by run_emdav
        if (ch.samples().size() < kMinEmdavSamples)
            throw InputError(o->in.input, "too few samples (" +
                                              std::to_string(ch.samples().size()) +
                                              ") for EMDAV: expected at least " +
                                              std::to_string(kMinEmdavSamples));
        auto r = run_emdav(ch.samples(), ch.recording.sample_rate_hz, ch.unit(), s);

        const std::string description = describe_settings(s);
        // One set: a failure or a signal while it is written leaves the previous run's files
        // as they were, and a run without --imfs removes the previous run's imfs.csv.
        const auto text = [](std::string t) {
            return [t = std::move(t)](std::ostream& out) {
                out.write(t.data(), std::streamsize(t.size()));
            };
        };
        std::vector<FileSetMember> set{{"av.csv", text(av_matrix_csv(r))},
                                       {"coefficients.csv", text(level_coefficients_csv(r))}};
        if (o->imfs)
            set.push_back(
                {"imfs.csv", [&](std::ostream& out) { write_imfs_csv(out, r.decomposition); }});
        set.push_back({"summary.json", text(emdav_summary_json(r, o->in.input, description))});
        write_file_set(o->output, set, {"imfs.csv"});
        if (!o->results.empty()) {
            // The settings in the schema every Gyroprint writer uses (docs/hdf5-layout.md).
            const std::string settings =
                results_settings_json({s, description, "gyroprint-cli " + std::string(version())});
            write_emdav_results(
                o->results, r,
                {o->in.input, ch.recording.label, ch.recording.channels.front().name, settings});
        }
        return 0;
    };
}

}   // namespace gp::cli
