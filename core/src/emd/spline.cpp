#include "gyroprint/emd/spline.hpp"

#include <stdexcept>

#include "emd/emd_detail.hpp"

namespace gp {
namespace detail {

namespace {

// Slopes delta_i = (y_{i+1} - y_i) / (x_{i+1} - x_i), i = 0..m-2: the divisions off the
// Thomas recurrence, vectorised (subtractions and divisions only, so every clone rounds alike).
__attribute__((target_clones("avx512f", "avx2", "default"))) void slopes(const double* kx,
                                                                         const double* ky,
                                                                         std::size_t m,
                                                                         double* delta) {
    for (std::size_t i = 0; i + 1 < m; ++i) delta[i] = (ky[i + 1] - ky[i]) / (kx[i + 1] - kx[i]);
}

// One natural / not-a-knot spline solve (m >= 3, not the 3-knot not-a-knot case), split into
// steps so that two independent solves can run interleaved: their recurrences are chains of
// dependent divisions, and interleaving lets the two chains overlap in the core.
struct ThomasSolve {
    const double* kx;
    const double* ky;
    std::size_t m, s;
    bool nak;
    double* M;
    double* cp;   // modified super-diagonal
    double* dp;   // modified right-hand side
    double hfirst0, hfirst1, hlast, hprev;

    ThomasSolve(const double* x, const double* y, std::size_t count, SplineKind kind,
                const SplineScratch& w)
        : kx(x), ky(y), m(count), s(count - 2), nak(kind == SplineKind::NotAKnot) {
        M = w.m;
        cp = w.c;
        dp = w.d;
        hfirst0 = kx[1] - kx[0];
        hfirst1 = kx[2] - kx[1];
        hlast = kx[m - 1] - kx[m - 2];
        hprev = kx[m - 2] - kx[m - 3];
        slopes(kx, ky, m, M);   // M holds the slopes until the back substitution
    }

    // Forward-sweep row r (unknown M_{r+1}); cprev / dprev carry cp[r-1] / dp[r-1] in registers.
    void row(std::size_t r, double& cprev, double& dprev) const {
        const std::size_t i = r + 1;
        const double hl = kx[i] - kx[i - 1], hr = kx[i + 1] - kx[i];
        const double dl = M[i - 1], dr = M[i];
        double sub = hl, diag = 2.0 * (hl + hr), sup = hr;
        const double rhs = 6.0 * (dr - dl);
        if (nak && r == 0) {
            diag = (hfirst0 + hfirst1) * (hfirst0 + 2.0 * hfirst1) / hfirst1;
            sup = (hfirst1 * hfirst1 - hfirst0 * hfirst0) / hfirst1;
        }
        if (nak && r == s - 1) {
            sub = (hprev * hprev - hlast * hlast) / hprev;
            diag = (hprev + hlast) * (2.0 * hprev + hlast) / hprev;
        }
        if (r == 0) {
            cprev = sup / diag;
            dprev = rhs / diag;
        } else {
            const double den = diag - sub * cprev;
            cprev = sup / den;
            dprev = (rhs - sub * dprev) / den;
        }
        cp[r] = cprev;
        dp[r] = dprev;
    }

    void back_substitute() {
        M[s] = dp[s - 1];
        for (std::size_t r = s - 1; r-- > 0;) M[r + 1] = dp[r] - cp[r] * M[r + 2];
        if (nak) {
            M[0] = M[1] + hfirst0 * (M[1] - M[2]) / hfirst1;
            M[m - 1] = M[m - 2] + hlast * (M[m - 2] - M[m - 3]) / hprev;
        } else {
            M[0] = 0.0;
            M[m - 1] = 0.0;
        }
    }
};

// The cases without a tridiagonal system; true when handled.
bool solve_small(const double* kx, const double* ky, std::size_t m, SplineKind kind,
                 const SplineScratch& w) {
    if (m > 3 || (m == 3 && kind != SplineKind::NotAKnot)) return false;
    double* M = w.m;
    if (m <= 2) {
        for (std::size_t i = 0; i < m; ++i) M[i] = 0.0;
        return true;
    }
    // Not-a-knot with 3 knots: the single parabola through them.
    const double h0 = kx[1] - kx[0], h1 = kx[2] - kx[1];
    const double dd = ((ky[2] - ky[1]) / h1 - (ky[1] - ky[0]) / h0) / (h0 + h1);
    M[0] = M[1] = M[2] = 2.0 * dd;
    return true;
}

}   // namespace

// Unknowns are the second derivatives M_i. Interior rows (i = 1..m-2):
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (delta_i - delta_{i-1}),
// delta_i = (y_{i+1} - y_i) / h_i. Natural: M_0 = M_{m-1} = 0. Not-a-knot: third derivative
// continuous at knots 1 and m-2, i.e. M_0 and M_{m-1} eliminated into the first/last rows.
// The system is strictly diagonally dominant in both cases, so Thomas needs no pivoting.
void spline_second_derivatives(const double* kx, const double* ky, std::size_t m, SplineKind kind,
                               const SplineScratch& w) {
    if (solve_small(kx, ky, m, kind, w)) return;
    ThomasSolve a(kx, ky, m, kind, w);
    double c = 0, d = 0;
    for (std::size_t r = 0; r < a.s; ++r) a.row(r, c, d);
    a.back_substitute();
}

void spline_second_derivatives_pair(const double* ax, const double* ay, std::size_t am,
                                    const SplineScratch& aw, const double* bx, const double* by,
                                    std::size_t bm, const SplineScratch& bw, SplineKind kind) {
    const bool a_small = solve_small(ax, ay, am, kind, aw);
    const bool b_small = solve_small(bx, by, bm, kind, bw);
    if (a_small || b_small) {
        if (!a_small) spline_second_derivatives(ax, ay, am, kind, aw);
        if (!b_small) spline_second_derivatives(bx, by, bm, kind, bw);
        return;
    }
    ThomasSolve a(ax, ay, am, kind, aw), b(bx, by, bm, kind, bw);
    const std::size_t both = a.s < b.s ? a.s : b.s;
    double ac = 0, ad = 0, bc = 0, bd = 0;
    for (std::size_t r = 0; r < both; ++r) {
        a.row(r, ac, ad);
        b.row(r, bc, bd);
    }
    for (std::size_t r = both; r < a.s; ++r) a.row(r, ac, ad);
    for (std::size_t r = both; r < b.s; ++r) b.row(r, bc, bd);
    a.back_substitute();
    b.back_substitute();
}

}   // namespace detail

void cubic_spline_eval(std::span<const double> kx, std::span<const double> ky, SplineKind kind,
                       std::span<double> out, SplineWorkspace& work) {
    if (kx.size() != ky.size() || kx.empty())
        throw std::invalid_argument("cubic_spline_eval: need equal, non-empty knot arrays");
    for (std::size_t i = 1; i < kx.size(); ++i)
        if (!(kx[i] > kx[i - 1]))
            throw std::invalid_argument("cubic_spline_eval: knot positions must increase strictly");
    const std::size_t m = kx.size();
    if (work.m.size() < m) work.m.resize(m);
    if (work.c.size() < m) work.c.resize(m);
    if (work.d.size() < m) work.d.resize(m);
    detail::spline_second_derivatives(kx.data(), ky.data(), m, kind,
                                      {work.m.data(), work.c.data(), work.d.data()});
    double* o = out.data();
    detail::spline_for_each(kx.data(), ky.data(), work.m.data(), kx.size(), out.size(),
                            [o](std::size_t t, double v) { o[t] = v; });
}

}   // namespace gp
