// The SP 1065 total estimators of the modified Allan and Hadamard variances (MTOT, HTOT).
// Each 3m-sample window is detrended and reflected on its own. Two algorithms: term by term
// (O(m) per window, every term O(1) from cumulative sums of the extended window), used for
// m < 16, and sums of products of the samples' cumulative sum, O(N) per tau (below).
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

}   // namespace

// ---------------------------------------------------------------------------------------
// O(N) per tau. With X the cumulative sum of the samples and T(q) = X[n+q] - X[n] - s_n q(q-1)/2
// the cumulative sum of a detrended window, every term is
//   D(n, j) = sum_k c_k X[n + o_k + d_k t] + A X[n + L] - K X[n] - s_n rho(t)
// on each of the six ranges j = r m + t (t < m) over which the four points j + k m stay in one
// part of the extended window; d_k = +-1 (the position moves with t, forwards or backwards),
// rho is quadratic in t. The sum over windows and t of D^2 then splits into sums of products of
// X at positions moving together (trapezoid-weighted lagged products), against each other
// (parity-split prefix sums), against a fixed position (prefix sums), and the slope terms
// (moment prefix sums): O(windows + m) per block of windows, O(N) per tau. For precision each
// block works on its own cumulative sum with a quadratic removed (D is blind to a quadratic in
// X: it is a line in the samples, which the window's slope removes exactly).
namespace {

struct Move {
    long double c;
    long o;
    int d;
};   // c X[n + o + d t]
struct Range {
    std::vector<Move> terms;   // moving (d = +-1) and fixed (d = 0) positions
    long double rho0 = 0, rho1 = 0, rho2 = 0, rho_sum = 0, rho_sq = 0;
};

std::vector<Range> make_ranges(std::size_t m) {
    const long L = static_cast<long>(3 * m), M = static_cast<long>(m);
    auto Q = [](long double q) { return q * (q - 1) / 2; };
    static constexpr int w[4] = {-1, 3, -3, 1};
    std::vector<Range> out(6);
    for (long r = 0; r < 6; ++r) {
        Range& R = out[static_cast<std::size_t>(r)];
        long double A = 0, K = 0;
        long offs[4], dirs[4];
        int sig[4];
        for (long k = 0; k < 4; ++k) {
            const long seg = (r + k) / 3;   // part of the extended window holding j + k m
            const int a = seg == 2 ? 3 : 1, sg = seg == 1 ? 1 : -1;
            // phi = L - p, p - L, 3L - p with p = j + k m = (r + k) m + t
            const long base = (r + k) * M;
            offs[k] = seg == 0 ? L - base : (seg == 1 ? base - L : 3 * L - base);
            dirs[k] = seg == 1 ? 1 : -1;
            sig[k] = sg;
            A += w[k] * a;
            K += w[k] * (a + sg);
            R.terms.push_back(
                {static_cast<long double>(w[k] * sg), offs[k], static_cast<int>(dirs[k])});
        }
        if (A != 0) R.terms.push_back({A, L, 0});
        if (K != 0) R.terms.push_back({-K, 0, 0});
        auto rho = [&](long t) {
            long double v = 0;
            for (long k = 0; k < 4; ++k) {
                const long seg = (r + k) / 3;
                const int a = seg == 2 ? 3 : 1;
                v += w[k] * (a * Q(static_cast<long double>(L)) +
                             sig[k] * Q(static_cast<long double>(offs[k] + dirs[k] * t)));
            }
            return v;
        };
        const long double r0 = rho(0), r1 = rho(1), r2 = rho(2);
        R.rho0 = r0;
        R.rho2 = (r2 - 2 * r1 + r0) / 2;
        R.rho1 = r1 - r0 - R.rho2;
        for (long t = 0; t < M; ++t) {
            const long double v = rho(t);
            R.rho_sum += v;
            R.rho_sq += v * v;
        }
    }
    return out;
}

// Sum over windows n in [n0, n0 + nb) and all 6m terms of D^2. Double precision suffices:
// within a block every value is local (a few 3m-sample sums after the quadratic is removed).
using Real = double;

Real block_sum(const double* v, std::size_t n0, std::size_t nb, std::size_t m,
               const std::vector<Range>& ranges, std::vector<Real>& X, std::vector<Real>& PS,
               std::vector<Real>& PP, std::vector<Real>& M1, std::vector<Real>& M2,
               std::vector<Real>& sl) {
    const long L = static_cast<long>(3 * m), nbl = static_cast<long>(nb), M = static_cast<long>(m);
    const std::size_t S = nb + static_cast<std::size_t>(L);   // X[0..S)
    X.assign(S, 0);
    // Samples relative to the block's first one (a constant in the samples is a line in X).
    const double v0 = v[n0];
    for (std::size_t k = 1; k < S; ++k) X[k] = X[k - 1] + (v[n0 + k - 1] - v0);
    {   // remove the quadratic through the first, middle and last point
        const Real k1 = static_cast<Real>((S - 1) / 2), k2 = static_cast<Real>(S - 1);
        const Real y0 = X[0], y1 = X[(S - 1) / 2], y2 = X[S - 1];
        const Real b2 = k1 > 0 && k2 > k1 ? ((y2 - y0) / k2 - (y1 - y0) / k1) / (k2 - k1) : 0;
        const Real b1 = k1 > 0 ? (y1 - y0) / k1 - b2 * k1 : 0;
        for (std::size_t k = 0; k < S; ++k) {
            const Real kk = static_cast<Real>(k);
            X[k] -= y0 + b1 * kk + b2 * kk * kk;
        }
    }
    PS.assign(S + 1, 0);
    PP.assign(S + 2, 0);
    M1.assign(S + 1, 0);
    M2.assign(S + 1, 0);
    for (std::size_t k = 0; k < S; ++k) {
        const Real kk = static_cast<Real>(k);
        PS[k + 1] = PS[k] + X[k];
        M1[k + 1] = M1[k] + kk * X[k];
        M2[k + 1] = M2[k] + kk * kk * X[k];
        PP[k + 2] = PP[k] + X[k];   // PP[k] = X[k-2] + X[k-4] + ...
    }
    const std::size_t h1 = static_cast<std::size_t>(L) / 2,
                      h2 = (static_cast<std::size_t>(L) + 1) / 2;
    sl.assign(nb, 0);
    Real ss = 0;
    for (std::size_t n = 0; n < nb; ++n) {
        const Real mean1 = (X[n + h1] - X[n]) / static_cast<Real>(h1);
        const Real mean2 = (X[n + static_cast<std::size_t>(L)] - X[n + h2]) /
                           static_cast<Real>(static_cast<std::size_t>(L) - h2);
        sl[n] = (mean2 - mean1) / static_cast<Real>(h2);
        ss += sl[n] * sl[n];
    }
    auto Xa = [&](long k) { return X[static_cast<std::size_t>(k)]; };
    auto range_sum = [&](long a, long b) {
        return PS[static_cast<std::size_t>(b + 1)] - PS[static_cast<std::size_t>(a)];
    };
    auto parity_sum = [&](long a, long b) {   // X[a] + X[a+2] + ... + X[b], a <= b, same parity
        return PP[static_cast<std::size_t>(b + 2)] - PP[static_cast<std::size_t>(a)];
    };
    // sum over n < nb, t < m of Z_a Z_b
    auto pair = [&](const Move& a, const Move& b) -> Real {
        Real s = 0;
        if (a.d == 0 && b.d == 0) {
            for (long n = 0; n < nbl; ++n) s += Xa(n + a.o) * Xa(n + b.o);
            return s * M;
        }
        if (a.d == 0 || b.d == 0) {
            const Move& f = a.d == 0 ? a : b;
            const Move& g = a.d == 0 ? b : a;
            for (long n = 0; n < nbl; ++n) {
                const long c = n + g.o;
                s += Xa(n + f.o) * (g.d > 0 ? range_sum(c, c + M - 1) : range_sum(c - M + 1, c));
            }
            return s;
        }
        if (a.d == b.d) {   // u = n + d t
            const int d = a.d;
            const long ulo = d > 0 ? 0 : -(M - 1), uhi = d > 0 ? nbl - 1 + M - 1 : nbl - 1;
            for (long u = ulo; u <= uhi; ++u) {
                long tlo, thi;
                if (d > 0) {
                    tlo = std::max(0L, u - nbl + 1);
                    thi = std::min(M - 1, u);
                } else {
                    tlo = std::max(0L, -u);
                    thi = std::min(M - 1, nbl - 1 - u);
                }
                if (thi < tlo) continue;
                s += static_cast<Real>(thi - tlo + 1) * Xa(u + a.o) * Xa(u + b.o);
            }
            return s;
        }
        const Move& f = a.d > 0 ? a : b;                // forwards: X[n + o_f + t]
        const Move& g = a.d > 0 ? b : a;                // backwards: X[n + o_g - t]
        for (long p = 0; p <= nbl - 1 + M - 1; ++p) {   // p = n + t, n - t = p - 2t
            const long tlo = std::max(0L, p - nbl + 1), thi = std::min(M - 1, p);
            if (thi < tlo) continue;
            s += Xa(p + f.o) * parity_sum(p - 2 * thi + g.o, p - 2 * tlo + g.o);
        }
        return s;
    };
    Real total = 0;
    for (const Range& R : ranges) {
        const auto& T = R.terms;
        for (std::size_t i = 0; i < T.size(); ++i)
            for (std::size_t k = i; k < T.size(); ++k)
                total += (i == k ? 1 : 2) * T[i].c * T[k].c * pair(T[i], T[k]);
        // slope terms: -2 sum_a c_a sum_n s_n sum_t rho(t) Z_a + sum_n s_n^2 sum_t rho^2
        for (const Move& a : T) {
            Real s = 0;
            for (long n = 0; n < nbl; ++n) {
                const long c = n + a.o;
                Real z;
                if (a.d == 0) {
                    z = R.rho_sum * Xa(c);
                } else {
                    const long lo = a.d > 0 ? c : c - M + 1, hi = a.d > 0 ? c + M - 1 : c;
                    const Real cc = static_cast<Real>(c);
                    const Real s0 =
                        PS[static_cast<std::size_t>(hi + 1)] - PS[static_cast<std::size_t>(lo)];
                    const Real s1 =
                        M1[static_cast<std::size_t>(hi + 1)] - M1[static_cast<std::size_t>(lo)];
                    const Real s2 =
                        M2[static_cast<std::size_t>(hi + 1)] - M2[static_cast<std::size_t>(lo)];
                    // t = d (k - c): sum rho0 X + rho1 d (k - c) X + rho2 (k - c)^2 X
                    z = R.rho0 * s0 + R.rho1 * a.d * (s1 - cc * s0) +
                        R.rho2 * (s2 - 2 * cc * s1 + cc * cc * s0);
                }
                s += sl[static_cast<std::size_t>(n)] * z;
            }
            total -= 2 * a.c * s;
        }
        total += R.rho_sq * ss;
    }
    return total;
}

}   // namespace

long double total_mean_square_fast(std::span<const double> v, std::size_t m) {
    const std::size_t L = 3 * m;
    if (m == 0 || v.size() < L) return 0;
    const std::size_t windows = v.size() - L + 1;
    const auto ranges = make_ranges(m);
    const std::size_t B =
        L;   // windows per block: positions within a block stay within 2L of its origin
    const std::size_t blocks = (windows + B - 1) / B;
    std::vector<long double> part(blocks, 0.0L);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          std::vector<Real> X, PS, PP, M1, M2, sl;
                          for (std::size_t b = r.begin(); b != r.end(); ++b) {
                              const std::size_t n0 = b * B, nb = std::min(windows, n0 + B) - n0;
                              part[b] =
                                  block_sum(v.data(), n0, nb, m, ranges, X, PS, PP, M1, M2, sl);
                          }
                      });
    long double total = 0;
    for (long double p : part) total += p;
    const long double md = static_cast<long double>(m);
    return total / (md * md * 6.0L * md * static_cast<long double>(windows));
}

long double total_mean_square_direct(std::span<const double> v, std::size_t m) {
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
                              const std::size_t w0 = ch * per_chunk,
                                                w1 = std::min(windows, w0 + per_chunk);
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

long double total_mean_square(std::span<const double> v, std::size_t m) {
    // Below m = 16 the 6m terms of a window cost less than the ~160 sums of products per
    // window of the O(N) path.
    return m < 16 ? total_mean_square_direct(v, m) : total_mean_square_fast(v, m);
}

}   // namespace gp::detail
