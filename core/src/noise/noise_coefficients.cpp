// IEEE Std 952 noise coefficients from an Allan deviation curve: slope read-off and
// weighted non-negative least-squares fit of the five-term model. See
// docs/noise-coefficients.md for the rules implemented here.
#include "gyroprint/noise/noise_coefficients.hpp"

#include <Eigen/Dense>

#include "noise/noise_detail.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

namespace gp {

namespace noise_detail {

// Valid points sorted by tau, each with an equivalent number of degrees of freedom:
// the curve's EDF when given; else from a confidence interval (half width taken as the
// 1-sigma uncertainty of dev: var(ln dev) = 1/(2 edf)); else n/m (roughly the number of
// independent non-overlapped differences), or n when m is unknown. `informative` is false
// when no point carried any of these (all edf = 1: relative weights only).
std::vector<Pt> prepare(const std::vector<DeviationPoint>& curve, bool& informative) {
    std::vector<Pt> pts;
    informative = false;
    for (const auto& p : curve) {
        if (!(p.tau > 0) || !(p.dev > 0) || !std::isfinite(p.tau) || !std::isfinite(p.dev))
            continue;
        Pt q{p.tau, p.dev, 1.0, p.m > 0 && p.n > 0 ? double(p.n + 2 * p.m) / double(p.m) : 0.0};
        if (p.edf > 0 && std::isfinite(p.edf)) {
            q.edf = p.edf;
            informative = true;
        } else if (p.dev_hi > p.dev_lo && p.dev_lo > 0 && std::isfinite(p.dev_hi)) {
            const double h = 0.5 * (p.dev_hi - p.dev_lo);
            q.edf = std::max(0.5, p.dev * p.dev / (2.0 * h * h));
            informative = true;
        } else if (p.n > 0) {
            q.edf = p.m > 0 ? std::max(1.0, double(p.n) / double(p.m)) : double(p.n);
            informative = true;
        }
        pts.push_back(q);
    }
    std::sort(pts.begin(), pts.end(), [](const Pt& a, const Pt& b) { return a.tau < b.tau; });
    // Duplicate taus: keep the first.
    pts.erase(std::unique(pts.begin(), pts.end(),
                          [](const Pt& a, const Pt& b) { return a.tau == b.tau; }),
              pts.end());
    // The EDF of an Allan deviation falls with tau for every power-law noise (and from a
    // steeper to a flatter noise type as tau grows), so it is made non-increasing: a point
    // whose noise type was misidentified (white PM, alpha 1..2, at one tau inside a white FM
    // region: tens of times the EDF of its neighbours, seen in tst_noise_montecarlo) must not
    // outweigh its neighbours and bend the fit.
    for (std::size_t i = 1; i < pts.size(); ++i) pts[i].edf = std::min(pts[i].edf, pts[i - 1].edf);
    return pts;
}

// ---------------------------------------------------------------- slope method

// Local log-log slope at each point: least-squares slope over the points within a factor
// 2 in tau (at least the immediate neighbours), and its statistical uncertainty from the
// points' EDF (var(ln dev) = 1/(2 edf), points treated as independent).

Slopes local_slopes(const std::vector<Pt>& pts) {
    const std::size_t n = pts.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Slopes out{std::vector<double>(n, nan), std::vector<double>(n, nan)};
    std::vector<double> lt(n), ld(n);
    for (std::size_t i = 0; i < n; ++i) {
        lt[i] = std::log(pts[i].tau);
        ld[i] = std::log(pts[i].dev);
    }
    if (n < 2) return out;
    const double win = std::log(2.0) * (1 + 1e-9);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t lo = i, hi = i;
        while (lo > 0 && lt[i] - lt[lo - 1] <= win) --lo;
        while (hi + 1 < n && lt[hi + 1] - lt[i] <= win) ++hi;
        if (lo == i && i > 0) lo = i - 1;
        if (hi == i && i + 1 < n) hi = i + 1;
        double mx = 0, my = 0;
        const double k = double(hi - lo + 1);
        for (std::size_t j = lo; j <= hi; ++j) {
            mx += lt[j];
            my += ld[j];
        }
        mx /= k;
        my /= k;
        double sxy = 0, sxx = 0, sv = 0;
        for (std::size_t j = lo; j <= hi; ++j) {
            sxy += (lt[j] - mx) * (ld[j] - my);
            sxx += (lt[j] - mx) * (lt[j] - mx);
            sv += (lt[j] - mx) * (lt[j] - mx) / (2.0 * pts[j].edf);
        }
        if (sxx > 0) {
            out.s[i] = sxy / sxx;
            out.sigma[i] = std::sqrt(sv) / sxx;
        }
    }
    return out;
}

// Points per octave of tau (1 on an octave grid, 3.01 at 10 per decade): Allan deviations
// at taus closer than a factor ~2 share most of their data, so the points are far from
// independent; see correlation_factor.
double points_per_octave(const std::vector<Pt>& pts) {
    if (pts.size() < 2) return 1.0;
    const double octaves = std::log2(pts.back().tau / pts.front().tau);
    return octaves > 0 ? std::max(1.0, double(pts.size() - 1) / octaves) : 1.0;
}

// Variance inflation of everything computed as if the points were independent (the
// fit's covariance and chi-square differences, the slope method's uncertainties):
// octave_correlation x points per octave. Calibrated by tst_noise_montecarlo (the spread
// of the estimates against the reported sigma); docs/noise-coefficients.md.
double correlation_factor(const std::vector<Pt>& pts, const NoiseOptions& o) {
    return std::max(1.0, o.octave_correlation * points_per_octave(pts));
}

struct Run {
    std::size_t first = 0, last = 0;   // inclusive
};

// Maximal runs of consecutive points whose local slope is within tol of `target`, (for Q,
// N, B) known to within max_slope_sigma (the slope's 1-sigma, correlation-inflated by slope_corr in
// variance: a slope that cannot tell the term from its neighbours, 0.5 away, at 2 sigma
// identifies nothing), and which span at least min_ratio in tau.
std::vector<Run> slope_runs(const std::vector<Pt>& pts, const Slopes& sl, double target,
                            const NoiseOptions& o, double min_ratio, double slope_corr) {
    std::vector<Run> runs;
    const std::size_t n = pts.size();
    // K and R live at the long-tau end, where every slope is uncertain (and a ramp is
    // deterministic): for them the region rules alone decide (the gate cost R's region in
    // 3 of 4 N + R records of the sweep without removing any false positive).
    const bool gate = target <= 0;
    auto in_band = [&](std::size_t i) {
        return std::abs(sl.s[i] - target) <= o.slope_tolerance &&
               (!gate || sl.sigma[i] * std::sqrt(slope_corr) <= o.max_slope_sigma);
    };
    std::size_t i = 0;
    while (i < n) {
        if (!in_band(i)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < n && in_band(j + 1)) ++j;
        if (pts[j].tau / pts[i].tau >= min_ratio * (1 - 1e-9)) runs.push_back({i, j});
        i = j + 1;
    }
    return runs;
}

// Floor of the slope scale used to weight points by their closeness to the term's slope:
// on clean curves, points where another term still shifts the slope by more than a few
// thousandths barely count, so the read-off is not biased by the neighbouring term.
constexpr double kSlopeWeightFloor = 0.003;

void slope_power_term(const std::vector<Pt>& pts, const Slopes& sl, int j, const NoiseOptions& o,
                      double corr, Coefficient& out) {
    const double s0 = kSlope[j];
    const auto runs = slope_runs(pts, sl, s0, o, o.min_region_ratio, corr);
    if (runs.empty()) return;
    // Weight of each point: its EDF times a Gaussian closeness of its local slope to the
    // term's slope, on the scale of the slope's own noise (at least kSlopeWeightFloor),
    // so the fixed-slope line is anchored where the term dominates.
    auto closeness = [&](std::size_t i) {
        const double scale =
            std::max(kSlopeWeightFloor, std::isfinite(sl.sigma[i]) ? sl.sigma[i] : 0.0);
        const double d = (sl.s[i] - s0) / scale;
        return d * d;
    };
    const Run* best = nullptr;
    double best_w = -1, d2_min = 0;
    for (const auto& r : runs) {
        double w = 0;
        double dmin = std::numeric_limits<double>::infinity();
        for (std::size_t i = r.first; i <= r.last; ++i) dmin = std::min(dmin, closeness(i));
        for (std::size_t i = r.first; i <= r.last; ++i)
            w += pts[i].edf * std::exp(-0.5 * (closeness(i) - dmin)) *
                 std::exp(-0.5 * std::min(dmin, 50.0));
        if (w > best_w) {
            best_w = w;
            best = &r;
            d2_min = dmin;
        }
    }
    double sw = 0, swy = 0, sw2v = 0;
    for (std::size_t i = best->first; i <= best->last; ++i) {
        const double w = pts[i].edf * std::exp(-0.5 * (closeness(i) - d2_min));
        const double y = std::log(pts[i].dev) - s0 * std::log(pts[i].tau);
        sw += w;
        swy += w * y;
        sw2v += w * w / (2.0 * pts[i].edf);   // var(ln dev) = 1/(2 edf)
    }
    const double a = swy / sw;
    const double value = std::exp(a + s0 * std::log(kRefTau[j]));
    out.value = value;
    out.sigma = value * std::sqrt(sw2v * corr) / sw;   // correlated points: inflated
    out.tau_s = kRefTau[j];
    out.tau_lo = pts[best->first].tau;
    out.tau_hi = pts[best->last].tau;
}

void slope_bias_term(const std::vector<Pt>& pts, const Slopes& sl, const NoiseOptions& o,
                     double corr, Coefficient& out) {
    const auto runs = slope_runs(pts, sl, 0.0, o, o.min_flat_ratio, corr);
    std::size_t best = pts.size();
    const Run* in = nullptr;
    for (const auto& r : runs)
        for (std::size_t i = r.first; i <= r.last; ++i)
            if (best == pts.size() || pts[i].dev < pts[best].dev) {
                best = i;
                in = &r;
            }
    if (best == pts.size()) return;
    out.tau_lo = pts[in->first].tau;
    out.tau_hi = pts[in->last].tau;
    out.value = pts[best].dev / kBiasInstabilityFactor;
    out.sigma = *out.value / std::sqrt(2.0 * pts[best].edf);
    out.tau_s = pts[best].tau;
}

NoiseCoefficients slope_method(const std::vector<Pt>& pts, const NoiseOptions& o) {
    NoiseCoefficients c;
    c.method = NoiseMethod::Slope;
    if (pts.size() < 2) return c;
    const auto slope = local_slopes(pts);
    const double corr = correlation_factor(pts, o);
    for (int j = 0; j < kTerms; ++j) {
        if (j == 2)
            slope_bias_term(pts, slope, o, corr, c.B);
        else
            slope_power_term(pts, slope, j, o, corr, coef(c, j));
    }
    return c;
}

// ---------------------------------------------------------------- fit method

// Lawson-Hanson active-set NNLS: min ||A x - b||, x >= 0. Returns x and the passive set.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                     std::vector<bool>& passive) {
    const Eigen::Index n = A.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    passive.assign(std::size_t(n), false);
    const double tol = 1e-12 * std::max(1.0, (A.transpose() * b).cwiseAbs().maxCoeff());

    auto solve_passive = [&](Eigen::VectorXd& z) {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[std::size_t(j)]) idx.push_back(j);
        Eigen::MatrixXd Ap(A.rows(), Eigen::Index(idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k) Ap.col(Eigen::Index(k)) = A.col(idx[k]);
        Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
        z.setZero(n);
        for (std::size_t k = 0; k < idx.size(); ++k) z(idx[k]) = zp(Eigen::Index(k));
    };

    for (int outer = 0; outer < 3 * n + 10; ++outer) {
        Eigen::VectorXd w = A.transpose() * (b - A * x);
        Eigen::Index jmax = -1;
        double wmax = tol;
        for (Eigen::Index j = 0; j < n; ++j)
            if (!passive[std::size_t(j)] && w(j) > wmax) {
                wmax = w(j);
                jmax = j;
            }
        if (jmax < 0) break;
        passive[std::size_t(jmax)] = true;
        for (int inner = 0; inner < 3 * n + 10; ++inner) {
            Eigen::VectorXd z;
            solve_passive(z);
            bool feasible = true;
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[std::size_t(j)] && z(j) <= 0) feasible = false;
            if (feasible) {
                x = z;
                break;
            }
            double alpha = 1.0;
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[std::size_t(j)] && z(j) <= 0)
                    alpha = std::min(alpha, x(j) / (x(j) - z(j)));
            x += alpha * (z - x);
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[std::size_t(j)] && x(j) <= tol * 1e-3) {
                    passive[std::size_t(j)] = false;
                    x(j) = 0;
                }
        }
    }
    return x;
}

// Weighted NNLS of the model on sigma^2 with the terms in `use`; weights
// w_i = edf_i / (2 v_i^2) (inverse of var(sigma^2) = 2 sigma^4 / edf), v_i the current
// variance estimate (data first, then the fitted model: iteratively reweighted).
FitResult fit_once(const std::vector<Pt>& pts, const std::array<bool, kTerms>& use,
                   bool informative) {
    FitResult r;
    r.sx.fill(std::numeric_limits<double>::quiet_NaN());
    std::vector<int> cols;
    for (int j = 0; j < kTerms; ++j)
        if (use[std::size_t(j)]) cols.push_back(j);
    const Eigen::Index m = Eigen::Index(pts.size()), k = Eigen::Index(cols.size());
    if (k == 0 || m == 0) return r;

    std::vector<double> v(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) v[i] = pts[i].dev * pts[i].dev;

    Eigen::VectorXd y, scale;
    Eigen::MatrixXd An;
    Eigen::VectorXd bw(m);
    std::vector<bool> passive;
    for (int pass = 0; pass < 4; ++pass) {
        Eigen::MatrixXd Aw(m, k);
        for (Eigen::Index i = 0; i < m; ++i) {
            const auto& p = pts[std::size_t(i)];
            const double sw = std::sqrt(p.edf / 2.0) / v[std::size_t(i)];
            bw(i) = sw * p.dev * p.dev;
            for (Eigen::Index c = 0; c < k; ++c) Aw(i, c) = sw * basis(cols[std::size_t(c)], p.tau);
        }
        scale = Aw.colwise().norm().transpose();
        if (!Aw.allFinite() || !bw.allFinite() || !(scale.minCoeff() > 0) || !scale.allFinite())
            return r;
        An = Aw * scale.cwiseInverse().asDiagonal();
        y = nnls(An, bw, passive);
        // Reweight with the model where it is positive.
        bool changed = false;
        for (Eigen::Index i = 0; i < m; ++i) {
            double mv = 0;
            for (Eigen::Index c = 0; c < k; ++c)
                mv += y(c) / scale(c) * basis(cols[std::size_t(c)], pts[std::size_t(i)].tau);
            if (mv > 0) {
                if (std::abs(mv - v[std::size_t(i)]) > 1e-12 * v[std::size_t(i)]) changed = true;
                v[std::size_t(i)] = mv;
            }
        }
        if (!changed) break;
    }

    // Covariance of the passive (positive) unknowns from the normal matrix, scaled by the
    // reduced chi-square when it exceeds 1 (or always, with relative weights only).
    std::vector<Eigen::Index> pidx;
    for (Eigen::Index c = 0; c < k; ++c)
        if (passive[std::size_t(c)]) pidx.push_back(c);
    for (Eigen::Index c = 0; c < k; ++c) {
        const int j = cols[std::size_t(c)];
        r.x[std::size_t(j)] = y(c) / scale(c);
        r.positive[std::size_t(j)] = passive[std::size_t(c)] && y(c) > 0;
    }
    const Eigen::Index p = Eigen::Index(pidx.size());
    if (p == 0 || m < p) return r;
    Eigen::MatrixXd Ap(m, p);
    for (Eigen::Index c = 0; c < p; ++c) Ap.col(c) = An.col(pidx[std::size_t(c)]);
    const Eigen::VectorXd res = bw - An * y;
    const double chi2 = res.squaredNorm();
    const Eigen::Index dof = m - p;
    r.chi2 = chi2;
    r.dof = long(dof);
    double s2 = 1.0;
    if (dof > 0) s2 = informative ? std::max(1.0, chi2 / double(dof)) : chi2 / double(dof);
    Eigen::MatrixXd N = Ap.transpose() * Ap;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(N);
    if (!lu.isInvertible()) return r;
    const Eigen::MatrixXd cov = lu.inverse() * s2;
    for (Eigen::Index c = 0; c < p; ++c) {
        const Eigen::Index col = pidx[std::size_t(c)];
        const int j = cols[std::size_t(col)];
        r.sx[std::size_t(j)] = std::sqrt(std::max(0.0, cov(c, c))) / scale(col);
    }
    return r;
}

// Largest share term_j / model of term j over the taus of the data (fitted model of `use`).
double max_share(const std::vector<Pt>& pts, const FitResult& r,
                 const std::array<bool, kTerms>& use, int j) {
    double share = 0;
    for (const auto& p : pts) {
        double total = 0;
        for (int t = 0; t < kTerms; ++t)
            if (use[std::size_t(t)]) total += r.x[std::size_t(t)] * basis(t, p.tau);
        if (total > 0) share = std::max(share, r.x[std::size_t(j)] * basis(j, p.tau) / total);
    }
    return share;
}

// Not explained away by a neighbour: B, K and R compete for the long taus, where a
// random-walk realization can look flat or like a ramp and 1/f noise like a random walk.
// Term j of the subset `mask` must stay significant when its neighbouring term in slope
// (N or K for B, B or R for K, K for R) is added to the fit (unless that fit puts the
// neighbour at zero).
bool survives_neighbours(const std::array<FitResult, 1 << kTerms>& fits, int mask, int j,
                         double corr, const NoiseOptions& o) {
    if (j < 2) return true;
    for (int nb : {j - 1, j + 1}) {
        if (nb >= kTerms || ((mask >> nb) & 1)) continue;
        const auto& a = fits[std::size_t(mask | (1 << nb))];
        if (!(a.positive[std::size_t(nb)] && a.x[std::size_t(nb)] > 0)) continue;
        const double ax = a.x[std::size_t(j)], asx = a.sx[std::size_t(j)] * std::sqrt(corr);
        if (!(a.positive[std::size_t(j)] && ax > 0 && std::isfinite(asx) &&
              asx * (j == 2 ? o.neighbour_z : o.neighbour_z_walk) <= ax))
            return false;
    }
    return true;
}

NoiseCoefficients fit_method(const std::vector<Pt>& pts_in, bool informative,
                             const NoiseOptions& o) {
    NoiseCoefficients c;
    c.method = NoiseMethod::Fit;
    if (pts_in.size() < 2) return c;
    // Normalize the deviations (the model is homogeneous of degree 2 in the coefficients)
    // so that sigma^4 in the weights neither overflows nor underflows; scaled back below.
    double dev_scale = 0;
    for (const auto& p : pts_in) dev_scale = std::max(dev_scale, p.dev);
    std::vector<Pt> pts = pts_in;
    for (auto& p : pts) p.dev /= dev_scale;
    const double corr = correlation_factor(pts, o);

    // Model selection over every subset of the five terms: each subset is fitted; a subset
    // is admissible when each of its terms is positive, not lost in its own noise (x >=
    // max_relative_sigma^-1 sigma_x with the correlation-inflated covariance) and matters
    // somewhere (share >= min_contribution; >= min_bias_share for B: a flat term must show
    // as a flat stretch, not as a small bend between two slopes). Of the admissible subsets
    // the one with the least chi2 / (corr s2) + term_penalty x (number of terms) wins: a
    // term is kept only when it lowers the correlation-corrected chi-square by more than
    // the penalty (a likelihood-ratio test at about 4 sigma for term_penalty = 16). The
    // rules and their calibration: docs/noise-coefficients.md.
    constexpr int kSubsets = 1 << kTerms;
    std::array<FitResult, kSubsets> fits;
    std::array<bool, kSubsets> valid{};
    double s2_ref = std::numeric_limits<double>::infinity();
    auto use_of = [](int mask) {
        std::array<bool, kTerms> u{};
        for (int j = 0; j < kTerms; ++j) u[std::size_t(j)] = (mask >> j) & 1;
        return u;
    };
    for (int mask = 1; mask < kSubsets; ++mask) {
        const auto use = use_of(mask);
        fits[std::size_t(mask)] = fit_once(pts, use, informative);
        const auto& r = fits[std::size_t(mask)];
        bool ok = true;
        for (int j = 0; j < kTerms; ++j)
            if (use[std::size_t(j)] && !(r.positive[std::size_t(j)] && r.x[std::size_t(j)] > 0))
                ok = false;
        valid[std::size_t(mask)] = ok;   // a subset with a zero term is one of the smaller subsets
        if (ok && r.dof > 0) s2_ref = std::min(s2_ref, r.chi2 / double(r.dof));
    }
    // Scale of the chi-square: the best reduced chi-square when it exceeds 1 (model misfit
    // and rough EDFs make every difference larger), 1 otherwise; with relative weights only
    // it is the reduced chi-square itself.
    if (!std::isfinite(s2_ref)) s2_ref = 1.0;
    if (informative) s2_ref = std::max(1.0, s2_ref);
    const double chi2_unit = corr * std::max(s2_ref, std::numeric_limits<double>::min());

    int best = 0;
    double best_score = std::numeric_limits<double>::infinity();
    for (int mask = 1; mask < kSubsets; ++mask) {
        if (!valid[std::size_t(mask)]) continue;
        const auto use = use_of(mask);
        const auto& r = fits[std::size_t(mask)];
        bool ok = true;
        int k = 0;
        for (int j = 0; j < kTerms && ok; ++j) {
            if (!use[std::size_t(j)]) continue;
            ++k;
            const double x = r.x[std::size_t(j)], sx = r.sx[std::size_t(j)] * std::sqrt(corr);
            if (!(std::isfinite(sx) && sx <= o.max_relative_sigma * x)) ok = false;
            const double need =
                j == 2 ? std::max(o.min_contribution, o.min_bias_share) : o.min_contribution;
            if (max_share(pts, r, use, j) < need) ok = false;
        }
        if (!ok) continue;
        const double score = r.chi2 / chi2_unit + o.term_penalty * k;
        if (score < best_score) {
            best_score = score;
            best = mask;
        }
    }
    if (best == 0) return c;
    const auto use = use_of(best);
    const auto& r = fits[std::size_t(best)];
    for (int j = 0; j < kTerms; ++j) {
        if (!use[std::size_t(j)]) continue;
        // Part of the best model but not separable from its neighbour: not observable.
        if (informative && o.neighbour_z > 0 && !survives_neighbours(fits, best, j, corr, o))
            continue;
        auto& out = coef(c, j);
        const double v = std::sqrt(r.x[std::size_t(j)]);
        out.value = v * dev_scale;
        if (std::isfinite(r.sx[std::size_t(j)]))
            out.sigma = r.sx[std::size_t(j)] * std::sqrt(corr) / (2.0 * v) * dev_scale;
    }
    return c;
}

}   // namespace noise_detail

using namespace noise_detail;

std::optional<NoiseMethod> parse_noise_method(std::string_view s) {
    std::string t;
    for (char ch : s)
        if (!std::isspace(static_cast<unsigned char>(ch)))
            t += char(std::tolower(static_cast<unsigned char>(ch)));
    if (t == "slope") return NoiseMethod::Slope;
    if (t == "fit") return NoiseMethod::Fit;
    return std::nullopt;
}

std::string_view noise_method_name(NoiseMethod m) {
    return m == NoiseMethod::Slope ? "slope" : "fit";
}

std::string_view coefficient_source_name(CoefficientSource s) {
    switch (s) {
        case CoefficientSource::Fit:
            return "fit";
        case CoefficientSource::ReadOff:
            return "read-off";
        default:
            return "none";
    }
}

double rounding_floor(const NoiseOptions& o, std::size_t m) {
    if (!(o.rate_abs_max > 0) || o.samples == 0 || m == 0) return 0;
    return kRoundingFloorFactor * std::numeric_limits<double>::epsilon() * o.rate_abs_max *
           static_cast<double>(o.samples) / static_cast<double>(m);
}

double IeeeUnits::Q_arcsec(double q_rad) { return q_rad * kRadToDeg * 3600.0; }
double IeeeUnits::N_deg_per_sqrt_h(double n_si) { return n_si * kRadToDeg * 60.0; }
double IeeeUnits::B_deg_per_h(double b_si) { return b_si * kRadToDeg * 3600.0; }
double IeeeUnits::K_deg_per_h_per_sqrt_h(double k_si) { return k_si * kRadToDeg * 3600.0 * 60.0; }
double IeeeUnits::R_deg_per_h2(double r_si) { return r_si * kRadToDeg * 3600.0 * 3600.0; }

std::string_view ieee_key(NoiseTerm t) {
    constexpr std::string_view keys[kNoiseTerms] = {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h",
                                                    "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"};
    return keys[noise_term_index(t)];
}

IeeeConversion ieee_conversion(NoiseTerm t) {
    constexpr IeeeConversion conv[kNoiseTerms] = {
        IeeeUnits::Q_arcsec, IeeeUnits::N_deg_per_sqrt_h, IeeeUnits::B_deg_per_h,
        IeeeUnits::K_deg_per_h_per_sqrt_h, IeeeUnits::R_deg_per_h2};
    return conv[noise_term_index(t)];
}

double model_avar(const NoiseCoefficients& c, double tau) {
    double v = 0;
    for (int j = 0; j < kTerms; ++j) {
        const auto& k = coef(c, j);
        if (k.value) v += *k.value * *k.value * basis(j, tau);
    }
    return v;
}

}   // namespace gp
