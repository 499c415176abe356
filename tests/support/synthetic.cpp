#include "synthetic.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace gp::test {

std::vector<double> white_noise(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 gen(seed);
    std::vector<double> out(n);
    const double scale = 1.0 / 9007199254740992.0; // 2^-53
    for (std::size_t i = 0; i < n; i += 2) {
        double u1 = ((gen() >> 11) + 1) * scale;   // (0, 1]
        double u2 = (gen() >> 11) * scale;
        double r = std::sqrt(-2.0 * std::log(u1));
        out[i] = r * std::cos(2 * std::numbers::pi * u2);
        if (i + 1 < n) out[i + 1] = r * std::sin(2 * std::numbers::pi * u2);
    }
    return out;
}

std::vector<double> synthesize_rate(const SyntheticGyro& g, std::size_t n, std::uint64_t seed) {
    const double dt = 1.0 / g.rate_hz;
    std::vector<double> rate(n, g.bias);
    if (g.N > 0) {  // white rate noise with PSD N^2: per-sample std N / sqrt(dt)
        auto w = white_noise(n, seed * 4 + 1);
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.N / std::sqrt(dt) * w[i];
    }
    if (g.K > 0) {  // rate random walk: increments of std K * sqrt(dt)
        auto w = white_noise(n, seed * 4 + 2);
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) { acc += g.K * std::sqrt(dt) * w[i]; rate[i] += acc; }
    }
    if (g.Q > 0) {  // white angle noise theta_i of std Q: the rate is its difference;
        // second differences of theta have variance 6 Q^2, so avar(tau) = 3 Q^2 / tau^2.
        auto w = white_noise(n + 1, seed * 4 + 3);
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.Q * (w[i + 1] - w[i]) / dt;
    }
    if (g.R != 0) {
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.R * (i * dt);
    }
    return rate;
}

} // namespace gp::test
