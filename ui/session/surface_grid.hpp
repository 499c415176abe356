#pragma once
// The fingerprint as a plain grid: log10 AV over (level, log10 tau), in display units,
// plus the ridge of zero-slope points. Converted to the VTK view's FingerprintData by the UI.
#include <QString>
#include <utility>
#include <vector>

#include "gyroprint/emdav/emdav.hpp"
#include "session/analysis_settings.hpp"

namespace gp::ui {

struct SurfaceGrid {
    std::vector<double> log10_tau;
    int levels = 0;
    std::vector<double> log10_avar;              // levels x taus, row-major, NaN = none
    std::vector<std::pair<int, double>> ridge;   // (level, log10 tau)
    QString unit;                                // of AV, e.g. "(°/h)²"
    bool diverging = false;

    double at(int level, std::size_t t) const {
        return log10_avar[std::size_t(level) * log10_tau.size() + t];
    }
    bool empty() const { return levels == 0 || log10_tau.empty(); }
};

SurfaceGrid surfaceFromResult(const EmdavResult& r, DisplayUnits u);
// log10(AV_a / AV_b) on a's tau grid (b interpolated linearly in log-log), common levels.
SurfaceGrid differenceSurface(const SurfaceGrid& a, const SurfaceGrid& b);
std::pair<double, double> finiteRange(const SurfaceGrid& g);   // (NaN, NaN) if none

// Share (0..1) of each IEEE-952 term (Q, N, B, K, R) in a level's fitted AV model, averaged
// over the level's taus (each tau's shares sum to 1). Empty if the level has no model.
std::vector<double> noiseShares(const LevelResult& level);

}   // namespace gp::ui
