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
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("allan",
        "Allan-family deviation of one column. Output CSV: tau_s,m,n,dev "
        "(with --ci also dev_lo,dev_hi,edf,alpha); dev is in the data's unit");
    add_input_options(*cmd, o->in, true, false);
    cmd->add_option("--kind", o->kind,
                    "rate: frequency-like samples (integrated to angle, x[i+1]=x[i]+y[i]*tau0); "
                    "angle: phase-like samples (default rate)")
        ->check(CLI::IsMember({"rate", "angle"}));
    cmd->add_option("--estimator", o->estimator, "adev, oadev (default), mdev, tdev, hdev, ohdev, totdev")
        ->check(CLI::IsMember({"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"}));
    cmd->add_option("--taus", o->taus,
                    "octave (m = 1,2,4,..., default), decade (1,2,4,10,20,40,...), all, or a list M1,M2,...");
    cmd->add_option("--per-decade", o->per_decade, "Log-spaced grid with this many taus per decade (overrides --taus)")
        ->check(positive_number());
    cmd->add_flag("--ci", o->ci,
                  "Add 1-sigma confidence bounds: noise identified by lag-1 autocorrelation, "
                  "Greenhall's EDF, chi-square bounds");
    cmd->add_option("--output,-o", o->output, "Output CSV file (default: standard output)");

    return [o]() {
        check_outputs(o->in, {{o->output, "--output"}});
        TauGridSpec spec;
        try {
            spec = parse_tau_grid(o->taus);
        } catch (const std::exception& e) {
            throw UsageError(std::string("--taus: ") + e.what());
        }
        if (o->per_decade > 0) spec.per_decade = o->per_decade;
        auto ch = load_channel(o->in);
        DeviationOptions opts;
        opts.estimator = *parse_estimator(o->estimator);
        opts.kind = o->kind == "angle" ? DataKind::Angle : DataKind::Rate;
        opts.tau0 = ch.recording.tau0();
        opts.confidence = o->ci;
        const auto& x = ch.samples();
        const std::size_t n_phase = opts.kind == DataKind::Rate ? x.size() + 1 : x.size();
        auto ms = make_tau_grid(spec, max_averaging_factor(opts.estimator, n_phase));
        auto curve = compute_deviation(x, ms, opts);
        if (curve.empty())
            throw InputError(o->in.input, "too few samples (" + std::to_string(x.size()) +
                                              ") for any averaging time of " + o->estimator);
        emit(o->output, deviation_csv(curve, o->ci));
        return 0;
    };
}

} // namespace gp::cli
