// gyroprint-cli emdav: the full pipeline into a folder (av.csv, coefficients.csv, summary.json).
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/results_writer.hpp"

namespace gp::cli {

Runner add_emdav_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        EmdOptions emd;
        std::string estimator = "oadev";
        std::string taus = "octave";
        std::string method = "fit";
        std::string output;
        bool imfs = false;
        std::string results;
        double tau_min = 0, tau_max = 0;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("emdav",
        "EMDAV: EMD, then the Allan variance of the original signal (level 0) and of every IMF "
        "(levels 1..K) on one tau grid, with per-level IEEE-952 coefficients. Writes "
        "DIR/av.csv (level,tau_s,m,n,avar,adev; avar in unit^2), DIR/coefficients.csv "
        "(level,mean_freq_hz,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,"
        "R_deg_per_h2; empty = not observable) and DIR/summary.json");
    add_input_options(*cmd, o->in, true, true);
    add_emd_options(*cmd, o->emd);
    cmd->add_option("--estimator", o->estimator, "Allan estimator for every level (default oadev)")
        ->check(CLI::IsMember({"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"}));
    cmd->add_option("--taus", o->taus, "Tau grid: octave (default), decade, all, or M1,M2,...");
    cmd->add_option("--coefficients", o->method, "Coefficient method: fit (default) or slope")
        ->check(CLI::IsMember({"slope", "fit"}));
    cmd->add_option("--tau-min", o->tau_min,
                    "Shortest averaging time (s) level 0's coefficients may use (default: chosen from the curve)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--tau-max", o->tau_max, "Longest averaging time (s) level 0's coefficients may use")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--imfs", o->imfs, "Also write DIR/imfs.csv (imf1..imfK,residue)");
    cmd->add_option("--results", o->results,
                    "Also write the whole analysis as a Gyroprint results HDF5 file (reopened by the "
                    "GUI as a session; layout in docs/hdf5-layout.md)");
    cmd->add_option("--output,-o", o->output, "Output folder (created if missing)")->required();

    return [o]() {
        EmdavSettings s;
        s.method = make_emd_method(o->emd);
        s.emd = make_emd_settings(o->emd);
        s.ensemble = make_ensemble_settings(o->emd);
        s.estimator = *parse_estimator(o->estimator);
        try {
            s.taus = parse_tau_grid(o->taus);
        } catch (const std::exception& e) {
            throw UsageError(std::string("--taus: ") + e.what());
        }
        s.noise_method = *parse_noise_method(o->method);
        if (o->tau_min > 0 && o->tau_max > 0 && o->tau_max <= o->tau_min)
            throw UsageError("--tau-max must be larger than --tau-min");
        s.tau_min_s = o->tau_min;
        s.tau_max_s = o->tau_max;
        s.keep_imfs = o->imfs || !o->results.empty();
        auto ch = load_channel(o->in);
        // Too short a recording is bad data (exit 1, naming the file), not a usage error:
        // run_emdav's own check throws SettingsError, which main() maps to exit 2.
        constexpr std::size_t kMinEmdavSamples = 16;  // as checked by run_emdav
        if (ch.samples().size() < kMinEmdavSamples)
            throw InputError(o->in.input, "too few samples (" + std::to_string(ch.samples().size()) +
                                              ") for EMDAV: expected at least " +
                                              std::to_string(kMinEmdavSamples));
        auto r = run_emdav(ch.samples(), ch.recording.sample_rate_hz, ch.unit(), s);

        std::error_code ec;
        std::filesystem::create_directories(o->output, ec);
        if (ec) throw InputError(o->output, "cannot create the output folder: " + ec.message());
        const std::filesystem::path dir(o->output);
        write_text_atomically((dir / "av.csv").string(), av_matrix_csv(r));
        write_text_atomically((dir / "coefficients.csv").string(), level_coefficients_csv(r));
        std::string description = std::string(estimator_name(s.estimator)) + ", taus " + o->taus +
                                  ", " + s.emd.describe();
        write_text_atomically((dir / "summary.json").string(),
                              emdav_summary_json(r, o->in.input, description));
        if (o->imfs) write_imfs_csv((dir / "imfs.csv").string(), r.decomposition);
        if (!o->results.empty()) {
            // The settings in the schema every Gyroprint writer uses (docs/hdf5-layout.md).
            const std::string settings =
                results_settings_json({s, description, "gyroprint-cli " + std::string(version())});
            write_emdav_results(o->results, r,
                                {o->in.input, ch.recording.label, ch.recording.channels.front().name, settings});
        }
        return 0;
    };
}

} // namespace gp::cli
