// The SP 1065 total estimators of the modified Allan and Hadamard variances (MTOT, HTOT).
// Each 3m-sample window is detrended and reflected on its own, so no term can be shared
// between windows: the cost is O(m) per window with every term O(1) from cumulative sums
// of the extended window, O(N m) per tau, parallel over windows.
#include "extended_estimators.hpp"

#include <algorithm>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace gp::detail {

namespace {

// Sum over the 6m terms of one window (v: its 3m samples) of ((A1 - 2A2 + A3)/m)^2.
// c: scratch of 9m + 1 values, t: scratch of 3m + 1.
double window_square_sum(const double* v, std::size_t m, double* t, double* c) {
    const std::size_t L = 3 * m;
    // Cumulative sums of v - v[0]: the constant survives the reflection and is cancelled by
    // the second difference anyway; removing it keeps the cumulative sums small.
    const double v0 = v[0];
    t[0] = 0;
    for (std::size_t i = 0; i < L; ++i) t[i + 1] = t[i] + (v[i] - v0);
    // Half-average slope: means of the first floor(L/2) and the last floor(L/2) samples,
    // whose centres are ceil(L/2) samples apart.
    const std::size_t h1 = L / 2, h2 = (L + 1) / 2;
    const double mean1 = t[h1] / static_cast<double>(h1);
    const double mean2 = (t[L] - t[h2]) / static_cast<double>(L - h2);
    const double s = (mean2 - mean1) / static_cast<double>(h2);
    // T(q) = sum_{i<q} (v_i - v_0 - s i)
    for (std::size_t q = 0; q <= L; ++q) {
        const double dq = static_cast<double>(q);
        t[q] -= s * dq * (dq - 1) * 0.5;
    }
    // Cumulative sums of the extended sequence [reversed, window, reversed] (9m samples).
    const double tl = t[L];
    for (std::size_t p = 0; p <= L; ++p) c[p] = tl - t[L - p];
    for (std::size_t p = 1; p <= L; ++p) c[L + p] = tl + t[p];
    for (std::size_t p = 1; p <= L; ++p) c[2 * L + p] = 3 * tl - t[L - p];
    const double* c1 = c + m;
    const double* c2 = c + 2 * m;
    const double* c3 = c + 3 * m;
    double a[4] = {0, 0, 0, 0};
    const std::size_t n = 6 * m;
    std::size_t j = 0;
    for (; j + 4 <= n; j += 4)
        for (std::size_t k = 0; k < 4; ++k) {
            const double d = (c3[j + k] - c[j + k]) - 3.0 * (c2[j + k] - c1[j + k]);
            a[k] += d * d;
        }
    for (; j < n; ++j) {
        const double d = (c3[j] - c[j]) - 3.0 * (c2[j] - c1[j]);
        a[0] += d * d;
    }
    const double md = static_cast<double>(m);
    return ((a[0] + a[1]) + (a[2] + a[3])) / (md * md);
}

} // namespace

long double total_mean_square(std::span<const double> v, std::size_t m) {
    const std::size_t L = 3 * m;
    if (m == 0 || v.size() < L) return 0;
    const std::size_t windows = v.size() - L + 1;
    // Chunks of about 2^16 sample-operations, fixed by m alone (not by the thread count).
    const std::size_t per_chunk = std::max<std::size_t>(1, (std::size_t(1) << 16) / m);
    const std::size_t chunks = (windows + per_chunk - 1) / per_chunk;
    std::vector<long double> part(chunks, 0.0L);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<double> t(L + 1), c(3 * L + 1);
        for (std::size_t ch = r.begin(); ch != r.end(); ++ch) {
            const std::size_t w0 = ch * per_chunk, w1 = std::min(windows, w0 + per_chunk);
            long double acc = 0;
            for (std::size_t w = w0; w < w1; ++w)
                acc += window_square_sum(v.data() + w, m, t.data(), c.data());
            part[ch] = acc;
        }
    });
    long double total = 0;
    for (long double p : part) total += p;
    return total / (6.0L * static_cast<long double>(m) * static_cast<long double>(windows));
}

} // namespace gp::detail
