#pragma once
// IEEE-952 coefficients straight from a rate series: overlapping ADEV on a dense log grid
// (10 taus per decade) with Greenhall EDF weights, converted to SI, then estimate_noise().
#include <span>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct SeriesNoise {
    std::vector<DeviationPoint> curve;   // in the series' unit
    NoiseCoefficients coefficients;      // SI
};

// NoiseOptions with the floating-point floor of this series (rate in `unit`): rate_abs_max
// in rad/s and samples; pass them to estimate_noise for any curve computed from `rate`.
NoiseOptions noise_options_for_series(std::span<const double> rate, RateUnit unit);

// Throws SettingsError when the series is too short for a curve of at least two taus.
SeriesNoise analyse_series_noise(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                                 NoiseMethod method, const Progress* progress = nullptr);

} // namespace gp
