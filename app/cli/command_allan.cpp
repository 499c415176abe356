// gyroprint-cli allan: one Allan-family deviation curve as CSV.
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/io/results_writer.hpp"

namespace gp::cli {

Runner add_allan_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        std::string kind = "rate";
        std::string estimator = "oadev";
        std::string taus = "octave";
        int per_decade = 0;
        bool ci = false;
        bool bias = false;
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd =
        app.add_subcommand("allan",
                           "Allan-family deviation of one column. Output CSV: tau_s,m,n,dev "
                           "(with --ci also dev_lo,dev_hi,edf,alpha); dev is in the data's unit");
    add_input_options(*cmd, o->in, true, false);
    cmd->add_option("--kind", o->kind,
                    "rate: frequency-like samples (integrated to angle, x[i+1]=x[i]+y[i]*tau0); "
                    "angle: phase-like samples (default rate)")
        ->check(CLI::IsMember({"rate", "angle"}));
    cmd->add_option(
           "--estimator", o->estimator,
           "adev, oadev (default), mdev, tdev, hdev, ohdev, totdev, mtotdev, ttotdev, htotdev, "
           "theo1, theoh. theo1: even m only, tau_s = m*tau0 (as Stable32 and allantools list it; "
           "the Allan-equivalent 0.75*m*tau0 reaches 75 % of the record); theoh: oadev below 10 % "
           "of the record, bias-removed theo1 beyond")
        ->check(CLI::IsMember({"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev",
                               "mtotdev", "ttotdev", "htotdev", "theo1", "theoh"}));
    cmd->add_option(
        "--taus", o->taus,
        "octave (m = 1,2,4,..., default), decade (1,2,4,10,20,40,...), all, or a list M1,M2,...");
    cmd->add_option("--per-decade", o->per_decade,
                    "Log-spaced grid with this many taus per decade (overrides --taus)")
        ->check(positive_number());
    cmd->add_flag("--ci", o->ci,
                  "Add 1-sigma confidence bounds: noise identified by lag-1 autocorrelation, "
                  "Greenhall's EDF, chi-square bounds");
    cmd->add_flag(
        "--bias-correction", o->bias,
        "mtotdev, ttotdev, htotdev, theo1: divide by the SP 1065 bias of the noise type "
        "identified at each tau (default: uncorrected, as SP 1065 and Stable32 tabulate them)");
    cmd->add_option("--output,-o", o->output, "Output CSV file (default: standard output)");

    return [o]() {
        check_outputs(o->in, {{o->output, "--output"}});
        TauGridSpec spec;
        try {
            spec = parse_tau_grid(o->taus);
        } catch (const std::exception& e) { throw UsageError(std::string("--taus: ") + e.what()); }
        if (o->per_decade > 0) spec.per_decade = o->per_decade;
        auto ch = load_channel(o->in);
        DeviationOptions opts;
        opts.estimator = *parse_estimator(o->estimator);
        opts.kind = o->kind == "angle" ? DataKind::Angle : DataKind::Rate;
        opts.tau0 = ch.recording.tau0();
        opts.confidence = o->ci;
        opts.bias_correction = o->bias;
        const auto& x = ch.samples();
        const std::size_t n_phase = opts.kind == DataKind::Rate ? x.size() + 1 : x.size();
        auto ms = make_tau_grid(spec, max_averaging_factor(opts.estimator, n_phase));
        auto curve = compute_deviation(x, ms, opts);
        if (curve.empty()) {
            std::string why = "too few samples (" + std::to_string(x.size()) +
                              ") for any averaging time of " + o->estimator;
            if (opts.estimator == Estimator::Theo1)
                why +=
                    " (theo1 needs an even m with 2 <= m <= N-1 among the --taus, N phase points)";
            else if (opts.estimator == Estimator::Theoh)
                why +=
                    " (theoh needs at least 11 phase points for its Allan part, 90 for its Theo "
                    "part)";
            throw InputError(o->in.input, why);
        }
        emit(o->output, deviation_csv(curve, o->ci));
        return 0;
    };
}

}   // namespace gp::cli
