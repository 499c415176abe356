#pragma once
// Cubic spline through knots (x strictly increasing), evaluated at integer sample positions.
// Linear-time tridiagonal (Thomas) solve; `work` buffers are reused by the caller.
#include <span>
#include <vector>

#include "gyroprint/emd/emd_settings.hpp"

namespace gp {

struct SplineWorkspace {
    std::vector<double> a, b, c, d, m;   // tridiagonal system and second derivatives
};

// Interpolates (kx[i], ky[i]) and writes the spline value at t = 0..out.size()-1.
// With 2 knots the spline is the straight line; with 3 knots not-a-knot degenerates to the parabola.
void cubic_spline_eval(std::span<const double> kx, std::span<const double> ky, SplineKind kind,
                       std::span<double> out, SplineWorkspace& work);

}   // namespace gp
