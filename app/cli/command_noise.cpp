// gyroprint-cli noise: IEEE-952 coefficients of one column as JSON.
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"

namespace gp::cli {

Runner add_noise_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        std::string method = "fit";
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("noise",
        "IEEE Std 952 coefficients from the overlapping Allan deviation. Output JSON keys "
        "Q_arcsec, N_deg_per_sqrt_h, B_deg_per_h, K_deg_per_h_per_sqrt_h, R_deg_per_h2 "
        "(number, or null when not observable), method, sigma (1-sigma, same units), si");
    add_input_options(*cmd, o->in, true, true);
    cmd->add_option("--method", o->method,
                    "fit: weighted least squares of the five-term model (default); slope: the "
                    "standard read-off (N at 1 s, K at 3 s, B = floor/0.664, Q at sqrt 3, R at sqrt 2)")
        ->check(CLI::IsMember({"slope", "fit"}));
    cmd->add_option("--output,-o", o->output, "Output JSON file (default: standard output)");

    return [o]() {
        auto ch = load_channel(o->in);
        DeviationOptions opts;
        opts.estimator = Estimator::Oadev;
        opts.kind = DataKind::Rate;
        opts.tau0 = ch.recording.tau0();
        opts.confidence = true;
        const auto& x = ch.samples();
        TauGridSpec spec;
        spec.per_decade = 10;  // dense enough for the read-off lines and the fit
        auto ms = make_tau_grid(spec, max_averaging_factor(opts.estimator, x.size() + 1));
        auto curve = compute_deviation(x, ms, opts);
        if (curve.size() < 2)
            throw InputError(o->in.input, "too few samples (" + std::to_string(x.size()) +
                                              ") for an Allan deviation curve");
        const double k = to_rad_per_s(ch.unit());
        for (auto& p : curve) {
            p.dev *= k;
            p.dev_lo *= k;
            p.dev_hi *= k;
        }
        auto coeffs = estimate_noise(curve, *parse_noise_method(o->method));
        emit(o->output, noise_json(coeffs));
        return 0;
    };
}

} // namespace gp::cli
