#pragma once
// IEEE-952 coefficients straight from a rate series: overlapping ADEV on a dense log grid
// (10 taus per decade) with Greenhall EDF weights, converted to SI, the series' sensor
// features (LSB, tones, warm-up) found and the tones' taus left out, then estimate_noise().
// `noise`, EMDAV level 0 and the GUI's coefficient table all come from here.
#include <span>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/noise/sensor_features.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct SeriesNoiseSettings {
    NoiseMethod method = NoiseMethod::Fit;
    // Taus the coefficients may use (s); 0 = no limit (the automatic choice still applies).
    double tau_min_s = 0, tau_max_s = 0;
};

struct SeriesNoise {
    std::vector<DeviationPoint> curve;   // in the series' unit
    NoiseCoefficients coefficients;      // SI
    SensorFeatures features;             // in the series' unit
};

// NoiseOptions with the floating-point floor of this series (rate in `unit`): rate_abs_max
// in rad/s and samples; pass them to estimate_noise for any curve computed from `rate`.
NoiseOptions noise_options_for_series(std::span<const double> rate, RateUnit unit);

// Throws SettingsError when the series is too short for a curve of at least two taus, or
// for limits that leave fewer than two taus.
SeriesNoise analyse_series_noise(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                                 const SeriesNoiseSettings& settings,
                                 const Progress* progress = nullptr);
SeriesNoise analyse_series_noise(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                                 NoiseMethod method, const Progress* progress = nullptr);

}   // namespace gp
