#pragma once
// What a real sensor's rate series shows besides the IEEE 952 noise terms: an output
// quantum (LSB), tones, a warm-up transient, correlation between neighbouring samples (an
// internal filter). Found from the series itself; the noise estimate keeps the tones' taus
// out of its fit (NoiseOptions::tones) and reports the rest. Values in the series' unit.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct SensorFeatures {
    // Output quantum: every sample is offset + k * lsb (the smallest such step that matters
    // next to the noise); nullopt for unquantised data.
    std::optional<double> lsb;
    std::vector<Tone> tones;             // frequency (Hz) and peak amplitude (series unit)
    std::optional<double> warmup_s;      // length of a settling transient at the start
    double lag1_autocorrelation = 0;     // of the mean-removed series (0 for white noise)
    std::vector<std::string> warnings;   // human readable, one per finding
};

// `unit` only words the warnings (the LSB's Q in arcsec, amplitudes with their unit).
SensorFeatures detect_sensor_features(std::span<const double> rate, double sample_rate_hz,
                                      RateUnit unit = RateUnit::RadPerSec);

// Quantization coefficient Q (angle, same unit x s) that an output quantum `lsb` (rate)
// sampled every tau0 implies: the angle step lsb * tau0 over sqrt(12) (IEEE Std 952).
double quantization_from_lsb(double lsb, double tau0);

}   // namespace gp
