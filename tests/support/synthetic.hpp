#pragma once
// Known-truth signals for tests and benchmarks: deterministic generators of gyro noise
// with given IEEE-952 coefficients (SI), so estimators are checked against exact theory.
#include <cstdint>
#include <vector>

namespace gp::test {

// White Gaussian noise, unit variance, from a fixed seed (std::mt19937_64 + Box-Muller
// written here so results do not depend on the standard library's distributions).
std::vector<double> white_noise(std::size_t n, std::uint64_t seed);

struct SyntheticGyro {
    double rate_hz = 100;
    double Q = 0;      // rad          (quantization: white angle noise)
    double N = 0;      // rad/sqrt(s)  (angle random walk: white rate noise)
    double K = 0;      // rad/s/sqrt(s)(rate random walk)
    double R = 0;      // rad/s^2      (rate ramp)
    double bias = 0;   // rad/s constant
};

// Rate samples in rad/s, each term generated exactly by its defining process.
std::vector<double> synthesize_rate(const SyntheticGyro& g, std::size_t n, std::uint64_t seed);

// Flicker (1/f) rate noise of IEEE-952 bias instability B [rad/s], as a sum of first-order
// Gauss-Markov processes with log-spaced correlation times T_k from corr_min_s to
// corr_max_s (`per_decade` per decade, ratio r = 10^(1/per_decade)), each of variance
// sigma_k^2 = B^2 ln(r) / pi. A GM of variance s^2 and time T has the one-sided PSD
// 4 s^2 T / (1 + (2 pi f T)^2); summed over log-spaced T (density 1/ln r in ln T) this is
// s^2 / (ln(r) f) = B^2 / (pi f) for 1/(2 pi corr_max_s) << f << 1/(2 pi corr_min_s), the
// one-sided PSD whose Allan variance is the flat (2 ln2 / pi) B^2. The Allan deviation is
// flat within ~2% for 30 corr_min_s <= tau <= corr_max_s / 10 (5% at 10 corr_min_s; the
// ripple from the discrete T_k is < 0.1% at >= 2 per decade); see flicker_avar.
// Each process is discretized exactly (x_{i+1} = phi x_i + sqrt(1 - phi^2) s w_i,
// phi = exp(-dt/T)) and starts in its stationary distribution.
std::vector<double> flicker_rate(double B, double rate_hz, std::size_t n, std::uint64_t seed,
                                 double corr_min_s, double corr_max_s, int per_decade = 4);

// Exact Allan variance of the flicker_rate process (continuous-time GM sum) at tau:
// per component (2 s^2 T / tau) [1 - T/(2 tau) (3 - 4 e^{-tau/T} + e^{-2 tau/T})].
double flicker_avar(double B, double corr_min_s, double corr_max_s, int per_decade, double tau);

// NBS14 1000-point frequency set (SP 1065): the "minimal standard" Lehmer generator from
// n[0] = 1234567890, y[i] = n[i] / 2147483647.
std::vector<double> nbs14_1000pt_freq();

}   // namespace gp::test
