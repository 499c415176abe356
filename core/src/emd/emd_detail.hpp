#pragma once
// Internals shared by the EMD sources of core/src/emd (not installed).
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

// Output and state of the branch-free scan of a range of interior samples: maxima go to
// mp/mv[0..nmax), minima to np/nv[0..nmin) (each written up to kSimdSlack entries further).
struct ScanPart {
    double* mp = nullptr;
    double* mv = nullptr;
    double* np = nullptr;
    double* nv = nullptr;
    std::size_t nmax = 0, nmin = 0, zc = 0;
    bool bad = false;
    bool no_zc = false;   // zc not wanted: the vector kernels may skip it (zc is then meaningless)
};

// The branch-free scan of the interior samples i in [a, b) of p (1 <= a, b <= n - 1; reads
// p[a-1..b]), appended to part: zc counts the sign changes of the pairs (i-1, i), bad is set
// for p[i] == p[i+1] or p[i] == 0. Every result is per sample, so scanning [1, n-1) in any
// split into consecutive ranges gives exactly the lists of one whole scan.
void scan_range(const double* p, std::size_t a, std::size_t b, ScanPart& part);

// Instruction set of the sift kernels: 2 = AVX-512, 1 = AVX2, 0 = scalar. Chosen at start-up
// from the CPU; force_simd_level (tests, benchmarks) selects a lower one and returns the
// previous level. All levels give bit-identical results.
int simd_level();
int force_simd_level(int level);

// Scratch of one spline solve: m receives the second derivatives; c, d are the Thomas
// recurrence's (afterwards free, e.g. for the piece coefficients). Each holds >= knots entries.
struct SplineScratch {
    double* m;
    double* c;
    double* d;
};

// Second derivatives of the cubic spline through (kx, ky) into work.m (size m).
void spline_second_derivatives(const double* kx, const double* ky, std::size_t m, SplineKind kind,
                               const SplineScratch& work);

// The same for two splines at once (the upper and lower envelope), the two Thomas recurrences
// interleaved; identical results to two calls.
void spline_second_derivatives_pair(const double* ax, const double* ay, std::size_t am,
                                    const SplineScratch& aw, const double* bx, const double* by,
                                    std::size_t bm, const SplineScratch& bw, SplineKind kind);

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

// Knots and second derivatives of one envelope; B, D are filled in by envelope_pieces.
struct EnvelopeKnots {
    const double* x = nullptr;
    const double* y = nullptr;
    const double* M = nullptr;
    std::size_t m = 0;
    double* B = nullptr;   // piece coefficients (the solve's c / d scratch, free after it)
    double* D = nullptr;
};

// The linear and cubic coefficients of every spline piece into e.B / e.D (at least e.m
// entries each); for the vector levels of sift_range.
void envelope_pieces(EnvelopeKnots& e);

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
// and r1, applied to the samples lo..hi (see collect_local_marks).
struct LocalMark {
    double r0, c0, c1, r1;
    std::size_t lo, hi;
};
struct LocalMarks {
    std::vector<LocalMark> max, min;   // in extremum order: lo and hi never decrease
};

// Local refinement marks: weight 1 within +-2 extrema of every offending extremum (maximum <= 0
// or minimum >= 0), linear taper to 0 over the next 2 extrema on each side, 0 elsewhere.
// Maxima and minima alternate, so "2 extrema" = 1 extremum of the same kind. The weights are
// formed block by block by fill_local_weights.
void collect_local_marks(const double* mp, const double* mv, std::size_t nmax, const double* np,
                         const double* nv, std::size_t nmin, std::size_t n, LocalMarks& marks);

// w[t - t0] for t in [t0, t1): the maximum over all marks covering t of their weight, 0 where
// none does. cursor[0..1] (start at 0) carries the first live mark of each list between
// consecutive blocks, which must be visited in increasing order.
void fill_local_weights(const LocalMarks& marks, std::size_t t0, std::size_t t1, double* w,
                        std::size_t cursor[2]);

// Extrema lists of one signal: positions and values of the maxima and minima, the interior
// extrema from index kLeftSlots on (room for the boundary knots on both sides).
struct KnotSet {
    WorkBuffer max_pos, max_val, min_pos, min_val;
};

// Second derivatives and solve scratch of one envelope (no zero fill: every solve writes first).
struct EnvelopeScratch {
    WorkBuffer m, c, d;
    SplineScratch get() { return {m.data(), c.data(), d.data()}; }
};

// Reusable buffers of one EMD worker (no allocation per sift; sized once per signal length).
// env / env_lo / weight hold one sift block (+ kSimdSlack) at the vector SIMD levels, the
// whole signal at level 0; weight is sized on first use by local refinement. env2 / env_lo2 /
// weight2 are the block buffers of the second half of a two-thread sift. knots[0..1]: the
// extrema of the current h and of the next one (the vector levels scan h' while sifting).
struct EmdWorkspace {
    WorkBuffer h1, env, env_lo, weight, env2, env_lo2, weight2;
    LocalMarks marks;
    KnotSet knots[2];
    EnvelopeScratch upper, lower;
    void prepare(std::size_t n);
};

// The samples [tb, te) of one sift at the vector levels: out[t] = h[t] - mean(t), mean = the
// average of the two envelopes (times the local-refinement weight when marks is not null); when
// sums is set, *num / *den = sum of mean^2 / of h^2 over [tb, te) in sample order. bu / bl / w
// are block buffers (kSiftBlock + kSimdSlack). When scan is set, the interior samples
// [tb + 1, te - 1) of out are scanned for extrema right after their block (scan_range; the
// same lists as a separate scan). up / lo need envelope_pieces. Bit-identical for any split of
// [0, n) into ranges and at every vector level.
void sift_range(const double* h, double* out, std::size_t n, std::size_t tb, std::size_t te,
                const EnvelopeKnots& up, const EnvelopeKnots& lo, const LocalMarks* marks,
                bool sums, double* bu, double* bl, double* w, double* num, double* den,
                ScanPart* scan);

// The whole-signal sift of level 0 (scalar), same results as sift_range over [0, n).
void sift_mean_scalar(const double* h, double* out, std::size_t n, const EnvelopeKnots& up,
                      const EnvelopeKnots& lo, const LocalMarks* marks, bool sums, EmdWorkspace& ws,
                      double* num, double* den);
// Samples per block of sift_range.
inline constexpr std::size_t kSiftBlock = 1024;

// Parts of a two-thread sift phase: more than two so that a thread slowed down by other load
// is balanced by the other one taking more parts.
inline constexpr int kTeamParts = 4;

// Two threads for one sift (sift_team.cpp): a helper task in the caller's oneTBB arena that
// takes the second half of each phase when a worker is free. The caller never waits for work
// nobody started (it runs an unclaimed half itself), so a busy arena or one thread only just
// means serial execution; which thread runs a half never changes a result.
class SiftTeam {
public:
    SiftTeam();
    ~SiftTeam();
    SiftTeam(const SiftTeam&) = delete;
    SiftTeam& operator=(const SiftTeam&) = delete;
    // Spawns the helper task (once per IMF); stop() tells it to leave and waits for it.
    void start();
    void stop() noexcept;
    // Runs f(0) .. f(parts - 1) (parts <= kTeamParts), each part claimed by whichever thread
    // is free first (the caller or the helper); returns when all are done. f must not throw.
    template <class F>
    void run(F& f, int parts) {
        run_impl([](void* c, int part) { (*static_cast<F*>(c))(part); }, &f, parts);
    }
    // True on the helper thread while it runs a part (to pick per-thread buffers).
    static bool on_helper();
    // Seconds the caller has waited for parts the helper held, since start().
    double waited_seconds() const;

private:
    void run_impl(void (*fn)(void*, int), void* ctx, int parts);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Signals shorter than this are sifted on one thread: below it the per-sift work is too small
// to pay for a second thread (the threshold is not yet tuned on an idle machine,
// docs/performance.md).
inline constexpr std::size_t kTeamMinSamples = 65536;
// The threshold gp::emd uses (kTeamMinSamples unless a test or benchmark changed it; returns
// the previous value). 0 splits every sift of a vector level, SIZE_MAX never.
std::size_t team_min_samples();
std::size_t force_team_min_samples(std::size_t n);
// True when the machine has a hardware thread for the helper now: no more runnable tasks than
// hardware threads (the probe of team_load_probe.hpp; true where none is installed or it cannot
// tell). force_team_load_check(false) (tests, benchmark A/B) makes it always true; returns the
// previous setting.
bool cores_free_for_team();
bool force_team_load_check(bool on);
// Halves of sift phases run by helper threads so far (tests report it; never asserted).
std::size_t team_helper_parts();

// Sifts r into one IMF written to imf (size n, not overlapping r; also used as a sift buffer).
// Returns false (imf untouched) when r has too few extrema (see enough_extrema), i.e. r is a
// final residue. With a team each sift runs on two threads (same results). subtract_from
// (may be r's own data: read only after the sifts) receives -= imf when an IMF is returned.
bool extract_imf(std::span<const double> r, const EmdSettings& s, EmdWorkspace& ws,
                 std::span<double> imf, ImfInfo& info, const Progress* progress,
                 SiftTeam* team = nullptr, double* subtract_from = nullptr);

// Residue/sifting rule: at least one maximum, one minimum and three extrema in all.
bool enough_extrema(const ExtremaCounts& c);
// True when another IMF can be extracted from x (enough_extrema of its scan).
bool has_enough_extrema(std::span<const double> x);

void validate(const EmdSettings& s);
int imf_cap(const EmdSettings& s, std::size_t n);

}   // namespace gp::detail
