#include "analysis_options.hpp"
#include "number_checks.hpp"

#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"

namespace gp::cli {

void add_analysis_options(CLI::App& cmd, AnalysisOptions& o) {
    add_emd_options(cmd, o.emd);
    cmd.add_option("--estimator", o.estimator, "Allan estimator for every level (default oadev)")
        ->check(CLI::IsMember({"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"}));
    cmd.add_option("--taus", o.taus,
                   "Tau grid: octave (default), decade, all, per-decade:N, or M1,M2,...");
    cmd.add_option("--coefficients", o.coefficients, "Coefficient method: fit (default) or slope")
        ->check(CLI::IsMember({"slope", "fit"}));
    cmd.add_option("--tau-min", o.tau_min,
                   "Shortest averaging time (s) level 0's coefficients may use (default: chosen "
                   "from the curve)")
        ->check(positive_number());
    cmd.add_option("--tau-max", o.tau_max,
                   "Longest averaging time (s) level 0's coefficients may use")
        ->check(positive_number());
}

EmdavSettings make_emdav_settings(const AnalysisOptions& o) {
    EmdavSettings s;
    s.method = make_emd_method(o.emd);
    s.emd = make_emd_settings(o.emd);
    s.ensemble = make_ensemble_settings(o.emd);
    s.estimator = *parse_estimator(o.estimator);
    try {
        s.taus = parse_tau_grid(o.taus);
    } catch (const std::exception& e) { throw UsageError(std::string("--taus: ") + e.what()); }
    s.noise_method = *parse_noise_method(o.coefficients);
    if (o.tau_min > 0 && o.tau_max > 0 && o.tau_max <= o.tau_min)
        throw UsageError("--tau-max must be larger than --tau-min");
    s.tau_min_s = o.tau_min;
    s.tau_max_s = o.tau_max;
    return s;
}

}   // namespace gp::cli
