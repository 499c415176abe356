// Thêo1 (Howe): a two-sample variance from all pairs of intervals inside a window of m
// samples, weighted by their spacing; reaches tau = 0.75 (N-1) tau0. O(N m / 2) per tau,
// summed lag by lag (each lag a contiguous, vectorisable pass), parallel over lags.
#include "extended_estimators.hpp"

#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sum_squares.hpp"

namespace gp::detail {

double theo1_variance(std::span<const double> x, std::size_t m, double tau0) {
    const std::size_t N = x.size();
    if (m < 2 || m % 2 != 0 || m > N - 1) return 0;
    const std::size_t h = m / 2, n = N - m;
    const double* p = x.data();
    // Inner sums per lag d; added in d order afterwards, so the thread count does not matter.
    std::vector<long double> per_d(h, 0.0L);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, h, 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t d = r.begin(); d != r.end(); ++d) {
                const double* a = p + (h - d);
                const double* b = p + (h + d);
                const double* e = p + m;
                per_d[d] =
                    sum_squares(
                        n, [p, a, b, e](std::size_t i) { return (p[i] + e[i]) - (a[i] + b[i]); }) /
                    static_cast<long double>(h - d);
            }
        });
    long double s = 0;
    for (long double v : per_d) s += v;
    const long double tau = static_cast<long double>(m) * tau0;
    return static_cast<double>(s / (0.75L * static_cast<long double>(n) * tau * tau));
}

double theo1_bias_ratio(int alpha, std::size_t m) {
    // Howe, Tasset: "Theo1: characterization of very long-term frequency stability",
    // EFTF 2004, table 1: Avar(0.75 m tau0) / Theo1(m) = a + b / (0.75 m)^c.
    struct Abc {
        double a, b, c;
    };
    static constexpr Abc kTable[] = {
        {2.70, -1.53, 0.85},   // alpha = -2, random-walk FM
        {1.87, -1.05, 0.79},   // -1, flicker FM
        {1.00, 0.00, 0.00},    //  0, white FM
        {0.14, 0.82, 0.30},    //  1, flicker PM
        {0.09, 0.74, 0.40},    //  2, white PM
    };
    const int a = alpha < -2 ? -2 : (alpha > 2 ? 2 : alpha);
    const Abc& k = kTable[a + 2];
    return k.a + k.b / std::pow(0.75 * static_cast<double>(m), k.c);
}

}   // namespace gp::detail
