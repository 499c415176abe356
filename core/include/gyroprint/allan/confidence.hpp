#pragma once
// Noise identification and confidence intervals for Allan-family deviations.
#include <cstddef>
#include <span>

#include "gyroprint/allan/estimators.hpp"

namespace gp {

// Power-law noise exponent alpha (S_y(f) ~ f^alpha) at averaging factor m, by the lag-1
// autocorrelation method (Riley & Greenhall 2004) on the phase data:
//  - the phase decimated by m (all estimators);
//  - difference until delta = r1/(1+r1) < 0.25 or d = dmax (2 Allan, 3 Hadamard family);
//    alpha = 2 - 2d - round(2 delta).
// Result is clamped to -2..2 (Allan family, incl. totdev) or -4..2 (hdev/ohdev).
// Known limits (tests): flicker PM is confused with white PM in ~half the cases when fewer
// than ~300 decimated points remain; flicker walk FM (alpha = -3) reads as -4 at m > 1.
// Fallback (documented rule): the method needs about 30 points; when m leaves fewer, alpha
// is identified at the largest m that leaves 30 (the noise type is assumed to persist to
// the longest taus); records shorter than 30 points use m = 1 with what exists; fewer than
// 8 phase points return 0 (white rate noise).
int identify_noise_alpha(std::span<const double> phase, std::size_t m, Estimator e);

// Equivalent degrees of freedom by Greenhall's algorithm (Greenhall & Riley, PTTI 2003):
// d = 2 (adev, oadev, mdev, tdev) or 3 (hdev, ohdev); F = m (unmodified) or 1 (modified);
// S = m (overlapping) or 1; M = 1 + floor(S (N - L)/m), L = m/F + m d; J = min(M, (d+1) S);
// 1/edf = BasicSum(J, M, S, F) / (sz(0)^2 M).  White PM unmodified uses the exact closed
// form. For J > 100 the basic sum is evaluated at a stride rescaled so that J = 100 with
// r = M/S kept (the paper's m' discretisation, used here instead of Tables 1-3).
// tdev has the EDF of mdev. Note: as in the paper, unmodified estimators with alpha <= 0
// use F = m while m (d+1) <= 100 (phase treated as tau0-averaged), F = inf beyond; for
// white FM at small m this gives EDFs ~10-17 % off the discrete-sample value (e.g. oadev,
// m = 4: 0.885x of SP 1065's simple formula; m >= 34: within 0.1 %). totdev: SP 1065 totvar EDF b (N-1)/m - c (b, c = 1.50, 0 /
// 1.168, 0.222 / 0.927, 0.358 for alpha = 0, -1, -2); for PM noise the oadev EDF is used.
// Returns 0 when m cannot be evaluated.
double greenhall_edf(Estimator e, int alpha, std::size_t m, std::size_t n_phase);

// Chi-square quantile with `edf` degrees of freedom (non-integer allowed): x with
// P(edf/2, x/2) = p (regularized lower incomplete gamma, bracketed Newton inversion).
double chi2_quantile(double p, double edf);

// Chi-square cumulative distribution function.
double chi2_cdf(double x, double edf);

}   // namespace gp
