#include "synthetic.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace gp::test {

std::vector<double> white_noise(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 gen(seed);
    std::vector<double> out(n);
    const double scale = 1.0 / 9007199254740992.0;   // 2^-53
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
    if (g.N > 0) {   // white rate noise with PSD N^2: per-sample std N / sqrt(dt)
        auto w = white_noise(n, seed * 4 + 1);
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.N / std::sqrt(dt) * w[i];
    }
    if (g.K > 0) {   // rate random walk: increments of std K * sqrt(dt)
        auto w = white_noise(n, seed * 4 + 2);
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) {
            acc += g.K * std::sqrt(dt) * w[i];
            rate[i] += acc;
        }
    }
    if (g.Q > 0) {   // white angle noise theta_i of std Q: the rate is its difference;
        // second differences of theta have variance 6 Q^2, so avar(tau) = 3 Q^2 / tau^2.
        auto w = white_noise(n + 1, seed * 4 + 3);
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.Q * (w[i + 1] - w[i]) / dt;
    }
    if (g.R != 0) {
        for (std::size_t i = 0; i < n; ++i) rate[i] += g.R * (i * dt);
    }
    return rate;
}

namespace {

// Correlation times and per-component variance of flicker_rate.
std::vector<double> flicker_times(double corr_min_s, double corr_max_s, int per_decade) {
    std::vector<double> t;
    if (!(corr_min_s > 0) || !(corr_max_s >= corr_min_s) || per_decade <= 0) return t;
    const int k = int(std::lround(per_decade * std::log10(corr_max_s / corr_min_s)));
    for (int i = 0; i <= k; ++i) t.push_back(corr_min_s * std::pow(10.0, double(i) / per_decade));
    return t;
}

double flicker_component_var(double B, int per_decade) {
    return B * B * std::log(10.0) / per_decade / std::numbers::pi;
}

}   // namespace

std::vector<double> flicker_rate(double B, double rate_hz, std::size_t n, std::uint64_t seed,
                                 double corr_min_s, double corr_max_s, int per_decade) {
    std::vector<double> rate(n, 0.0);
    if (B == 0 || n == 0) return rate;
    const double dt = 1.0 / rate_hz;
    const double s = std::sqrt(flicker_component_var(B, per_decade));
    const auto times = flicker_times(corr_min_s, corr_max_s, per_decade);
    for (std::size_t k = 0; k < times.size(); ++k) {
        const double phi = std::exp(-dt / times[k]);
        const double drive = s * std::sqrt(1.0 - phi * phi);
        // Streams distinct from synthesize_rate's (seed * 4 + 1..3).
        auto w = white_noise(n, seed * 4 + 0x9E3779B97F4A7C15ULL * (k + 1));
        double x = s * w[0];
        rate[0] += x;
        for (std::size_t i = 1; i < n; ++i) {
            x = phi * x + drive * w[i];
            rate[i] += x;
        }
    }
    return rate;
}

double flicker_avar(double B, double corr_min_s, double corr_max_s, int per_decade, double tau) {
    const double s2 = flicker_component_var(B, per_decade);
    double v = 0;
    for (double T : flicker_times(corr_min_s, corr_max_s, per_decade)) {
        const double x = tau / T;
        if (x < 1e-3) {   // series 2 s^2 x/3 (1 - 3x/4): avoids cancellation
            v += 2.0 * s2 * x / 3.0 * (1.0 - 0.75 * x);
        } else {
            v += 2.0 * s2 / x * (1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x));
        }
    }
    return v;
}

std::vector<double> nbs14_1000pt_freq() {
    std::vector<double> y(1000);
    std::uint64_t n = 1234567890;
    for (auto& v : y) {
        v = static_cast<double>(n) / 2147483647.0;
        n = (16807 * n) % 2147483647ULL;
    }
    return y;
}

}   // namespace gp::test
