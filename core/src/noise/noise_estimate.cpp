// estimate_noise: chooses the taus the noise model can describe, runs the selected method
// there, reads off the terms the fit cannot separate but the curve shows, and bounds the
// rest. The rules and their calibration: docs/noise-coefficients.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "noise/noise_detail.hpp"

namespace gp {

using namespace noise_detail;

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// Allan variance of a tone of amplitude a at frequency f, a^2 sin^4(pi f tau) / (pi f tau)^2,
// with sin^4 at its mean 3/8 where the tone's width blurs the phase (a peak a few hertz wide,
// as sensor resonances are, averages over the oscillation).
double tone_avar_envelope(const Tone& t, double tau) {
    const double x = std::numbers::pi * t.freq_hz * tau;
    // A pure tone's phase at tau is known while the frequency error (about a tenth of the
    // peak's width) keeps pi df tau small; past that only the mean is.
    const bool exact = x < std::numbers::pi / 2 || std::numbers::pi * 0.1 * t.width_hz * tau < 0.3;
    const double s = exact ? std::pow(std::sin(x), 4) : 0.375;
    return t.amplitude * t.amplitude * s / (x * x);
}

// Index of the first point from which the curve is free of the short-tau distortion of an
// internal filter. The five-term model's log-log slope never decreases with tau (a sum of
// power laws is log-convex); an averaging or low-pass filter on the white rate noise makes
// the shortest taus shallower than the -1/2 they converge to, so the curve's start is
// concave. When the first slope is shallower than -0.47 and the curve then falls to -0.49
// (before turning up by 0.15: another term), the range starts there; a filtered white
// noise's Allan variance is then within ~2 % of N^2/tau and converging as 1/tau. A curve
// that turns towards B first starts at its steepest point.
std::size_t filter_free_start(const std::vector<Pt>& pts, const Slopes& sl,
                              double& slope_at_start) {
    slope_at_start = std::numeric_limits<double>::quiet_NaN();
    if (pts.size() < 4 || !std::isfinite(sl.s[0])) return 0;
    slope_at_start = sl.s[0];
    if (!(sl.s[0] > -0.47)) return 0;
    double lowest = sl.s[0];
    std::size_t at = 0;
    for (std::size_t i = 1; i < pts.size() && std::isfinite(sl.s[i]); ++i) {
        if (sl.s[i] > lowest + 0.15) break;
        if (sl.s[i] < lowest) {
            lowest = sl.s[i];
            at = i;
        }
        if (sl.s[i] <= -0.49) return i;
    }
    // The next term (B) took over before the white slope was reached: start at the steepest
    // point of the initial descent (a fall of more than 0.05 is no model curve's).
    return sl.s[0] - lowest > 0.05 ? at : 0;
}

// The points the estimate uses: user limits, then the automatic exclusions.
std::vector<Pt> select_taus(const std::vector<Pt>& all, const NoiseOptions& o,
                            std::vector<std::string>& warnings) {
    std::vector<Pt> pts;
    for (const auto& p : all) {
        if (o.tau_min > 0 && p.tau < o.tau_min * (1 - 1e-12)) continue;
        if (o.tau_max > 0 && p.tau > o.tau_max * (1 + 1e-12)) continue;
        pts.push_back(p);
    }
    if (!o.auto_range || pts.size() < 4) return pts;

    // An internal filter distorts the shortest taus of the curve, so it is looked for first.
    const auto sl = local_slopes(pts);
    double s0 = 0;
    const std::size_t start = filter_free_start(pts, sl, s0);
    if (start > 0 && pts.size() - start >= 4) {
        warnings.push_back("taus below " + fmt("%.3g", pts[start].tau) +
                           " s left out: the curve there is shallower than what follows (slope " +
                           fmt("%.2f", s0) + " at " + fmt("%.3g", pts[0].tau) +
                           " s), as an internal averaging or low-pass filter" +
                           (o.tones.empty() ? std::string() : std::string(" or a tone")) +
                           " makes it");
        pts.erase(pts.begin(), pts.begin() + std::ptrdiff_t(start));
    }

    // Tones: every tau up to the last one where a tone's Allan variance exceeds tone_share
    // of the curve's is left out; when that would leave too few, the taus where the tones
    // carry more than half of it. The tones' Allan variance is then taken off the rest: it
    // falls as tau^-2, the quantization law, and would be fitted as a Q.
    auto tone_avar = [&](double tau) {
        double v = 0;
        for (const auto& t : o.tones)
            if (t.freq_hz > 0 && t.amplitude > 0) v += tone_avar_envelope(t, tau);
        return v;
    };
    std::size_t cut = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (tone_avar(pts[i].tau) > o.tone_share * pts[i].dev * pts[i].dev) cut = i + 1;
    if (cut == 0) return pts;
    const Tone& loudest =
        *std::max_element(o.tones.begin(), o.tones.end(),
                          [](const Tone& a, const Tone& b) { return a.amplitude < b.amplitude; });
    const std::string tone = fmt("%.4g", loudest.freq_hz) + " Hz tone";
    if (pts.size() - cut >= 4) {
        warnings.push_back("taus up to " + fmt("%.3g", pts[cut - 1].tau) + " s left out: the " +
                           tone + " dominates the Allan variance there");
        pts.erase(pts.begin(), pts.begin() + std::ptrdiff_t(cut));
    } else {
        const double last = pts[cut - 1].tau;
        std::vector<Pt> kept;
        for (const auto& p : pts)
            if (tone_avar(p.tau) <= 0.5 * p.dev * p.dev) kept.push_back(p);
        if (kept.size() >= 2) pts.swap(kept);
        warnings.push_back(
            "the " + tone + " dominates the Allan variance up to " + fmt("%.3g", last) +
            " s, nearly the whole curve: the coefficients rest on the taus where it carries less "
            "than half, with its share taken off; record longer for a clean estimate");
    }
    for (auto& p : pts) {
        const double v = p.dev * p.dev - tone_avar(p.tau);
        if (v > 0) p.dev = std::sqrt(v);
    }
    return pts;
}

// Taus where term j carries at least half of the reported model's variance (at least half
// its largest share, when it never reaches half).
void dominant_range(const std::vector<Pt>& pts, const NoiseCoefficients& c, int j,
                    Coefficient& out) {
    const auto& k = coef(c, j);
    if (!k.value) return;
    auto share = [&](double tau) {
        const double total = model_avar(c, tau);
        return total > 0 ? *k.value * *k.value * basis(j, tau) / total : 0.0;
    };
    double top = 0;
    for (const auto& p : pts) top = std::max(top, share(p.tau));
    const double need = std::min(0.5, 0.5 * top);
    out.tau_lo = out.tau_hi = 0;
    for (const auto& p : pts)
        if (share(p.tau) >= need) {
            if (out.tau_lo == 0) out.tau_lo = p.tau;
            out.tau_hi = p.tau;
        }
}

// 95 % one-sided upper bound of a point's deviation (var(ln dev) = 1/(2 edf)).
double dev_upper_95(const Pt& p, bool informative) {
    return informative ? p.dev * std::exp(1.6449 / std::sqrt(2.0 * p.edf)) : p.dev;
}

// A term the curve shows no region of: the largest coefficient whose term alone stays under
// the curve's upper bound at every tau used.
void bound_term(const std::vector<Pt>& pts, bool informative, int j, Coefficient& out) {
    double best = std::numeric_limits<double>::infinity();
    double at = 0;
    for (const auto& p : pts) {
        const double u = dev_upper_95(p, informative);
        const double b = std::sqrt(u * u / basis(j, p.tau));
        if (b < best) {
            best = b;
            at = p.tau;
        }
    }
    if (!std::isfinite(best) || !(best > 0)) return;
    out.upper_95 = best;
    out.tau_lo = out.tau_hi = at;
    out.note = "no region of the curve follows the " +
               std::string(noise_term_name(static_cast<NoiseTerm>(j))) +
               " slope; bounded by the curve at tau = " + fmt("%.3g", at) + " s";
}

// Bias instability at the curve's minimum. Where N^2/tau + b + K^2 tau/3 is lowest its N and K
// terms are equal whatever b is, so the flat share there is b = dev_min^2 - 2 N^2/tau_min,
// with N from its own region (short taus, many degrees of freedom). Reported when b exceeds
// z_bias times the minimum's own uncertainty (var(dev^2)/dev^4 = 2/edf; a dip of the
// realization lowers dev_min and so works against a false B). A curve still falling at its
// lowest point (N alone: b = -N^2/tau) or whose minimum is the N/K crossing (b ~ 0) fails;
// one that flattens to its end without K keeps b >= its floor - N^2/tau (conservative).
constexpr double kBiasMinimumZ = 2.0;

void bias_at_minimum(const std::vector<Pt>& pts, const NoiseCoefficients& c, std::size_t low,
                     Coefficient& out) {
    if (!c.N.value || low == 0) return;
    const Pt& p = pts[low];
    const double v = p.dev * p.dev;
    const double b = v - 2.0 * *c.N.value * *c.N.value / p.tau;
    const double sb = v * std::sqrt(2.0 / p.edf);
    if (!(b > kBiasMinimumZ * sb)) return;
    out.value = std::sqrt(b / kBiasVarFactor);
    out.sigma = sb / (2.0 * kBiasVarFactor * *out.value);
    out.tau_s = p.tau;
    out.tau_lo = out.tau_hi = p.tau;
    for (std::size_t i = low; i-- > 0 && pts[i].dev <= 1.1 * p.dev;) out.tau_lo = pts[i].tau;
    for (std::size_t i = low + 1; i < pts.size() && pts[i].dev <= 1.1 * p.dev; ++i)
        out.tau_hi = pts[i].tau;
    out.source = CoefficientSource::ReadOff;
    out.note = "read off the flat minimum: (min ADEV^2 - 2 N^2/tau) / (2 ln2/pi) at tau = " +
               fmt("%.3g", p.tau) + " s (min ADEV / 0.664 = " +
               fmt("%.4g", IeeeUnits::B_deg_per_h(p.dev / kBiasInstabilityFactor)) + " deg/h)";
}

}   // namespace

NoiseCoefficients estimate_noise(const std::vector<DeviationPoint>& curve, NoiseMethod method) {
    return estimate_noise(curve, method, NoiseOptions{});
}

NoiseCoefficients estimate_noise(const std::vector<DeviationPoint>& curve, NoiseMethod method,
                                 const NoiseOptions& options) {
    bool informative = false;
    std::vector<DeviationPoint> measured;
    const std::vector<DeviationPoint>* use = &curve;
    if (options.rate_abs_max > 0 && options.samples > 0) {
        for (const auto& p : curve)
            if (p.m > 0 && p.dev > rounding_floor(options, p.m)) measured.push_back(p);
        use = &measured;
    }
    const auto all = prepare(*use, informative);
    std::vector<std::string> warnings;
    const auto pts = select_taus(all, options, warnings);

    NoiseCoefficients c = method == NoiseMethod::Slope ? slope_method(pts, options)
                                                       : fit_method(pts, informative, options);
    c.warnings = std::move(warnings);
    if (!pts.empty()) {
        c.tau_lo = pts.front().tau;
        c.tau_hi = pts.back().tau;
    }
    const CoefficientSource own =
        method == NoiseMethod::Slope ? CoefficientSource::ReadOff : CoefficientSource::Fit;
    for (int j = 0; j < kTerms; ++j)
        if (coef(c, j).value) coef(c, j).source = own;

    // Lowest point among those of at least kMinAverages averages (the last taus of a curve
    // rest on a few differences and dip at random); all points when the count is unknown.
    constexpr double kMinAverages = 10;
    std::size_t low = pts.size();
    for (const auto& p : pts)
        if ((p.averages == 0 || p.averages >= kMinAverages) &&
            (low == pts.size() || p.dev < pts[low].dev))
            low = std::size_t(&p - pts.data());
    if (low < pts.size()) c.adev_min = CurveMinimum{pts[low].tau, pts[low].dev};

    // Terms the fit cannot separate from their neighbours but whose region the curve shows:
    // the IEEE 952 read-off of that region (a flat run over readoff_flat_ratio gives B).
    if (method == NoiseMethod::Fit)
        for (int j = 0; j < kTerms; ++j)
            if (coef(c, j).value) dominant_range(pts, c, j, coef(c, j));
    if (method == NoiseMethod::Fit && options.readoff) {
        NoiseOptions ro = options;
        ro.min_flat_ratio = options.readoff_flat_ratio;
        const NoiseCoefficients r = slope_method(pts, ro);
        for (int j = 0; j < kTerms; ++j) {
            auto& k = coef(c, j);
            if (k.value || !coef(r, j).value) continue;
            k = coef(r, j);
            k.source = CoefficientSource::ReadOff;
            k.note = "read off the curve: the fit does not separate this term from its neighbours";
        }
    }
    // Both methods: the flat minimum the standard read-off takes B from.
    if (options.readoff && !c.B.value && low < pts.size()) bias_at_minimum(pts, c, low, c.B);

    // Never report a non-finite or non-positive number: such a term is not observable.
    for (int j = 0; j < kTerms; ++j) {
        auto& k = coef(c, j);
        if (k.value && !(std::isfinite(*k.value) && *k.value > 0)) k = Coefficient{};
        if (k.sigma && !(std::isfinite(*k.sigma) && *k.sigma >= 0)) k.sigma.reset();
        if (!k.value) {
            k = Coefficient{};
            bound_term(pts, informative, j, k);
        }
    }

    return c;
}

}   // namespace gp
