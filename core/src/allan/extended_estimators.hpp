#pragma once
// The total family (SP 1065 MTOT, HTOT) and Theo1: sums behind compute_deviation.
#include <cstddef>
#include <span>

namespace gp::detail {

// Mean over the len - 3m + 1 windows of 3m samples of v of the mean over the 6m terms of
// ((A1 - 2 A2 + A3) / m)^2, A1..A3 consecutive m-sums of the window after its half-average
// slope is removed and it is extended by uninverted even reflection to 9m samples. On phase
// this is 2 tau^2 Mod Totvar; on rate it is 6 Htotvar. Parallel over fixed chunks of
// windows, chunk sums added in order: independent of the thread count.
long double total_mean_square(std::span<const double> v, std::size_t m);
// The two algorithms behind it: O(N m) term by term, and O(N) by sums of products (below).
long double total_mean_square_direct(std::span<const double> v, std::size_t m);
long double total_mean_square_fast(std::span<const double> v, std::size_t m);

// Theo1 variance of phase x at even m >= 2 (SP 1065):
// 1/(0.75 (N-m) (m tau0)^2) sum_{i<N-m} sum_{d<m/2} [(x_i - x_{i+m/2-d}) + (x_{i+m} - x_{i+m/2+d})]^2 / (m/2-d).
double theo1_variance(std::span<const double> x, std::size_t m, double tau0);

// Howe's Thêo1 bias Avar/Theo1 = a + b / (0.75 m)^c for the noise exponent alpha
// (white PM .. random-walk FM; 1 for white FM).
double theo1_bias_ratio(int alpha, std::size_t m);

}   // namespace gp::detail
