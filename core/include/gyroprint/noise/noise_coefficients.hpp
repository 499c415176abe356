#pragma once
// IEEE Std 952 gyro noise coefficients from an Allan variance curve of a rate signal.
// Internally SI: Q [rad], N [rad/sqrt(s)], B [rad/s], K [rad/s/sqrt(s)], R [rad/s^2].
// Model: sigma^2(tau) = 3Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3 + R^2 tau^2/2.
// Methods, weights and observability rules are documented in docs/noise-coefficients.md.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

enum class NoiseMethod { Slope, Fit };
// "slope" or "fit" (case-insensitive).
std::optional<NoiseMethod> parse_noise_method(std::string_view s);
std::string_view noise_method_name(NoiseMethod m);   // "slope" / "fit"

// Where a reported value came from: the fitted model, the IEEE 952 read-off of the term's
// line on the curve (used where the fit cannot separate the term but the curve shows its
// region), or nothing (value null; upper_95 then bounds it).
enum class CoefficientSource { None, Fit, ReadOff };
std::string_view coefficient_source_name(CoefficientSource s);   // "none" / "fit" / "read-off"

struct Coefficient {
    std::optional<double> value;   // SI; nullopt = the curve shows no region of this term
    std::optional<double> sigma;   // 1-sigma uncertainty, SI (when the method gives one)
    double tau_s = 0;              // tau of the read-off point (slope method), 0 if none
    // Taus the value came from (the term's region of the curve, s); 0, 0 when none.
    double tau_lo = 0, tau_hi = 0;
    // When value is null: the 95 % upper bound the curve puts on the term (SI), the largest
    // coefficient whose term alone stays under the curve's upper confidence bound.
    std::optional<double> upper_95;
    CoefficientSource source = CoefficientSource::None;
    std::string note;   // why a term is bounded or how it was read (human readable)
};

// Lowest point of the curve (SI), the "in-run bias stability" datasheets quote.
struct CurveMinimum {
    double tau_s = 0;
    double dev = 0;
};

// The five terms of the model, in its order (Q, N, B, K, R: the order of every array over the
// terms, of the results files' columns and of the CLI's tables).
enum class NoiseTerm { Q, N, B, K, R };
inline constexpr int kNoiseTerms = 5;
inline constexpr std::array<NoiseTerm, kNoiseTerms> kAllNoiseTerms = {
    NoiseTerm::Q, NoiseTerm::N, NoiseTerm::B, NoiseTerm::K, NoiseTerm::R};
// The position of `t` in arrays over the terms: 0 for Q .. 4 for R.
constexpr std::size_t noise_term_index(NoiseTerm t) { return static_cast<std::size_t>(t); }
// "Q", "N", "B", "K" or "R".
constexpr std::string_view noise_term_name(NoiseTerm t) {
    constexpr std::string_view names[kNoiseTerms] = {"Q", "N", "B", "K", "R"};
    return names[noise_term_index(t)];
}

struct NoiseCoefficients {
    Coefficient Q, N, B, K, R;
    // The coefficient of term t: c[NoiseTerm::N] is c.N.
    const Coefficient& operator[](NoiseTerm t) const;
    Coefficient& operator[](NoiseTerm t);
    NoiseMethod method = NoiseMethod::Fit;
    std::optional<CurveMinimum> adev_min;
    // Taus the estimate used (after the automatic and user limits), s.
    double tau_lo = 0, tau_hi = 0;
    std::vector<std::string> warnings;   // what the curve showed that the model does not
};

inline const Coefficient& NoiseCoefficients::operator[](NoiseTerm t) const {
    switch (t) {
        case NoiseTerm::Q:
            return Q;
        case NoiseTerm::N:
            return N;
        case NoiseTerm::B:
            return B;
        case NoiseTerm::K:
            return K;
        case NoiseTerm::R:
            break;
    }
    return R;
}
inline Coefficient& NoiseCoefficients::operator[](NoiseTerm t) {
    return const_cast<Coefficient&>(static_cast<const NoiseCoefficients&>(*this)[t]);
}

// The term at index j (0 Q, 1 N, 2 B, 3 K, 4 R), for code that counts terms as integers.
inline const Coefficient& noise_term(const NoiseCoefficients& c, int j) {
    return c[static_cast<NoiseTerm>(j)];
}
inline Coefficient& noise_term(NoiseCoefficients& c, int j) { return c[static_cast<NoiseTerm>(j)]; }

// A periodic component of a rate signal: frequency and peak amplitude (SI: rad/s).
struct Tone {
    double freq_hz = 0;
    double amplitude = 0;
    double width_hz = 0;   // spectral extent of the peak (0: a pure sinusoid)
};

// sqrt(2 ln2 / pi) = 0.6643: flat Allan deviation of bias instability B.
inline constexpr double kBiasInstabilityFactor = 0.6642824702679601;   // sqrt(2*ln(2)/pi)

// Tunables of the two methods (defaults are the documented rules).
struct NoiseOptions {
    // Slope method: a point belongs to a term's region when its local log-log slope is
    // within slope_tolerance of the term's slope; a region must span at least
    // min_region_ratio in tau (tau_last / tau_first) to count as present in the data.
    double slope_tolerance = 0.1;
    double min_region_ratio = 2.0;
    // The zero-slope (bias instability) region must be wider: two power-law terms crossing
    // (e.g. N and K) also give a short flat stretch around the minimum.
    double min_flat_ratio = 4.0;
    // A point counts for a Q, N or B region only when its local slope is known to within this
    // (1-sigma, correlation-inflated): at the long-tau end a few degrees of freedom give
    // slopes of any value, which must not start a term.
    double max_slope_sigma = 0.5;
    // Fit method (docs/noise-coefficients.md): a subset of terms is admissible when each
    // fitted square is positive, its correlation-inflated 1-sigma is at most
    // max_relative_sigma times the square (1: sigma_c / c <= 50%), and its share of the
    // model variance reaches min_contribution at some tau of the data.
    double max_relative_sigma = 1.0;
    double min_contribution = 0.1;
    // Bias instability must reach this share of the model variance somewhere (a flat
    // stretch of the curve, not a bend between the N and K slopes).
    double min_bias_share = 1.0 / 3.0;
    // Model selection (fit): the subset of terms minimizing chi2 / (corr s2) +
    // term_penalty x (number of terms) among those whose terms all pass the rules above.
    double term_penalty = 16.0;
    // B, K, R of the selected model are reported only when each stays at least neighbour_z
    // sigma from zero with its neighbouring term in slope added (0: no such check).
    double neighbour_z = 2.5;        // for B
    double neighbour_z_walk = 1.0;   // for K and R
    // Both methods: neighbouring Allan deviations are correlated; uncertainties computed as
    // if the points were independent are inflated by octave_correlation x (points per
    // octave of tau), in variance.
    double octave_correlation = 2.0;
    // Floating-point floor (both methods). The Allan deviation of a constant signal is not
    // zero but the rounding error of the phase sums, about eps * |y|max * N / m; read as a
    // curve it gives a "quantization noise" of 1e-14. When rate_abs_max (SI, the largest
    // |sample| of the rate series) and samples (its length N) are given, points with
    // dev <= rounding_floor(m) are not measurements and are ignored; a curve made only of
    // them gives no coefficient at all. 0 = unknown, no floor.
    double rate_abs_max = 0;
    std::size_t samples = 0;
    // Taus used: the user's limits (0 = none) ...
    double tau_min = 0, tau_max = 0;
    // ... and, automatically, the taus where the curve does not follow the noise model: a
    // short-tau end shallower than what follows (an internal averaging or low-pass filter)
    // and the taus where a tone's Allan variance exceeds tone_share of the curve's.
    bool auto_range = true;
    std::vector<Tone> tones;   // SI amplitudes (detect_sensor_features)
    double tone_share = 0.03;
    // Read-off of terms the fit does not separate (docs/noise-coefficients.md): a flat run
    // must span this factor in tau to give B.
    double readoff_flat_ratio = 4.0;
    bool readoff = true;   // false: the fit's terms only (then bounded)
};

// The floor above: kRoundingFloorFactor * DBL_EPSILON * rate_abs_max * samples / m. The
// bound of the phase rounding is sqrt(2) * eps * |y|max * N / m for the estimators that
// difference the phase directly. Measured on constant signals of 256 .. 1e6 samples
// (tst_degenerate): adev, oadev, mdev, hdev and ohdev stay below 0.5 eps |y|max N / m, totdev
// (reflected phase of 3N points) reached 34 eps |y|max N / m at N = 1e6, m = N/2; the factor
// leaves a margin of 7 over that. (tdev is a time deviation, tau x mdev / sqrt 3: not a rate
// curve, not on this scale.) For real recordings the floor is far below the data: at m = 1
// it is 5.7e-14 x |y|max x N, i.e. 6e-7 of the largest sample for N = 1e7.
inline constexpr double kRoundingFloorFactor = 256.0;
double rounding_floor(const NoiseOptions& o, std::size_t m);

// `curve` holds deviations of a rate signal in rad/s (use to_rad_per_s to convert).
NoiseCoefficients estimate_noise(const std::vector<DeviationPoint>& curve, NoiseMethod method);
NoiseCoefficients estimate_noise(const std::vector<DeviationPoint>& curve, NoiseMethod method,
                                 const NoiseOptions& options);

// Unit conversion of each coefficient from SI.
struct IeeeUnits {
    static double Q_arcsec(double q_rad);
    static double N_deg_per_sqrt_h(double n_si);
    static double B_deg_per_h(double b_si);
    static double K_deg_per_h_per_sqrt_h(double k_si);
    static double R_deg_per_h2(double r_si);
};

// Term t in IEEE units: the key that names its value in the CLI's JSON and CSV and in spec
// files ("Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h", "K_deg_per_h_per_sqrt_h",
// "R_deg_per_h2"), and the conversion from SI to it (the IeeeUnits function of the term).
std::string_view ieee_key(NoiseTerm t);
using IeeeConversion = double (*)(double si);
IeeeConversion ieee_conversion(NoiseTerm t);

// Allan variance of the model at tau for the given SI coefficients (absent terms = 0).
double model_avar(const NoiseCoefficients& c, double tau);

}   // namespace gp
