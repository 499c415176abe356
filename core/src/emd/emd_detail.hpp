#pragma once
// Internals shared by emd.cpp, ensemble.cpp, extrema.cpp and spline.cpp (not installed).
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <span>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emd/spline.hpp"

namespace gp::detail {

// Number of knot slots reserved in front of the interior extrema for the left boundary
// (two mirrored extrema + possibly the end sample).
inline constexpr std::size_t kLeftSlots = 3;

struct ExtremaCounts {
    std::size_t maxima = 0, minima = 0, zero_crossings = 0;
    std::size_t extrema() const { return maxima + minima; }
};

// Extra entries the vector kernels may write past the end of their output (whole vectors).
inline constexpr std::size_t kSimdSlack = 8;

// One pass over x: interior extrema written to max_pos/max_val/min_pos/min_val starting at
// index kLeftSlots (arrays must hold kLeftSlots + n/2 + kSimdSlack entries), plus the
// zero-crossing count. A branch-free (vectorised) path is used when x has no equal neighbours
// and no exact zeros; otherwise the general plateau-aware scan (same results where both apply).
ExtremaCounts scan_extrema(std::span<const double> x, double* max_pos, double* max_val,
                           double* min_pos, double* min_val);

// The branch-free scan of scan_extrema for n >= 3 (sift_kernels.cpp). *bad is set when x has
// equal neighbours or exact zeros, in which case the counts are not meaningful.
ExtremaCounts scan_extrema_fast(std::span<const double> x, double* max_pos, double* max_val,
                                double* min_pos, double* min_val, bool* bad);

// Instruction set of the sift kernels: 2 = AVX-512, 1 = AVX2, 0 = scalar. Chosen at start-up
// from the CPU; force_simd_level (tests, benchmarks) selects a lower one and returns the
// previous level. All levels give bit-identical results.
int simd_level();
int force_simd_level(int level);

// Second derivatives of the cubic spline through (kx, ky) into work.m (size m).
void spline_second_derivatives(const double* kx, const double* ky, std::size_t m, SplineKind kind,
                               SplineWorkspace& work);

// The same for two splines at once (the upper and lower envelope), the two Thomas recurrences
// interleaved; identical results to two calls.
void spline_second_derivatives_pair(const double* ax, const double* ay, std::size_t am,
                                    SplineWorkspace& aw, const double* bx, const double* by,
                                    std::size_t bm, SplineWorkspace& bw, SplineKind kind);

// Calls f(t, S(t)) for t = 0..n-1 in order; S is the spline with second derivatives M.
template <class F>
inline void spline_for_each(const double* kx, const double* ky, const double* M, std::size_t m,
                            std::size_t n, F&& f) {
    std::size_t t = 0;
    if (m == 1) {
        for (; t < n; ++t) f(t, ky[0]);
        return;
    }
    for (std::size_t j = 0; j + 1 < m && t < n; ++j) {
        std::size_t tend;
        if (j + 2 == m) {
            tend = n;
        } else {
            const double e = __builtin_ceil(kx[j + 1]);
            tend = e <= 0.0 ? 0 : (e >= double(n) ? n : static_cast<std::size_t>(e));
        }
        if (tend <= t) continue;
        const double x0 = kx[j], h = kx[j + 1] - kx[j];
        const double y0 = ky[j];
        const double m0 = M[j], m1 = M[j + 1];
        const double c = 0.5 * m0;
        const double d = (m1 - m0) / (6.0 * h);
        const double b = (ky[j + 1] - y0) / h - h * (2.0 * m0 + m1) / 6.0;
        for (; t < tend; ++t) {
            const double s = double(t) - x0;
            f(t, y0 + s * (b + s * (c + s * d)));
        }
    }
}

// Knots and second derivatives of one envelope; B, D are filled in by sift_mean.
struct EnvelopeKnots {
    const double* x;
    const double* y;
    const double* M;
    std::size_t m;
    SplineWorkspace* w;  // its c / d arrays hold the piece coefficients B, D (free after the solve)
    double* B = nullptr;
    double* D = nullptr;
};

// Scratch array of doubles that is never zero-filled (every user writes before it reads) and
// asks for transparent huge pages when large: on a loaded VM the page faults and the zero fill
// of the ~10 N doubles an EMD worker holds cost more than several sifts.
class WorkBuffer {
public:
    // size() >= n afterwards; the contents are not kept when it grows.
    void grow(std::size_t n);
    double* data() { return p_.get(); }
    const double* data() const { return p_.get(); }
    std::size_t size() const { return n_; }

private:
    struct Free {
        void operator()(double* p) const noexcept { std::free(p); }
    };
    std::unique_ptr<double[], Free> p_;
    std::size_t n_ = 0;
};

// One offending extremum of local refinement: weight 1 on [c0, c1], linear taper to 0 at r0
// and r1, applied to the samples lo..hi (see collect_local_marks in emd.cpp).
struct LocalMark {
    double r0, c0, c1, r1;
    std::size_t lo, hi;
};
struct LocalMarks {
    std::vector<LocalMark> max, min;  // in extremum order: lo and hi never decrease
};

// w[t - t0] for t in [t0, t1): the maximum over all marks covering t of their weight, 0 where
// none does. cursor[0..1] (start at 0) carries the first live mark of each list between
// consecutive blocks, which must be visited in increasing order.
void fill_local_weights(const LocalMarks& marks, std::size_t t0, std::size_t t1, double* w,
                        std::size_t cursor[2]);

// Reusable buffers of one EMD worker (no allocation per sift; sized once per signal length).
// env / env_lo / weight hold one sift block (+ kSimdSlack) at the vector SIMD levels, the
// whole signal at level 0; weight is sized on first use by local refinement.
struct EmdWorkspace {
    WorkBuffer h0, h1, env, env_lo, weight;
    LocalMarks marks;
    WorkBuffer max_pos, max_val, min_pos, min_val;
    SplineWorkspace upper, lower;
    void prepare(std::size_t n);
};

// Sifts r into one IMF written to imf (size n). Returns false (imf untouched) when r has too few
// extrema (see enough_extrema), i.e. r is a final residue.
// One sift without the Rilling statistics: out[t] = h[t] - mean(t) with mean = the average of
// the two envelopes (times the local-refinement weight when marks is not null), and, when sums is set,
// *num = sum of mean^2, *den = sum of h^2 in sample order. Bit-identical at every simd_level;
// the vector levels work in L1-sized blocks (ws.env / ws.env_lo hold one block each).
void sift_mean(const double* h, double* out, std::size_t n, EnvelopeKnots up, EnvelopeKnots lo,
               const LocalMarks* marks, bool sums, EmdWorkspace& ws, double* num, double* den);
// Samples per block of sift_mean at the vector levels.
inline constexpr std::size_t kSiftBlock = 1024;

bool extract_imf(std::span<const double> r, const EmdSettings& s, EmdWorkspace& ws,
                 std::span<double> imf, ImfInfo& info, const Progress* progress);

// Residue/sifting rule: at least one maximum, one minimum and three extrema in all.
bool enough_extrema(const ExtremaCounts& c);
// True when another IMF can be extracted from x (enough_extrema of its scan).
bool has_enough_extrema(std::span<const double> x);

void validate(const EmdSettings& s);
int imf_cap(const EmdSettings& s, std::size_t n);

} // namespace gp::detail
