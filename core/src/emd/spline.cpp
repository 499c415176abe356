#include "gyroprint/emd/spline.hpp"

#include <stdexcept>

#include "emd/emd_detail.hpp"

namespace gp {
namespace detail {

// Unknowns are the second derivatives M_i. Interior rows (i = 1..m-2):
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (delta_i - delta_{i-1}),
// delta_i = (y_{i+1} - y_i) / h_i. Natural: M_0 = M_{m-1} = 0. Not-a-knot: third derivative
// continuous at knots 1 and m-2, i.e. M_0 and M_{m-1} eliminated into the first/last rows.
// The system is strictly diagonally dominant in both cases, so Thomas needs no pivoting.
void spline_second_derivatives(const double* kx, const double* ky, std::size_t m, SplineKind kind,
                               SplineWorkspace& w) {
    if (w.m.size() < m) w.m.resize(m);
    double* M = w.m.data();
    if (m <= 2) {
        for (std::size_t i = 0; i < m; ++i) M[i] = 0.0;
        return;
    }
    if (m == 3 && kind == SplineKind::NotAKnot) {
        // Not-a-knot with 3 knots: the single parabola through them.
        const double h0 = kx[1] - kx[0], h1 = kx[2] - kx[1];
        const double dd = ((ky[2] - ky[1]) / h1 - (ky[1] - ky[0]) / h0) / (h0 + h1);
        M[0] = M[1] = M[2] = 2.0 * dd;
        return;
    }
    const std::size_t s = m - 2;  // unknowns M_1..M_{m-2}
    if (w.c.size() < s) w.c.resize(s);
    if (w.d.size() < s) w.d.resize(s);
    double* cp = w.c.data();  // modified super-diagonal
    double* dp = w.d.data();  // modified right-hand side
    const bool nak = kind == SplineKind::NotAKnot;
    const double hfirst0 = kx[1] - kx[0], hfirst1 = kx[2] - kx[1];
    const double hlast = kx[m - 1] - kx[m - 2], hprev = kx[m - 2] - kx[m - 3];

    // Forward sweep, rows built on the fly.
    double hl = hfirst0;
    double dl = (ky[1] - ky[0]) / hl;
    for (std::size_t r = 0; r < s; ++r) {
        const std::size_t i = r + 1;
        const double hr = kx[i + 1] - kx[i];
        const double dr = (ky[i + 1] - ky[i]) / hr;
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
            cp[r] = sup / diag;
            dp[r] = rhs / diag;
        } else {
            const double den = diag - sub * cp[r - 1];
            cp[r] = sup / den;
            dp[r] = (rhs - sub * dp[r - 1]) / den;
        }
        hl = hr;
        dl = dr;
    }
    // Back substitution.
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

} // namespace detail

void cubic_spline_eval(std::span<const double> kx, std::span<const double> ky, SplineKind kind,
                       std::span<double> out, SplineWorkspace& work) {
    if (kx.size() != ky.size() || kx.empty())
        throw std::invalid_argument("cubic_spline_eval: need equal, non-empty knot arrays");
    for (std::size_t i = 1; i < kx.size(); ++i)
        if (!(kx[i] > kx[i - 1]))
            throw std::invalid_argument("cubic_spline_eval: knot positions must increase strictly");
    detail::spline_second_derivatives(kx.data(), ky.data(), kx.size(), kind, work);
    double* o = out.data();
    detail::spline_for_each(kx.data(), ky.data(), work.m.data(), kx.size(), out.size(),
                            [o](std::size_t t, double v) { o[t] = v; });
}

} // namespace gp
