#pragma once
// The EMDAV pipeline of the paper: recording channel -> EMD -> Allan variance of level 0
// (the original signal) and of every IMF (levels 1..K) on one tau grid -> AV matrix,
// per-level IEEE-952 coefficients, mean frequencies, ridge and a recommended denoising level.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/progress.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/noise/sensor_features.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct EmdavSettings {
    EmdMethod method = EmdMethod::Emd;
    EmdSettings emd;
    EnsembleSettings ensemble;
    Estimator estimator = Estimator::Oadev;
    TauGridSpec taus;
    NoiseMethod noise_method = NoiseMethod::Fit;
    // Taus the original signal's coefficients may use (s); 0 = no limit (noise --tau-min/max).
    double tau_min_s = 0, tau_max_s = 0;
    bool keep_imfs = true;   // false: O(N) memory, each IMF's AV computed as it is extracted
    bool operator==(const EmdavSettings&) const = default;
};

// The settings in words, as results files, summaries and the GUI show them, e.g.
// "oadev, taus octave, SD<0.2 + IMF condition, cap 100 sifts, fit coefficients".
std::string describe_settings(const EmdavSettings& s);

struct LevelResult {
    int level = 0;                       // 0 = original signal
    double mean_freq_hz = 0;             // zero crossings / (2 * duration)
    std::vector<DeviationPoint> curve;   // deviation in the input unit, on the shared grid
    // SI. Level 0: those of analyse_series_noise (= gyroprint-cli noise); IMFs: fitted above
    // the IMF's band only (docs/emdav.md).
    NoiseCoefficients coefficients;
    SensorFeatures features;             // level 0 only: LSB, tones, warm-up
    std::optional<double> ridge_tau_s;   // tau of the zero-slope point (min of log AV), if interior
    double variance = 0;                 // signal variance in (input unit)^2
};

struct EmdavResult {
    double sample_rate_hz = 1;
    RateUnit unit = RateUnit::DegPerSec;
    std::vector<double> taus;   // shared grid (s)
    std::vector<std::size_t> ms;
    std::vector<LevelResult> levels;   // levels[0] = original, then IMFs 1..K
    Decomposition decomposition;       // IMFs only if keep_imfs
    int recommended_level = 0;         // denoise by summing levels >= this (see docs)
    std::string recommendation_criterion;
    double elapsed_s = 0;

    // AV(level, tau) in (input unit)^2; NaN where a level has no value at that tau.
    double avar(std::size_t level, std::size_t tau_index) const;
};

EmdavResult run_emdav(std::span<const double> rate, double sample_rate_hz, RateUnit unit,
                      const EmdavSettings& settings, const Progress* progress = nullptr);

// Sum of levels >= from_level plus the residue (the denoised signal); needs kept IMFs.
std::vector<double> denoised_signal(const EmdavResult& r, int from_level);

}   // namespace gp
