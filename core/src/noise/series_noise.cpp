#include "gyroprint/noise/series_noise.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"

namespace gp {

NoiseOptions noise_options_for_series(std::span<const double> rate, RateUnit unit) {
    NoiseOptions o;
    double mx = 0;
    for (double v : rate)
        if (std::isfinite(v)) mx = std::max(mx, std::abs(v));
    o.rate_abs_max = mx * to_rad_per_s(unit);
    o.samples = rate.size();
    return o;
}

SeriesNoise analyse_series_noise(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                                 NoiseMethod method, const Progress* progress) {
    SeriesNoiseSettings s;
    s.method = method;
    return analyse_series_noise(rate, sample_rate_hz, unit, s, progress);
}

SeriesNoise analyse_series_noise(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                                 const SeriesNoiseSettings& settings, const Progress* progress) {
    if (settings.tau_min_s < 0 || settings.tau_max_s < 0 || !std::isfinite(settings.tau_min_s) ||
        !std::isfinite(settings.tau_max_s) ||
        (settings.tau_max_s > 0 && settings.tau_max_s <= settings.tau_min_s))
        throw SettingsError("the tau limits must be positive seconds with tau-min < tau-max");
    DeviationOptions opts;
    opts.estimator = Estimator::Oadev;
    opts.kind = DataKind::Rate;
    opts.tau0 = 1.0 / sample_rate_hz;
    opts.confidence = true;
    TauGridSpec spec;
    spec.per_decade = 10;   // dense enough for the read-off lines and the fit
    auto ms = make_tau_grid(spec, max_averaging_factor(opts.estimator, rate.size() + 1));
    SeriesNoise out;
    out.curve = compute_deviation(rate, ms, opts, progress);
    if (out.curve.size() < 2)
        throw SettingsError("too few samples (" + std::to_string(rate.size()) +
                            ") for an Allan deviation curve of at least two averaging times");
    std::vector<DeviationPoint> si = out.curve;
    const double k = to_rad_per_s(unit);
    for (auto& p : si) {
        p.dev *= k;
        p.dev_lo *= k;
        p.dev_hi *= k;
    }
    out.features = detect_sensor_features(rate, sample_rate_hz, unit);
    NoiseOptions o = noise_options_for_series(rate, unit);
    o.tau_min = settings.tau_min_s;
    o.tau_max = settings.tau_max_s;
    for (Tone t : out.features.tones) {
        t.amplitude *= k;
        o.tones.push_back(t);
    }
    std::size_t inside = 0;
    for (const auto& p : si)
        if ((o.tau_min == 0 || p.tau >= o.tau_min * (1 - 1e-12)) &&
            (o.tau_max == 0 || p.tau <= o.tau_max * (1 + 1e-12)))
            ++inside;
    if (inside < 2)
        throw SettingsError("the tau limits leave " + std::to_string(inside) +
                            " averaging time(s) of the curve; at least two are needed");
    out.coefficients = estimate_noise(si, settings.method, o);
    return out;
}

}   // namespace gp
