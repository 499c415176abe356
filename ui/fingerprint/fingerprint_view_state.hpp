#pragma once
// What the fingerprint scene is built from, and how data maps into its world box: plain data,
// shared by the on-screen view, the export snapshots and the geometry builders.
#include <QColor>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "fingerprint_data.hpp"

namespace gp::ui::fingerprint {

// World-space box the surface is scaled into: width (log10 tau) x depth (level) x height (AV).
constexpr double kWidth = 10.0;
constexpr double kDepth = 6.5;
constexpr double kHeight = 5.6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Everything the scene is built from (shared between the on-screen and the export scene).
struct ViewState {
    FingerprintData data;
    bool hasData = false;
    double colorLo = 0.0;
    double colorHi = 1.0;
    int highlight = -1;
    bool axes = true;
    QColor bgBottom = QColor(0x10, 0x14, 0x1b);
    QColor bgTop = QColor(0x2b, 0x34, 0x42);
    // Data -> world mapping.
    double xmin = 0.0, xmax = 1.0, zmin = 0.0, zmax = 1.0;
    double sx = 1.0, sy = 1.0, sz = 1.0;

    int taus() const { return static_cast<int>(data.log10_tau.size()); }
    double value(int level, int i) const {
        const std::size_t k =
            static_cast<std::size_t>(level) * data.log10_tau.size() + static_cast<std::size_t>(i);
        return k < data.log10_avar.size() ? data.log10_avar[k] : kNaN;
    }
    double X(double lt) const { return (lt - xmin) * sx; }
    // Level 0 (original signal) at the front edge, IMF levels going back.
    double Y(double level) const { return level * sy; }
    double levelOfY(double y) const { return y / sy; }
    double Z(double la) const { return (la - zmin) * sz; }
    double depth() const { return Y(std::max(1, data.levels - 1)); }

    // Surface height (world z) for a level at an arbitrary log10 tau, linear in log10 tau.
    double surfaceZ(int level, double lt) const {
        const auto& x = data.log10_tau;
        const int n = taus();
        if (n == 0 || level < 0 || level >= data.levels) return kNaN;
        const auto it = std::lower_bound(x.begin(), x.end(), lt);
        int hi = static_cast<int>(it - x.begin());
        if (hi <= 0) return Z(value(level, 0));
        if (hi >= n) return Z(value(level, n - 1));
        const int lo = hi - 1;
        const double a = value(level, lo), b = value(level, hi);
        if (!std::isfinite(a)) return std::isfinite(b) ? Z(b) : kNaN;
        if (!std::isfinite(b)) return Z(a);
        const double f = (lt - x[lo]) / (x[hi] - x[lo]);
        return Z(a + (b - a) * f);
    }
};

}   // namespace gp::ui::fingerprint
