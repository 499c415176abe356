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

enum class Estimator { Adev, Oadev, Mdev, Tdev, Hdev, Ohdev, Totdev };
enum class DataKind { Rate, Angle };

std::string_view estimator_name(Estimator e);          // "oadev" ...
std::optional<Estimator> parse_estimator(std::string_view s);

struct DeviationPoint {
    double tau = 0;          // seconds
    std::size_t m = 0;       // averaging factor
    std::size_t n = 0;       // number of terms in the sum at this tau
    double dev = 0;          // deviation (square root of the variance)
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
    double ci_probability = 0.682689492137;  // 1-sigma two-sided
};

// Largest m the estimator can evaluate for `n_phase` phase points.
std::size_t max_averaging_factor(Estimator e, std::size_t n_phase);

// Evaluates the deviation at each m of `ms` (m beyond the data are dropped, not errors).
// O(N) per tau via cumulative sums of the phase; parallel across taus.
std::vector<DeviationPoint> compute_deviation(std::span<const double> data,
                                              const std::vector<std::size_t>& ms,
                                              const DeviationOptions& opts,
                                              const Progress* progress = nullptr);

// Helper: rate -> phase (length N+1) with the convention above.
std::vector<double> rate_to_phase(std::span<const double> rate, double tau0);

} // namespace gp
