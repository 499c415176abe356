// Noise identification (lag-1 autocorrelation), Greenhall EDF and chi-square quantiles.
#include "gyroprint/allan/confidence.hpp"

#include <algorithm>
#include <cmath>
#include <math.h>   // lgamma_r (POSIX/glibc)
#include <limits>
#include <vector>

namespace gp {

namespace {

bool is_modified(Estimator e) { return e == Estimator::Mdev || e == Estimator::Tdev; }

bool is_hadamard(Estimator e) {
    return e == Estimator::Hdev || e == Estimator::Ohdev || e == Estimator::Htotdev;
}

double lag1_rho(const std::vector<double>& z) {
    const std::size_t n = z.size();
    long double mean = 0;
    for (double v : z) mean += v;
    mean /= static_cast<long double>(n);
    long double num = 0, den = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const long double d = z[i] - mean;
        den += d * d;
        if (i + 1 < n) num += d * (z[i + 1] - mean);
    }
    if (den <= 0) return 0;
    const double r1 = static_cast<double>(num / den);
    return r1 / (1 + r1);   // delta estimate (Riley & Greenhall 2004, eq. for r1 = delta/(1-delta))
}

}   // namespace

int identify_noise_alpha(std::span<const double> phase, std::size_t m, Estimator e) {
    const std::size_t N = phase.size();
    const int dmax = is_hadamard(e) ? 3 : 2;
    const int alpha_min = is_hadamard(e) ? -4 : -2;
    if (N < 8 || m == 0) return 0;   // nothing to identify from: assume white rate noise
    constexpr std::size_t kMinPoints = 30;
    // Too few decimated points at this m: identify at the largest m that leaves kMinPoints
    // (the noise type is assumed to persist to the longest taus); at m = 1 use what exists.
    if ((N - 1) / m + 1 < kMinPoints) m = std::max<std::size_t>(1, (N - 1) / (kMinPoints - 1));

    // The phase decimated by m (= the frequency averaged over tau), for every estimator.
    // (m-point averaging of the phase for mdev/tdev was tried: it biases flicker FM to -2.)
    std::vector<double> z((N - 1) / m + 1);
    for (std::size_t j = 0; j < z.size(); ++j) z[j] = phase[j * m];
    int d = 0;
    for (;;) {
        if (z.size() < 4) return std::clamp(2 - 2 * d, alpha_min, 2);
        const double rho = lag1_rho(z);
        if (rho < 0.25 || d >= dmax) {
            // p = -2(delta + d) is the spectral exponent of the phase; alpha = p + 2.
            const int alpha = static_cast<int>(-std::lround(2 * rho)) - 2 * d + 2;
            return std::clamp(alpha, alpha_min, 2);
        }
        for (std::size_t i = 0; i + 1 < z.size(); ++i) z[i] = z[i + 1] - z[i];
        z.pop_back();
        ++d;
    }
}

// ---------------------------------------------------------------------------------------
// Greenhall & Riley (PTTI 2003): EDF of variances based on d-th differences.
namespace {

constexpr long double kInf = std::numeric_limits<long double>::infinity();

long double xlogx_term(long double t, long double power) {   // |t|^power * ln|t|, 0 at t = 0
    const long double a = std::fabs(t);
    if (a == 0) return 0;
    return std::pow(a, power) * std::log(a);
}

long double sw(long double t, int alpha) {
    const long double a = std::fabs(t);
    switch (alpha) {
        case 2:
            return -a;
        case 1:
            return xlogx_term(t, 2);
        case 0:
            return a * a * a;
        case -1:
            return -xlogx_term(t, 4);
        case -2:
            return -a * a * a * a * a;
        case -3:
            return xlogx_term(t, 6);
        case -4:
            return std::pow(a, 7);
        default:
            return 0;
    }
}

long double sx(long double t, long double F, int alpha) {
    if (std::isinf(F)) return sw(t, alpha + 2);
    const long double h = 1.0L / F;
    return F * F * (2 * sw(t, alpha) - sw(t - h, alpha) - sw(t + h, alpha));
}

long double sz(long double t, long double F, int alpha, int d) {
    auto s = [&](long double u) { return sx(u, F, alpha); };
    switch (d) {
        case 1:
            return 2 * s(t) - s(t - 1) - s(t + 1);
        case 2:
            return 6 * s(t) - 4 * (s(t - 1) + s(t + 1)) + (s(t - 2) + s(t + 2));
        case 3:
            return 20 * s(t) - 15 * (s(t - 1) + s(t + 1)) + 6 * (s(t - 2) + s(t + 2)) -
                   (s(t - 3) + s(t + 3));
        default:
            return 0;
    }
}

long double basic_sum(long double J, long double M, long double S, long double F, int alpha,
                      int d) {
    const long double z0 = sz(0, F, alpha, d);
    long double sum = z0 * z0;
    const long double zJ = sz(J / S, F, alpha, d);
    sum += (1 - J / M) * zJ * zJ;
    const long double jmax = std::floor(J);
    for (long double j = 1; j < jmax; ++j) {
        const long double z = sz(j / S, F, alpha, d);
        sum += 2 * (1 - j / M) * z * z;
    }
    return sum;
}

double binom(int n, int k) {
    double r = 1;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

}   // namespace

namespace {

// Thêo1 EDF (Howe & Peppler 2003, SP 1065), r = 0.75 m the effective averaging factor.
double theo1_edf(int alpha, std::size_t m, std::size_t n_phase) {
    const double N = static_cast<double>(n_phase), r = 0.75 * static_cast<double>(m);
    switch (std::clamp(alpha, -2, 2)) {
        case 2:
            return 0.86 * (N + 1) * (N - 4 * r / 3) / (N - r) * r / (r + 1.14);
        case 1:
            return (4.798 * N * N - 6.374 * N * r + 12.387 * r) / (std::sqrt(r + 36.6) * (N - r)) *
                   r / (r + 0.3);
        case 0:
            return ((4.1 * N + 0.8) / r - (3.1 * N + 6.5) / N) * std::pow(r, 1.5) /
                   (std::pow(r, 1.5) + 5.2);
        case -1:
            return (2 * N * N - 1.3 * N * r - 3.5 * r) / (N * r) * r * r * r / (r * r * r + 2.3);
        default: {
            const double a = 4.4 * N - 1;
            return (4.4 * N - 2) / (2.9 * r) * (a * a - 8.6 * r * a + 11.4 * r * r) /
                   ((4.4 * N - 3) * (4.4 * N - 3));
        }
    }
}

}   // namespace

double greenhall_edf(Estimator e, int alpha, std::size_t m, std::size_t n_phase) {
    if (m == 0 || n_phase < 3) return 0;
    const double N_over_m = static_cast<double>(n_phase) / static_cast<double>(m);
    if (e == Estimator::Mtotdev || e == Estimator::Ttotdev) {
        // SP 1065 MTOT EDF b (N/m) - c, also used for TTOT; alpha -2..2.
        static constexpr double bc[5][2] = {
            {0.75, 0.31}, {0.85, 0.50}, {1.10, 1.20}, {1.20, 1.40}, {1.90, 2.10}};
        const auto& k = bc[std::clamp(alpha, -2, 2) + 2];
        return std::max(0.0, k[0] * N_over_m - k[1]);
    }
    if (e == Estimator::Htotdev) {
        // Howe & Peppler (2001) / SP 1065: edf = (N/m) / (b0 + b1 m/N) for FM noises at
        // m >= 16; below, and for PM noises, the overlapping Hadamard EDF.
        if (m < 16 || alpha > 0) return greenhall_edf(Estimator::Ohdev, alpha, m, n_phase);
        static constexpr double b[5][2] = {{1.276, 3.149},
                                           {0.974, 2.554},
                                           {0.938, 1.696},
                                           {0.868, 1.140},
                                           {0.559, 1.004}};   // alpha -4..0
        const auto& k = b[std::clamp(alpha, -4, 0) + 4];
        return N_over_m / (k[0] + k[1] / N_over_m);
    }
    if (e == Estimator::Theoh && m < (n_phase - 1) / 10)
        return greenhall_edf(Estimator::Oadev, alpha, m, n_phase);
    if (e == Estimator::Theo1 || e == Estimator::Theoh)
        return std::max(0.0, theo1_edf(alpha, m, n_phase));
    if (e == Estimator::Totdev) {
        // SP 1065 (Howe) total variance EDF: edf = b (T/tau) - c, T/tau = (N-1)/m, for
        // white, flicker and random-walk FM; for PM noises the overlapping ADEV EDF is used.
        if (m > n_phase - 1) return 0;
        const double T_over_tau = static_cast<double>(n_phase - 1) / static_cast<double>(m);
        const int a = std::clamp(alpha, -2, 2);
        if (a == 0) return 1.50 * T_over_tau;
        if (a == -1) return 1.168 * T_over_tau - 0.222;
        if (a == -2) return 0.927 * T_over_tau - 0.358;
        if (m > max_averaging_factor(Estimator::Oadev, n_phase)) return 1.50 * T_over_tau;
        return greenhall_edf(Estimator::Oadev, a, m, n_phase);
    }
    const int d = is_hadamard(e) ? 3 : 2;
    const bool modified = is_modified(e);
    const bool overlapping = !(e == Estimator::Adev || e == Estimator::Hdev);
    alpha = std::clamp(alpha, 2 - 2 * d, 2);   // convergence needs alpha + 2d > 1

    const long double mm = static_cast<long double>(m);
    const long double N = static_cast<long double>(n_phase);
    const long double F = modified ? 1.0L : mm;      // filter factor
    const long double S = overlapping ? mm : 1.0L;   // stride factor
    const long double L = mm / F + mm * d;           // filter length in phase samples
    if (N < L) return 0;
    const long double M = 1 + std::floor(S * (N - L) / mm);
    if (M < 1) return 0;
    long double J = std::min(M, (d + 1) * S);
    const long double r = M / S;
    constexpr long double Jmax = 100;
    // J > Jmax: the sum is evaluated with the stride rescaled so J = Jmax and r = M/S kept;
    // this is the paper's m' = Jmax/r discretisation for r <= d+1, and approximates the
    // Table 1-3 asymptote (1/r)(a0 - a1/r) for r > d+1.
    long double Ms = M, Ss = S;
    if (J > Jmax) {
        const long double q = Jmax / J;
        Ms = M * q;
        Ss = S * q;
        J = Jmax;
    }

    long double inv_edf = 0;
    if (modified) {
        const long double z0 = sz(0, 1, alpha, d);
        inv_edf = basic_sum(J, Ms, Ss, 1, alpha, d) / (z0 * z0 * Ms);
    } else if (alpha <= 0) {
        const long double Fx = (mm * (d + 1) <= Jmax) ? mm : kInf;
        const long double z0 = sz(0, Fx, alpha, d);
        inv_edf = basic_sum(J, Ms, Ss, Fx, alpha, d) / (z0 * z0 * Ms);
    } else if (alpha == 1) {
        if (Ms == M) {
            const long double z0 = sz(0, mm, 1, d);
            inv_edf = basic_sum(J, M, S, mm, 1, d) / (z0 * z0 * M);
        } else {
            const long double z0 = sz(0, mm, 1, d);   // = b0 + b1 ln m of Table 3
            inv_edf = basic_sum(J, Ms, Ss, Ss, 1, d) / (z0 * z0 * Ms);
        }
    } else {   // alpha = 2, unmodified: closed form (white PM, only lags multiple of tau correlate)
        const double rr = static_cast<double>(r);
        const double Md = static_cast<double>(M);
        const double c0 = binom(2 * d, d);
        const long double K = std::ceil(r);
        if (K <= d) {
            double s = 0;
            for (int l = -(static_cast<int>(K) - 1); l <= static_cast<int>(K) - 1; ++l) {
                const double c = binom(2 * d, d + l) / c0;
                s += (1 - std::abs(l) / rr) * c * c;
            }
            inv_edf = s / Md;
        } else {
            const double a0 = binom(4 * d, 2 * d) / (c0 * c0);
            const double a1 = d / 2.0;
            inv_edf = (a0 - a1 / rr) / Md;
        }
    }
    if (!(inv_edf > 0)) return 0;
    return static_cast<double>(1 / inv_edf);
}

// ---------------------------------------------------------------------------------------
// Chi-square quantile via the regularized lower incomplete gamma P(a, x).
namespace {

// ln Gamma(a) without touching the global `signgam`: std::lgamma writes it, and the confidence
// intervals are computed in parallel over the taus (ThreadSanitizer: data race on signgam
// between TBB workers in compute_deviation). lgamma_r returns the sign instead.
double log_gamma(double a) {
    int sign = 0;
    return ::lgamma_r(a, &sign);
}

double gamma_p(double a, double x) {
    if (x <= 0) return 0;
    const double lg = log_gamma(a);
    if (x < a + 1) {   // series: P = e^-x x^a / Gamma(a+1) * sum x^n / ((a+1)...(a+n))
        double term = 1.0 / a, sum = term, ap = a;
        for (int n = 0; n < 10000; ++n) {
            ap += 1;
            term *= x / ap;
            sum += term;
            if (std::fabs(term) < std::fabs(sum) * 1e-17) break;
        }
        return std::min(1.0, sum * std::exp(-x + a * std::log(x) - lg));
    }
    // continued fraction for Q (modified Lentz)
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, dd = 1 / b, h = dd;
    for (int i = 1; i < 10000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        dd = an * dd + b;
        if (std::fabs(dd) < tiny) dd = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny) c = tiny;
        dd = 1 / dd;
        const double del = dd * c;
        h *= del;
        if (std::fabs(del - 1) < 1e-16) break;
    }
    const double q = std::exp(-x + a * std::log(x) - lg) * h;
    return std::max(0.0, 1 - q);
}

}   // namespace

double chi2_cdf(double x, double k) { return gamma_p(k / 2, x / 2); }

double chi2_quantile(double p, double edf) {
    if (!(edf > 0) || !(p >= 0 && p <= 1)) return std::numeric_limits<double>::quiet_NaN();
    if (p == 0) return 0;
    if (p == 1) return std::numeric_limits<double>::infinity();
    // bracket
    double lo = 0, hi = std::max(1.0, edf);
    while (chi2_cdf(hi, edf) < p) {
        lo = hi;
        hi *= 2;
        if (hi > 1e300) return hi;
    }
    double x = 0.5 * (lo + hi);
    const double a = edf / 2, lg = log_gamma(a);
    for (int it = 0; it < 200; ++it) {
        const double f = chi2_cdf(x, edf) - p;
        if (f == 0) return x;
        if (f < 0)
            lo = x;
        else
            hi = x;
        // Newton step with the chi-square density, kept inside the bracket
        const double pdf = std::exp((a - 1) * std::log(x / 2) - x / 2 - lg) / 2;
        double xn = (pdf > 0 && std::isfinite(pdf)) ? x - f / pdf : 0.5 * (lo + hi);
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        if (std::fabs(xn - x) <= 1e-15 * x || hi - lo <= 1e-15 * hi) return xn;
        x = xn;
    }
    return x;
}

}   // namespace gp
