#pragma once
// CSV/JSON outputs shared by the command line and the GUI's export. Every writer is atomic
// (temporary file + rename) and writes doubles with full round-trip precision (%.17g).
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"

namespace gp {

// tau_s,m,n,dev  (+ dev_lo,dev_hi,edf,alpha when with_ci)
std::string deviation_csv(const std::vector<DeviationPoint>& curve, bool with_ci);

// The IEEE-unit JSON object of `gyroprint-cli noise`: Q_arcsec, N_deg_per_sqrt_h, B_deg_per_h,
// K_deg_per_h_per_sqrt_h, R_deg_per_h2 (number or null), method, plus uncertainties and SI values.
std::string noise_json(const NoiseCoefficients& c, int indent = 2);

// imf1..imfK,residue: one row per sample.
void write_imfs_csv(const std::string& path, const Decomposition& d);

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

} // namespace gp
