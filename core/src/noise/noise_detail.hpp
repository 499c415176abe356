#pragma once
// Shared internals of the noise estimators: the model basis, the weighted curve points, the
// local slopes, and the two methods on a prepared point set (noise_coefficients.cpp); the
// range selection, read-off and bounds around them live in noise_estimate.cpp.
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"

namespace gp::noise_detail {

constexpr int kTerms = kNoiseTerms;   // Q, N, B, K, R
constexpr double kBiasVarFactor = 2.0 * std::numbers::ln2 / std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Allan variance of term j per unit squared coefficient.
inline double basis(int j, double tau) {
    switch (j) {
        case 0:
            return 3.0 / (tau * tau);
        case 1:
            return 1.0 / tau;
        case 2:
            return kBiasVarFactor;
        case 3:
            return tau / 3.0;
        default:
            return tau * tau / 2.0;
    }
}

// Slope of the deviation (not the variance) of each term in log-log, and the tau at
// which the deviation of that term alone equals its coefficient.
constexpr std::array<double, kTerms> kSlope = {-1.0, -0.5, 0.0, 0.5, 1.0};
inline const std::array<double, kTerms> kRefTau = {std::sqrt(3.0), 1.0, 0.0, 3.0, std::sqrt(2.0)};

template <class C>
auto& coef(C& c, int j) {
    return noise_term(c, j);
}

struct Pt {
    double tau = 0, dev = 0, edf = 1;
    double averages = 0;   // record length / tau (0 = unknown)
};

// Valid points sorted by tau with their equivalent degrees of freedom (docs); `informative`
// is false when no point carried an EDF, CI or count (relative weights only).
std::vector<Pt> prepare(const std::vector<DeviationPoint>& curve, bool& informative);

struct Slopes {
    std::vector<double> s, sigma;
};
// Local log-log slope at each point over the points within a factor 2 in tau.
Slopes local_slopes(const std::vector<Pt>& pts);

// Variance inflation for correlated neighbouring deviations (octave_correlation x points
// per octave).
double correlation_factor(const std::vector<Pt>& pts, const NoiseOptions& o);

struct FitResult {
    std::array<double, kTerms> x{};    // squared coefficients
    std::array<double, kTerms> sx{};   // 1-sigma of the squares (NaN: unknown)
    std::array<bool, kTerms> positive{};
    double chi2 = 0;   // whitened residual sum of squares
    long dof = 0;      // points - positive terms
};
FitResult fit_once(const std::vector<Pt>& pts, const std::array<bool, kTerms>& use,
                   bool informative);

NoiseCoefficients slope_method(const std::vector<Pt>& pts, const NoiseOptions& o);
NoiseCoefficients fit_method(const std::vector<Pt>& pts, bool informative, const NoiseOptions& o);

}   // namespace gp::noise_detail
