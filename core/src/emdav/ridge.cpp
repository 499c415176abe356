#include "gyroprint/emdav/ridge.hpp"

#include <cmath>

namespace gp {

std::optional<double> find_ridge_tau(const std::vector<DeviationPoint>& curve, RidgeKind kind) {
    if (curve.size() < 3) return std::nullopt;
    std::size_t best = 0;
    for (std::size_t i = 1; i < curve.size(); ++i) {
        bool better = kind == RidgeKind::Maximum ? curve[i].dev > curve[best].dev
                                                 : curve[i].dev < curve[best].dev;
        if (better) best = i;
    }
    if (best == 0 || best + 1 == curve.size()) return std::nullopt;
    const auto& a = curve[best - 1];
    const auto& b = curve[best];
    const auto& c = curve[best + 1];
    if (!(a.dev > 0 && b.dev > 0 && c.dev > 0)) return b.tau;
    // Vertex of the parabola through three (log tau, log dev) points.
    double x0 = std::log(a.tau), x1 = std::log(b.tau), x2 = std::log(c.tau);
    double y0 = std::log(a.dev), y1 = std::log(b.dev), y2 = std::log(c.dev);
    double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    double curvature = (d12 - d01) / (x2 - x0);
    if (curvature == 0) return b.tau;
    // Newton form: y = y0 + d01 (x - x0) + curvature (x - x0)(x - x1); dy/dx = 0 at
    // x = (x0 + x1)/2 - d01 / (2 curvature).
    double xv = 0.5 * (x0 + x1) - d01 / (2 * curvature);
    if (xv < x0) xv = x0;
    if (xv > x2) xv = x2;
    return std::exp(xv);
}

}   // namespace gp
