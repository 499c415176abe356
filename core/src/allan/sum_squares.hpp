#pragma once
// Deterministic sum of squares shared by the Allan-family estimators.
#include <algorithm>
#include <cstddef>

namespace gp::detail {

// Sum of term(i)^2 for i in [0, n): four interleaved double accumulators inside blocks
// of 2048 terms (vectorisable, exact same order on every run), blocks added in long double.
template <class Term>
long double sum_squares(std::size_t n, Term term) {
    constexpr std::size_t kBlock = 2048;
    long double total = 0;
    std::size_t i = 0;
    while (i < n) {
        const std::size_t end = std::min(n, i + kBlock);
        double a[4] = {0, 0, 0, 0};
        for (; i + 4 <= end; i += 4) {
            for (int k = 0; k < 4; ++k) {
                const double d = term(i + static_cast<std::size_t>(k));
                a[k] += d * d;
            }
        }
        for (; i < end; ++i) {
            const double d = term(i);
            a[0] += d * d;
        }
        total += static_cast<long double>((a[0] + a[1]) + (a[2] + a[3]));
    }
    return total;
}

}   // namespace gp::detail
