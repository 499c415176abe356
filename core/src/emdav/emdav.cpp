#include "gyroprint/emdav/emdav.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "gyroprint/common/error.hpp"
#include "gyroprint/emd/extrema.hpp"
#include "gyroprint/emdav/ridge.hpp"
#include "gyroprint/emdav/recommend_level.hpp"
#include "gyroprint/noise/series_noise.hpp"

namespace gp {
namespace {

double variance_of(std::span<const double> x) {
    if (x.size() < 2) return 0;
    double mean = std::accumulate(x.begin(), x.end(), 0.0) / double(x.size());
    double s = 0;
    for (double v : x) s += (v - mean) * (v - mean);
    return s / double(x.size() - 1);
}

// Mean frequency from zero crossings of the mean-removed series: each period has two.
double mean_frequency_hz(std::span<const double> x, double sample_rate_hz) {
    if (x.size() < 2) return 0;
    double mean = std::accumulate(x.begin(), x.end(), 0.0) / double(x.size());
    std::size_t crossings = 0;
    int prev = 0;
    for (double v : x) {
        double d = v - mean;
        int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
        if (s != 0) {
            if (prev != 0 && s != prev) ++crossings;
            prev = s;
        }
    }
    double duration = double(x.size()) / sample_rate_hz;
    return double(crossings) / (2.0 * duration);
}

// Everything one level needs, computed from its series alone (safe to run concurrently).
// `cancel` is checked per tau inside the deviation (a TOTDEV of 1e6 samples takes ~1 s);
// no progress is reported from here, the caller's stage fractions stay monotonic.
LevelResult analyse_level(int level, std::span<const double> series,
                          const std::vector<std::size_t>& ms, double sample_rate_hz, RateUnit unit,
                          const EmdavSettings& settings, const CancelToken* cancel) {
    LevelResult r;
    r.level = level;
    DeviationOptions opts;
    opts.estimator = settings.estimator;
    opts.kind = DataKind::Rate;
    opts.tau0 = 1.0 / sample_rate_hz;
    opts.confidence = (level == 0);   // error bars are shown for the original signal
    const Progress cancel_only{{}, cancel};
    r.curve = compute_deviation(series, ms, opts, cancel ? &cancel_only : nullptr);
    r.mean_freq_hz = mean_frequency_hz(series, sample_rate_hz);
    r.variance = variance_of(series);
    r.ridge_tau_s = find_ridge_tau(r.curve, level == 0 ? RidgeKind::Minimum : RidgeKind::Maximum);

    std::vector<DeviationPoint> si = r.curve;
    const double k = to_rad_per_s(unit);
    for (auto& p : si) {
        p.dev *= k;
        p.dev_lo *= k;
        p.dev_hi *= k;
    }
    if (level == 0) {
        // The original signal's coefficients are those of `gyroprint-cli noise` (dense OADEV
        // grid, sensor features, tone and filter taus left out), whatever the EMDAV grid.
        SeriesNoiseSettings ns;
        ns.method = settings.noise_method;
        ns.tau_min_s = settings.tau_min_s;
        ns.tau_max_s = settings.tau_max_s;
        SeriesNoise sn =
            analyse_series_noise(series, sample_rate_hz, unit, ns, cancel ? &cancel_only : nullptr);
        r.coefficients = std::move(sn.coefficients);
        r.features = std::move(sn.features);
        return r;
    }
    // An IMF is band-limited: below its band its AV rises as tau^2 (a smooth signal's
    // differences), which no noise term describes; its coefficients come from the taus
    // above the AV's peak only. The rounding floor of this series keeps numerical-noise AV
    // points (an all-but-empty IMF) from being read as a coefficient.
    NoiseOptions o = noise_options_for_series(series, unit);
    o.auto_range = false;
    double top = 0, top_tau = 0;
    for (const auto& p : r.curve)
        if (p.dev > top) {
            top = p.dev;
            top_tau = p.tau;
        }
    o.tau_min = r.ridge_tau_s ? *r.ridge_tau_s : top_tau;
    char at[32];
    std::snprintf(at, sizeof at, "%.3g", o.tau_min);
    r.coefficients = estimate_noise(si, settings.noise_method, o);
    r.coefficients.warnings.insert(
        r.coefficients.warnings.begin(),
        "IMF " + std::to_string(level) + ": coefficients from the taus above its band (tau >= " +
            at + " s, the AV peak); below it the AV is the band's rising edge, no noise law");
    return r;
}

}   // namespace

double EmdavResult::avar(std::size_t level, std::size_t tau_index) const {
    if (level >= levels.size() || tau_index >= ms.size())
        return std::numeric_limits<double>::quiet_NaN();
    const auto& curve = levels[level].curve;
    const std::size_t m = ms[tau_index];
    // Curves share the grid; a level may lack trailing taus, so match by m.
    if (tau_index < curve.size() && curve[tau_index].m == m)
        return curve[tau_index].dev * curve[tau_index].dev;
    for (const auto& p : curve)
        if (p.m == m) return p.dev * p.dev;
    return std::numeric_limits<double>::quiet_NaN();
}

EmdavResult run_emdav(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                      const EmdavSettings& settings, const Progress* progress) {
    const auto start = std::chrono::steady_clock::now();
    if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz))
        throw SettingsError("sample rate must be a positive number of Hz");
    if (rate.size() < 16)
        throw SettingsError("EMDAV needs at least 16 samples, got " + std::to_string(rate.size()));
    for (std::size_t i = 0; i < rate.size(); ++i)
        if (!std::isfinite(rate[i]))
            throw SettingsError("sample " + std::to_string(i) + " is not a finite number");

    const CancelToken* cancel = progress ? progress->cancel : nullptr;
    EmdavResult result;
    result.sample_rate_hz = sample_rate_hz;
    result.unit = unit;
    const std::size_t max_m = max_averaging_factor(settings.estimator, rate.size() + 1);
    result.ms = make_tau_grid(settings.taus, max_m);
    if (result.ms.empty()) throw SettingsError("no averaging time of the tau grid fits the data");
    for (auto m : result.ms) result.taus.push_back(double(m) / sample_rate_hz);

    report(progress, "Allan variance of the original signal", 0.0);
    result.levels.push_back(
        analyse_level(0, rate, result.ms, sample_rate_hz, unit, settings, cancel));
    check_cancel(progress);

    // Sub-progress for the decomposition: EMD reports its own fraction.
    Progress emd_progress;
    if (progress) {
        emd_progress.cancel = progress->cancel;
        emd_progress.report = [progress](std::string_view stage, double f) {
            progress->update(stage, f);
        };
    }
    const Progress* emd_p = progress ? &emd_progress : nullptr;

    if (settings.method == EmdMethod::Emd) {
        // Each IMF's Allan variance is computed as it is extracted, so the IMFs need not be kept:
        // the analysis of IMF k runs as a task while the EMD sifts IMF k+1 (one IMF copy in
        // flight, so memory stays O(N)); results are stored by level, independent of timing.
        std::vector<LevelResult> levels;
        std::vector<double> pending;
        tbb::task_group tg;
        auto sink = [&](int level, std::span<const double> imf) {
            check_cancel(progress);
            tg.wait();   // the previous level is done: its copy can be reused
            pending.assign(imf.begin(), imf.end());
            levels.emplace_back();
            LevelResult* slot = &levels.back();
            tg.run([&, slot, level] {
                *slot = analyse_level(level, pending, result.ms, sample_rate_hz, unit, settings,
                                      cancel);
            });
        };
        try {
            result.decomposition = emd(rate, settings.emd, emd_p, sink, settings.keep_imfs);
        } catch (...) {
            tg.cancel();
            tg.wait();
            throw;
        }
        tg.wait();
        for (auto& l : levels) result.levels.push_back(std::move(l));
    } else {
        result.decomposition = settings.method == EmdMethod::Eemd
                                   ? eemd(rate, settings.emd, settings.ensemble, emd_p)
                                   : ceemdan(rate, settings.emd, settings.ensemble, emd_p);
        const auto& imfs = result.decomposition.imfs;
        std::vector<LevelResult> levels(imfs.size());
        report(progress, "Allan variance of the IMFs", 0.0);
        tbb::parallel_for(std::size_t(0), imfs.size(), [&](std::size_t k) {
            check_cancel(progress);
            levels[k] = analyse_level(int(k) + 1, imfs[k], result.ms, sample_rate_hz, unit,
                                      settings, cancel);
        });
        for (auto& l : levels) result.levels.push_back(std::move(l));
        if (!settings.keep_imfs) result.decomposition.imfs.clear();
    }
    check_cancel(progress);

    auto rec = recommend_denoising_level(result.levels);
    result.recommended_level = rec.level;
    result.recommendation_criterion = rec.criterion;
    report(progress, "Done", 1.0);
    result.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

std::vector<double> denoised_signal(const EmdavResult& r, int from_level) {
    const auto& d = r.decomposition;
    if (d.imfs.empty() && d.imf_count() > 0)
        throw SettingsError(
            "the IMFs were not kept; rerun with keep_imfs to build the denoised signal");
    if (from_level < 1) from_level = 1;
    std::vector<double> out = d.residue;
    for (std::size_t k = std::size_t(from_level - 1); k < d.imfs.size(); ++k)
        for (std::size_t i = 0; i < out.size(); ++i) out[i] += d.imfs[k][i];
    return out;
}

}   // namespace gp
