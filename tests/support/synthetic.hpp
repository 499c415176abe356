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
    double Q = 0;   // rad          (quantization: white angle noise)
    double N = 0;   // rad/sqrt(s)  (angle random walk: white rate noise)
    double K = 0;   // rad/s/sqrt(s)(rate random walk)
    double R = 0;   // rad/s^2      (rate ramp)
    double bias = 0;// rad/s constant
};

// Rate samples in rad/s, each term generated exactly by its defining process.
std::vector<double> synthesize_rate(const SyntheticGyro& g, std::size_t n, std::uint64_t seed);

} // namespace gp::test
