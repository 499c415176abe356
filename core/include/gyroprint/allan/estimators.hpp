#pragma once
// The Allan family of deviations (NIST SP 1065 definitions and conventions).
// Input is rate (frequency-like, y) or angle (phase-like, x); rate y of length N is
// integrated to phase x of length N+1: x[0] = 0, x[i+1] = x[i] + y[i] * tau0.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/common/progress.hpp"

namespace gp {

// Appended values keep the numbering of saved settings: the total family (mtotdev, ttotdev,
// htotdev) and the Theo family (theo1, theoh) follow the seven classic estimators.
enum class Estimator {
    Adev,
    Oadev,
    Mdev,
    Tdev,
    Hdev,
    Ohdev,
    Totdev,
    Mtotdev,
    Ttotdev,
    Htotdev,
    Theo1,
    Theoh
};
enum class DataKind { Rate, Angle };

std::string_view estimator_name(Estimator e);   // "oadev" ...
std::optional<Estimator> parse_estimator(std::string_view s);

struct DeviationPoint {
    double tau = 0;      // seconds
    std::size_t m = 0;   // averaging factor
    std::size_t n = 0;   // number of terms in the sum at this tau
    double dev = 0;      // deviation (square root of the variance)
    // Confidence interval (only when requested): bounds on dev, equivalent degrees of
    // freedom (Greenhall) and the identified power-law noise exponent alpha (S_y ~ f^alpha).
    double dev_lo = 0, dev_hi = 0, edf = 0;
    int alpha = 0;
};

struct DeviationOptions {
    Estimator estimator = Estimator::Oadev;
    DataKind kind = DataKind::Rate;
    double tau0 = 1.0;
    bool confidence = false;
    double ci_probability = 0.682689492137;   // 1-sigma two-sided
    // Divide the total/Theo variances by their noise-dependent bias (SP 1065): mtotdev,
    // ttotdev, htotdev, theo1. Off by default (values as SP 1065 and Stable32 tabulate them).
    // The noise type is identified per tau as for the confidence intervals. theoh is always
    // bias-corrected (its definition); the classic estimators ignore the flag.
    bool bias_correction = false;
};

// Largest m the estimator can evaluate for `n_phase` phase points: the largest m whose sum
// has at least one term (allantools/Stable32 definitions, N = n_phase):
//   adev   n = floor((N-1)/m) - 1   -> m_max = floor((N-1)/2)
//   oadev  n = N - 2m               -> m_max = floor((N-1)/2)
//   mdev, tdev  n = N - 3m + 1      -> m_max = floor(N/3)
//   hdev   n = floor((N-1)/m) - 2   -> m_max = floor((N-1)/3)
//   ohdev  n = N - 3m               -> m_max = floor((N-1)/3)
//   totdev n = N - 2 (reflected phase, every m) -> m_max = N - 1
//   mtotdev, ttotdev  n = N - 3m + 1 (3m-point phase windows) -> m_max = floor(N/3)
//   htotdev n = N - 3m (3m-point rate windows; m = 1 is ohdev) -> m_max = floor((N-1)/3)
//   theo1, theoh  n = N - m, m even -> m_max = the largest even m <= N - 1 (effective
//          tau 0.75 m tau0 reaches 75 % of the record); theoh rows below 10 % of the
//          record are oadev rows (n = N - 2m)
// Returns 0 when nothing can be evaluated (N < 3, or N < 4 for the Hadamard pair).
// theo1/theoh: odd m have no terms (make_tau_grid's odd values are dropped).
std::size_t max_averaging_factor(Estimator e, std::size_t n_phase);

// Number of terms in the estimator's sum at m (0 when m cannot be evaluated); this is
// DeviationPoint::n and the "M" of Greenhall's EDF algorithm.
std::size_t number_of_terms(Estimator e, std::size_t m, std::size_t n_phase);

// Evaluates the deviation at each m of `ms` (m = 0 or beyond max_averaging_factor are
// dropped, not errors); the result is sorted by m, duplicates removed.
// theo1 and theoh's Thêo rows: DeviationPoint::tau is the effective 0.75 m tau0 (SP 1065);
// theoh's oadev rows have tau = m tau0 (docs/allan.md).
// O(N) per tau (mdev/tdev via prefix sums of the phase); parallel across taus with oneTBB,
// each tau summed serially in a fixed order, so results do not depend on the thread count.
// With opts.confidence: alpha by identify_noise_alpha, edf by greenhall_edf, and
// dev_lo = dev*sqrt(edf/chi2(1-(1-p)/2)), dev_hi = dev*sqrt(edf/chi2((1-p)/2)).
// Progress stage "allan", one report per finished tau; cancellation checked per tau.
// Throws SettingsError for tau0 <= 0 or a probability outside (0, 1).
std::vector<DeviationPoint> compute_deviation(std::span<const double> data,
                                              const std::vector<std::size_t>& ms,
                                              const DeviationOptions& opts,
                                              const Progress* progress = nullptr);

// Helper: rate -> phase (length N+1) with the convention above.
std::vector<double> rate_to_phase(std::span<const double> rate, double tau0);

}   // namespace gp
