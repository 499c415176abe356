#include "session/surface_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "session/display_units.hpp"

namespace gp::ui {

static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SurfaceGrid surfaceFromResult(const EmdavResult& r, DisplayUnits u) {
    SurfaceGrid g;
    const double f = inputToDisplay(r.unit, u);
    const double f2 = f * f;
    g.levels = int(r.levels.size());
    for (double t : r.taus) g.log10_tau.push_back(std::log10(t));
    g.log10_avar.assign(std::size_t(g.levels) * r.taus.size(), kNaN);
    for (int l = 0; l < g.levels; ++l) {
        for (std::size_t t = 0; t < r.taus.size(); ++t) {
            double v = r.avar(std::size_t(l), t);
            if (std::isfinite(v) && v > 0)
                g.log10_avar[std::size_t(l) * r.taus.size() + t] = std::log10(v * f2);
        }
        if (r.levels[l].ridge_tau_s && *r.levels[l].ridge_tau_s > 0)
            g.ridge.emplace_back(l, std::log10(*r.levels[l].ridge_tau_s));
    }
    g.unit = QStringLiteral("(%1)²").arg(rateUnitName(u));
    return g;
}

static double interpolate(const SurfaceGrid& g, int level, double x) {
    const auto& xs = g.log10_tau;
    if (xs.empty()) return kNaN;
    if (x < xs.front() - 1e-9 || x > xs.back() + 1e-9) return kNaN;
    auto it = std::lower_bound(xs.begin(), xs.end(), x - 1e-9);
    std::size_t i = std::size_t(it - xs.begin());
    if (i < xs.size() && std::abs(xs[i] - x) < 1e-9) return g.at(level, i);
    if (i == 0 || i >= xs.size()) return kNaN;
    double y0 = g.at(level, i - 1), y1 = g.at(level, i);
    double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
    return y0 + w * (y1 - y0);   // NaN propagates
}

SurfaceGrid differenceSurface(const SurfaceGrid& a, const SurfaceGrid& b) {
    SurfaceGrid d;
    d.diverging = true;
    d.levels = std::min(a.levels, b.levels);
    d.log10_tau = a.log10_tau;
    d.log10_avar.assign(std::size_t(d.levels) * d.log10_tau.size(), kNaN);
    for (int l = 0; l < d.levels; ++l)
        for (std::size_t t = 0; t < d.log10_tau.size(); ++t)
            d.log10_avar[std::size_t(l) * d.log10_tau.size() + t] =
                a.at(l, t) - interpolate(b, l, d.log10_tau[t]);
    d.unit = QStringLiteral("ratio");
    return d;
}

std::pair<double, double> finiteRange(const SurfaceGrid& g) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : g.log10_avar)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (lo > hi) return {kNaN, kNaN};
    return {lo, hi};
}

std::vector<double> noiseShares(const LevelResult& level) {
    const auto& c = level.coefficients;
    auto val = [](const Coefficient& k) {
        return k.value && std::isfinite(*k.value) ? *k.value : 0.0;
    };
    const double Q = val(c.Q), N = val(c.N), B = val(c.B), K = val(c.K), R = val(c.R);
    std::vector<double> share(kTermCount, 0.0);
    int count = 0;
    for (const auto& p : level.curve) {
        const double tau = p.tau;
        if (!(tau > 0) || !(p.dev > 0)) continue;
        double terms[kTermCount] = {3 * Q * Q / (tau * tau), N * N / tau,
                                    2 * std::numbers::ln2 / std::numbers::pi * B * B,
                                    K * K * tau / 3, R * R * tau * tau / 2};
        double total = 0;
        for (double t : terms) total += t;
        if (!(total > 0) || !std::isfinite(total)) continue;
        for (int i = 0; i < kTermCount; ++i) share[i] += terms[i] / total;
        ++count;
    }
    if (count == 0) return {};
    for (double& s : share) s /= count;
    return share;
}

}   // namespace gp::ui
