#pragma once
// CSV/JSON outputs shared by the command line and the GUI's export. Every writer is atomic
// (temporary file + rename) and writes doubles in the shortest form that reads back to the same
// double (append_number).
#include <ostream>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/noise/series_noise.hpp"

namespace gp {

// Appends `v` in the shortest text that round-trips exactly (std::to_chars): the number form of
// every CSV the CLI writes.
void append_number(std::string& s, double v);

// tau_s,m,n,dev  (+ dev_lo,dev_hi,edf,alpha when with_ci)
std::string deviation_csv(const std::vector<DeviationPoint>& curve, bool with_ci);

// The IEEE-unit JSON object of `gyroprint-cli noise` (docs/cli.md): Q_arcsec, N_deg_per_sqrt_h,
// B_deg_per_h, K_deg_per_h_per_sqrt_h, R_deg_per_h2 (number, or null where the curve shows no
// region of the term), method, sigma, upper_95, tau_range_s, source, notes, fit_tau_range_s,
// adev_min (dev in `unit`), si, warnings.
std::string noise_json(const NoiseCoefficients& c, RateUnit unit = RateUnit::RadPerSec,
                       int indent = 2);
// The same plus what the series showed: tones, lsb (in `unit`), lsb_Q_arcsec, warmup_s,
// lag1_autocorrelation; warnings of both.
std::string noise_json(const SeriesNoise& s, RateUnit unit, double sample_rate_hz, int indent = 2);

// imf1..imfK,residue: one row per sample. A cancelled `progress` throws Cancelled and leaves
// the target untouched (the stream form: stops writing).
void write_imfs_csv(const std::string& path, const Decomposition& d,
                    const Progress* progress = nullptr);
void write_imfs_csv(std::ostream& out, const Decomposition& d, const Progress* progress = nullptr);

// level,tau_s,m,n,avar,adev   (level 0 = original signal)
std::string av_matrix_csv(const EmdavResult& r);
// level,mean_freq_hz,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_h2
std::string level_coefficients_csv(const EmdavResult& r);
// Settings, recording facts, per-level summary, recommended level.
std::string emdav_summary_json(const EmdavResult& r, const std::string& source,
                               const std::string& settings_description);

// One column "value" (or the given header) of a series, one row per sample.
void write_series_csv(const std::string& path, const std::vector<double>& x, double sample_rate_hz,
                      const std::string& header);

void write_text_atomically(const std::string& path, const std::string& text);

}   // namespace gp
