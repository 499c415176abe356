#pragma once
// Noise identification and confidence intervals for Allan-family deviations.
#include <cstddef>
#include <span>

#include "gyroprint/allan/estimators.hpp"

namespace gp {

// Power-law noise exponent alpha (-2..2, S_y(f) ~ f^alpha) at averaging factor m, by the
// lag-1 autocorrelation method (Riley & Greenhall 2004) on the phase data.
int identify_noise_alpha(std::span<const double> phase, std::size_t m, Estimator e);

// Equivalent degrees of freedom by Greenhall's algorithm (Greenhall & Riley, PTTI 2003).
double greenhall_edf(Estimator e, int alpha, std::size_t m, std::size_t n_phase);

// Chi-square quantile with `edf` degrees of freedom (non-integer allowed).
double chi2_quantile(double p, double edf);

} // namespace gp
