#pragma once
// One-sided power spectral density of a uniformly sampled series by Welch's method: Hann
// window, 50 % overlap, each segment's mean removed, averaged periodograms. Units: (input
// unit)^2 / Hz; integrating it over frequency gives the variance (Parseval).
#include <cstddef>
#include <span>
#include <vector>

namespace gp {

struct PowerSpectrum {
    double bin_hz = 0;             // frequency step
    std::vector<double> freq_hz;   // bins 1 .. segment/2 (no DC bin)
    std::vector<double> psd;       // same length
    std::size_t segments = 0;      // periodograms averaged
};

// `segment` is rounded down to a power of two and to at most the series length (at least
// 16 samples are needed). Throws SettingsError for a non-positive rate or too short a series.
PowerSpectrum welch_psd(std::span<const double> x, double sample_rate_hz, std::size_t segment);

}   // namespace gp
