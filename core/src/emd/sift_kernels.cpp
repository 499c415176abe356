// Vectorised kernels of the sift: the extrema scan, the envelope evaluation and the mean
// subtraction, each with an AVX-512 and an AVX2 clone chosen at run time and a scalar fallback
// (builds use no -march flags). Every clone performs exactly the arithmetic of the scalar code,
// in the same order per sample, so all paths give bit-identical results. FMA contraction is
// switched off for this file: with AVX-512 enabled GCC would otherwise fuse a*b+c, which
// rounds differently (tst_sift_kernels and tst_emd_reference check every path).
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>

#include "emd/emd_detail.hpp"

#if defined(__clang__)
// clang does not know the GCC pragma; this one switches contraction off for the whole file
// (without it clang 14 -O3 emits 66 FMA instructions here, with it none).
#pragma clang fp contract(off)
#else
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
#endif
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gp::detail {

namespace {

int detect_simd_level() {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt")) return 2;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt")) return 1;
    return 0;
}

const int g_best_level = detect_simd_level();
std::atomic<int> g_level{g_best_level};

// ---------------------------------------------------------------- extrema scan
// Scalar scan of interior samples i..b-1 (see scan_range); the reference arithmetic of every
// clone.
inline void scan_scalar_range(const double* p, std::size_t i, std::size_t b, ScanPart& st) {
    if (i >= b) return;
    std::size_t nmax = st.nmax, nmin = st.nmin, zc = st.zc;
    unsigned bad = 0;
    double* mp = st.mp;
    double* mv = st.mv;
    double* np = st.np;
    double* nv = st.nv;
    double prev = p[i - 1], cur = p[i];
    for (; i < b; ++i) {
        const double next = p[i + 1];
        const unsigned up = cur > prev, down = cur < prev;
        const unsigned up2 = next > cur, down2 = next < cur;
        bad |= (next == cur) | (cur == 0.0);
        zc += (prev < 0.0) != (cur < 0.0);
        mp[nmax] = double(i);
        mv[nmax] = cur;
        nmax += up & down2;
        np[nmin] = double(i);
        nv[nmin] = cur;
        nmin += down & up2;
        prev = cur;
        cur = next;
    }
    st.nmax = nmax;
    st.nmin = nmin;
    st.zc = zc;
    st.bad = st.bad || bad != 0;
}

// Whole vectors of samples from i while they end at or before b; returns the first sample
// not scanned (the scalar loop does the rest).
template <bool Zc>
__attribute__((target("avx512f,popcnt"))) std::size_t scan_avx512(const double* p, std::size_t i,
                                                                  std::size_t b, ScanPart& st) {
    const __m512d zero = _mm512_setzero_pd();
    const __m512d eight = _mm512_set1_pd(8.0);
    __m512d pos = _mm512_add_pd(_mm512_set1_pd(double(i)), _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7));
    std::size_t nmax = st.nmax, nmin = st.nmin, zc = st.zc;
    double* mp = st.mp;
    double* mv = st.mv;
    double* np = st.np;
    double* nv = st.nv;
    __mmask8 bad = 0;
    for (; i + 8 <= b; i += 8) {
        const __m512d prev = _mm512_loadu_pd(p + i - 1);
        const __m512d cur = _mm512_loadu_pd(p + i);
        const __m512d next = _mm512_loadu_pd(p + i + 1);
        const __mmask8 up = _mm512_cmp_pd_mask(cur, prev, _CMP_GT_OQ);
        const __mmask8 down = _mm512_cmp_pd_mask(cur, prev, _CMP_LT_OQ);
        const __mmask8 up2 = _mm512_cmp_pd_mask(next, cur, _CMP_GT_OQ);
        const __mmask8 down2 = _mm512_cmp_pd_mask(next, cur, _CMP_LT_OQ);
        bad |=
            _mm512_cmp_pd_mask(next, cur, _CMP_EQ_OQ) | _mm512_cmp_pd_mask(cur, zero, _CMP_EQ_OQ);
        if constexpr (Zc) {
            const __mmask8 sp = _mm512_cmp_pd_mask(prev, zero, _CMP_LT_OQ);
            const __mmask8 sc = _mm512_cmp_pd_mask(cur, zero, _CMP_LT_OQ);
            zc += unsigned(__builtin_popcount(unsigned(sp ^ sc)));
        }
        const __mmask8 mx = up & down2, mn = down & up2;
        _mm512_storeu_pd(mp + nmax, _mm512_maskz_compress_pd(mx, pos));
        _mm512_storeu_pd(mv + nmax, _mm512_maskz_compress_pd(mx, cur));
        nmax += unsigned(__builtin_popcount(mx));
        _mm512_storeu_pd(np + nmin, _mm512_maskz_compress_pd(mn, pos));
        _mm512_storeu_pd(nv + nmin, _mm512_maskz_compress_pd(mn, cur));
        nmin += unsigned(__builtin_popcount(mn));
        pos = _mm512_add_pd(pos, eight);
    }
    st.nmax = nmax;
    st.nmin = nmin;
    st.zc = zc;
    st.bad = st.bad || bad != 0;
    return i;
}

// Permutation (32-bit lane indices) moving the doubles selected by a 4-bit mask to the front.
constexpr std::array<std::array<std::int32_t, 8>, 16> make_compress_lut() {
    std::array<std::array<std::int32_t, 8>, 16> lut{};
    for (int m = 0; m < 16; ++m) {
        int o = 0;
        for (int k = 0; k < 4; ++k)
            if (m & (1 << k)) {
                lut[m][2 * o] = 2 * k;
                lut[m][2 * o + 1] = 2 * k + 1;
                ++o;
            }
    }
    return lut;
}
alignas(32) constexpr auto kCompressLut = make_compress_lut();

__attribute__((target("avx2,popcnt"))) inline __m256d compress4(__m256d v, int mask) {
    const __m256i idx =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompressLut[std::size_t(mask)].data()));
    return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), idx));
}

template <bool Zc>
__attribute__((target("avx2,popcnt"))) std::size_t scan_avx2(const double* p, std::size_t i,
                                                             std::size_t b, ScanPart& st) {
    const __m256d zero = _mm256_setzero_pd();
    const __m256d four = _mm256_set1_pd(4.0);
    __m256d pos = _mm256_add_pd(_mm256_set1_pd(double(i)), _mm256_setr_pd(0, 1, 2, 3));
    std::size_t nmax = st.nmax, nmin = st.nmin, zc = st.zc;
    double* mp = st.mp;
    double* mv = st.mv;
    double* np = st.np;
    double* nv = st.nv;
    int bad = 0;
    for (; i + 4 <= b; i += 4) {
        const __m256d l = _mm256_loadu_pd(p + i - 1), c = _mm256_loadu_pd(p + i),
                      r = _mm256_loadu_pd(p + i + 1);
        // Maximum: c > l and r < c; minimum: c < l and r > c (ordered compares, as scalar).
        const int mx = _mm256_movemask_pd(
            _mm256_and_pd(_mm256_cmp_pd(c, l, _CMP_GT_OQ), _mm256_cmp_pd(r, c, _CMP_LT_OQ)));
        const int mn = _mm256_movemask_pd(
            _mm256_and_pd(_mm256_cmp_pd(c, l, _CMP_LT_OQ), _mm256_cmp_pd(r, c, _CMP_GT_OQ)));
        bad |= _mm256_movemask_pd(
            _mm256_or_pd(_mm256_cmp_pd(r, c, _CMP_EQ_OQ), _mm256_cmp_pd(c, zero, _CMP_EQ_OQ)));
        if constexpr (Zc)
            zc += unsigned(__builtin_popcount(unsigned(_mm256_movemask_pd(_mm256_xor_pd(
                _mm256_cmp_pd(l, zero, _CMP_LT_OQ), _mm256_cmp_pd(c, zero, _CMP_LT_OQ))))));
        _mm256_storeu_pd(mp + nmax, compress4(pos, mx));
        _mm256_storeu_pd(mv + nmax, compress4(c, mx));
        nmax += unsigned(__builtin_popcount(unsigned(mx)));
        _mm256_storeu_pd(np + nmin, compress4(pos, mn));
        _mm256_storeu_pd(nv + nmin, compress4(c, mn));
        nmin += unsigned(__builtin_popcount(unsigned(mn)));
        pos = _mm256_add_pd(pos, four);
    }
    st.nmax = nmax;
    st.nmin = nmin;
    st.zc = zc;
    st.bad = st.bad || bad != 0;
    return i;
}

// The scan kernels by level, for the fused scan of sift_blocks (st.no_zc: skip the sign
// changes, which the scalar tail still counts; the caller ignores zc then).
struct ScanAvx512 {
    static std::size_t run(const double* p, std::size_t i, std::size_t b, ScanPart& st) {
        return st.no_zc ? scan_avx512<false>(p, i, b, st) : scan_avx512<true>(p, i, b, st);
    }
};
struct ScanAvx2 {
    static std::size_t run(const double* p, std::size_t i, std::size_t b, ScanPart& st) {
        return st.no_zc ? scan_avx2<false>(p, i, b, st) : scan_avx2<true>(p, i, b, st);
    }
};

// ---------------------------------------------------------------- envelope evaluation
// End (exclusive) of the samples of piece j, as in spline_for_each.
inline std::size_t piece_end(const double* kx, std::size_t j, std::size_t m, std::size_t n) {
    if (j + 2 == m) return n;
    const double e = __builtin_ceil(kx[j + 1]);
    return e <= 0.0 ? 0 : (e >= double(n) ? n : static_cast<std::size_t>(e));
}

// The piece that holds sample t (the smallest j with piece_end(j) > t; piece_end does not
// decrease with j): where the whole-signal loop stands when it reaches t.
inline std::size_t first_piece(const double* kx, std::size_t m, std::size_t n, std::size_t t) {
    if (m < 2 || t == 0) return 0;
    std::size_t lo = 0, hi = m - 2;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (piece_end(kx, mid, m, n) > t)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

// The linear and cubic coefficients of every piece, exactly as spline_for_each forms them.
inline void piece_coefficients(const double* kx, const double* ky, const double* M, std::size_t m,
                               double* B, double* D) {
    for (std::size_t j = 0; j + 1 < m; ++j) {
        const double h = kx[j + 1] - kx[j];
        const double m0 = M[j], m1 = M[j + 1];
        D[j] = (m1 - m0) / (6.0 * h);
        B[j] = (ky[j + 1] - ky[j]) / h - h * (2.0 * m0 + m1) / 6.0;
    }
}

// GCC vector types: the operators compile to the instruction set of the function they are
// inlined into (zmm in the AVX-512 clone, ymm in the AVX2 one).
typedef double V8 __attribute__((vector_size(64)));
typedef double V4 __attribute__((vector_size(32)));

// Envelope evaluation, resumable for one block: evaluates samples [t, t1) into out[t - t0],
// continuing at piece j; on return t == t1 (or n) and j is the piece that holds t. A vector
// crossing t1 is cut there (its lanes past t1 go to the slack of out) and resumed at t1 by the
// next block, so every sample gets the value the whole-signal loop gives it. Whole vectors
// are written from the first sample of each piece; the tail of a vector beyond the piece is
// overwritten by the next piece, so out needs kSimdSlack entries beyond t1 - t0.
template <class V, std::size_t W>
__attribute__((always_inline)) inline void eval_range(const double* kx, const double* ky,
                                                      const double* M, const double* B,
                                                      const double* D, std::size_t m, std::size_t n,
                                                      std::size_t& j, std::size_t& t,
                                                      std::size_t t0, std::size_t t1, double* out) {
    if (m == 1) {
        for (; t < t1; ++t) out[t - t0] = ky[0];
        return;
    }
    V iota;
    for (std::size_t k = 0; k < W; ++k) iota[k] = double(k);
    while (t < t1 && j + 1 < m) {
        const std::size_t tend = piece_end(kx, j, m, n);
        if (tend <= t) {
            ++j;
            continue;
        }
        const std::size_t stop = tend < t1 ? tend : t1;
        const double x0 = kx[j], y0 = ky[j], b = B[j], c = 0.5 * M[j], d = D[j];
        V tv = double(t) + iota;
        for (; t < stop; t += W) {
            const V s = tv - x0;
            const V v = y0 + s * (b + s * (c + s * d));
            __builtin_memcpy(out + (t - t0), &v, sizeof v);
            tv += double(W);
        }
        if (tend <= t1) {
            t = tend;
            ++j;
        } else {
            t = t1;
        }
    }
}

// ---------------------------------------------------------------- mean subtraction
// mean = 0.5 * (up + lo) [* w]; up[t] = mean; out[t] = h[t] - mean.
template <bool Weighted>
inline void mean_scalar_from(std::size_t t, const double* h, double* up, const double* lo,
                             const double* w, double* out, std::size_t n) {
    for (; t < n; ++t) {
        double mean = 0.5 * (up[t] + lo[t]);
        if constexpr (Weighted) mean *= w[t];
        up[t] = mean;
        out[t] = h[t] - mean;
    }
}

template <class V, bool Weighted>
__attribute__((always_inline)) inline void mean_vec(const double* h, double* up, const double* lo,
                                                    const double* w, double* out, std::size_t n) {
    constexpr std::size_t W = sizeof(V) / sizeof(double);
    std::size_t t = 0;
    for (; t + W <= n; t += W) {
        V u, l, ht;
        __builtin_memcpy(&u, up + t, sizeof u);
        __builtin_memcpy(&l, lo + t, sizeof l);
        __builtin_memcpy(&ht, h + t, sizeof ht);
        V mean = 0.5 * (u + l);
        if constexpr (Weighted) {
            V wt;
            __builtin_memcpy(&wt, w + t, sizeof wt);
            mean *= wt;
        }
        const V o = ht - mean;
        __builtin_memcpy(up + t, &mean, sizeof mean);
        __builtin_memcpy(out + t, &o, sizeof o);
    }
    mean_scalar_from<Weighted>(t, h, up, lo, w, out, n);
}

// Block-fused sift of samples [tb, te): per block of kSiftBlock samples both envelopes go to
// small buffers (L1-resident), then out = h - mean and the SD sums in sample order, as the
// whole-signal passes; with Scan the finished samples of out are scanned for extrema while the
// block is still in L1 (sample i needs out[i + 1], so the scan lags one sample behind).
template <class V, bool Weighted, bool Scan, class ScanK>
__attribute__((always_inline)) inline void sift_blocks(
    const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
    const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks, double* w, bool sums,
    double* bu, double* bl, double* num, double* den, ScanPart* scan) {
    constexpr std::size_t W = sizeof(V) / sizeof(double);
    std::size_t ju = first_piece(up.x, up.m, n, tb), tu = tb;
    std::size_t jl = first_piece(lo.x, lo.m, n, tb), tl = tb;
    std::size_t cursor[2] = {0, 0};
    double sn = 0, sd = 0;
    std::size_t next_scan = tb + 1;
    for (std::size_t t0 = tb; t0 < te; t0 += kSiftBlock) {
        const std::size_t t1 = t0 + kSiftBlock < te ? t0 + kSiftBlock : te;
        eval_range<V, W>(up.x, up.y, up.M, up.B, up.D, up.m, n, ju, tu, t0, t1, bu);
        eval_range<V, W>(lo.x, lo.y, lo.M, lo.B, lo.D, lo.m, n, jl, tl, t0, t1, bl);
        const std::size_t len = t1 - t0;
        if constexpr (Weighted) fill_local_weights(*marks, t0, t1, w, cursor);
        mean_vec<V, Weighted>(h + t0, bu, bl, w, out + t0, len);
        if (sums) {
            const double* ht = h + t0;
            for (std::size_t k = 0; k < len; ++k) {
                sn += bu[k] * bu[k];
                sd += ht[k] * ht[k];
            }
        }
        if constexpr (Scan) {
            if (t1 - 1 > next_scan) {
                const std::size_t i = ScanK::run(out, next_scan, t1 - 1, *scan);
                scan_scalar_range(out, i, t1 - 1, *scan);
                next_scan = t1 - 1;
            }
        }
    }
    *num = sn;
    *den = sd;
}

template <class V, class ScanK>
__attribute__((always_inline)) inline void sift_dispatch(
    const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
    const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks, double* w, bool sums,
    double* bu, double* bl, double* num, double* den, ScanPart* scan) {
    if (marks) {
        if (scan)
            sift_blocks<V, true, true, ScanK>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl,
                                              num, den, scan);
        else
            sift_blocks<V, true, false, ScanK>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl,
                                               num, den, scan);
    } else {
        if (scan)
            sift_blocks<V, false, true, ScanK>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl,
                                               num, den, scan);
        else
            sift_blocks<V, false, false, ScanK>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl,
                                                num, den, scan);
    }
}

__attribute__((target("avx512f,popcnt"))) void sift_avx512(
    const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
    const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks, double* w, bool sums,
    double* bu, double* bl, double* num, double* den, ScanPart* scan) {
    sift_dispatch<V8, ScanAvx512>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl, num, den,
                                  scan);
}

__attribute__((target("avx2,popcnt"))) void sift_avx2(
    const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
    const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks, double* w, bool sums,
    double* bu, double* bl, double* num, double* den, ScanPart* scan) {
    sift_dispatch<V4, ScanAvx2>(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl, num, den, scan);
}

__attribute__((target("avx512f"))) void pieces_avx512(const EnvelopeKnots& e) {
    piece_coefficients(e.x, e.y, e.M, e.m, e.B, e.D);
}
__attribute__((target("avx2"))) void pieces_avx2(const EnvelopeKnots& e) {
    piece_coefficients(e.x, e.y, e.M, e.m, e.B, e.D);
}

}   // namespace

int simd_level() { return g_level.load(std::memory_order_relaxed); }

int force_simd_level(int level) {
    const int clamped = std::clamp(level, 0, g_best_level);
    return g_level.exchange(clamped);
}

void scan_range(const double* p, std::size_t a, std::size_t b, ScanPart& part) {
    std::size_t i = a;
    if (i < b) {
        switch (simd_level()) {
            case 2:
                i = ScanAvx512::run(p, i, b, part);
                break;
            case 1:
                i = ScanAvx2::run(p, i, b, part);
                break;
            default:
                break;
        }
    }
    scan_scalar_range(p, i, b, part);
}

ExtremaCounts scan_extrema_fast(std::span<const double> x, double* max_pos, double* max_val,
                                double* min_pos, double* min_val, bool* bad) {
    const double* p = x.data();
    const std::size_t n = x.size();
    ScanPart st;
    st.mp = max_pos + kLeftSlots;
    st.mv = max_val + kLeftSlots;
    st.np = min_pos + kLeftSlots;
    st.nv = min_val + kLeftSlots;
    st.bad = (p[0] == p[1]) | (p[0] == 0.0) | (p[n - 1] == 0.0);
    scan_range(p, 1, n - 1, st);
    st.zc += (p[n - 2] < 0.0) != (p[n - 1] < 0.0);
    *bad = st.bad;
    return {st.nmax, st.nmin, st.zc};
}

void envelope_pieces(EnvelopeKnots& e) {
    if (simd_level() == 2)
        pieces_avx512(e);
    else
        pieces_avx2(e);
}

void sift_range(const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
                const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks,
                bool sums, double* bu, double* bl, double* w, double* num, double* den,
                ScanPart* scan) {
    if (simd_level() == 2)
        sift_avx512(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl, num, den, scan);
    else
        sift_avx2(h, out, n, tb, te, up, lo, marks, w, sums, bu, bl, num, den, scan);
}

void sift_mean_scalar(const double* h, double* out, std::size_t n, const EnvelopeKnots& up,
                      const EnvelopeKnots& lo, const LocalMarks* marks, bool sums, EmdWorkspace& ws,
                      double* num, double* den) {
    *num = 0;
    *den = 0;
    double* eu = ws.env.data();
    double* el = ws.env_lo.data();
    spline_for_each(up.x, up.y, up.M, up.m, n, [eu](std::size_t t, double v) { eu[t] = v; });
    spline_for_each(lo.x, lo.y, lo.M, lo.m, n, [el](std::size_t t, double v) { el[t] = v; });
    if (marks) {
        ws.weight.grow(n);
        std::size_t cursor[2] = {0, 0};
        fill_local_weights(*marks, 0, n, ws.weight.data(), cursor);
        mean_scalar_from<true>(0, h, eu, el, ws.weight.data(), out, n);
    } else {
        mean_scalar_from<false>(0, h, eu, el, nullptr, out, n);
    }
    if (sums) {
        double sn = 0, sd = 0;
        for (std::size_t t = 0; t < n; ++t) {
            sn += eu[t] * eu[t];
            sd += h[t] * h[t];
        }
        *num = sn;
        *den = sd;
    }
}

}   // namespace gp::detail

#if !defined(__clang__)
#pragma GCC pop_options
#endif
