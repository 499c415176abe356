#pragma once
// Plain data for the EMDAV fingerprint surface (no VTK / Qt GL includes).
#include <QString>

#include <utility>
#include <vector>

namespace gp::ui {

struct FingerprintData {
    std::vector<double> log10_tau;               // x axis, ascending (s)
    int levels = 0;                              // y axis: 0..levels-1 (0 = original signal)
    std::vector<double> log10_avar;              // levels x taus, row-major; NaN = no value
    std::vector<std::pair<int, double>> ridge;   // (level, log10 tau) zero-slope points
    QString title;                               // e.g. "FOG demo — x"
    QString unit;                                // AV unit, e.g. "(deg/h)²"
    bool diverging =
        false;   // true for a difference surface (log10 ratio): blue-white-red map centred on 0
};

}   // namespace gp::ui
