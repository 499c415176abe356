#pragma once
// The analysis settings a user picks in the settings panel, persisted with QSettings.
#include <QString>

#include "gyroprint/emdav/emdav.hpp"

class QSettings;

namespace gp::ui {

enum class DisplayUnits { Ieee, Si };

struct AnalysisSettings {
    Estimator estimator = Estimator::Oadev;
    // "octave", "decade", "10/decade", "20/decade", "all"
    QString tau_grid = QStringLiteral("octave");
    EmdMethod method = EmdMethod::Emd;
    StopRule rule = StopRule::Sd;   // the paper's criterion
    double sd_threshold = 0.2;
    int max_imfs = 0;               // 0 = automatic
    int ensemble_trials = 50;
    NoiseMethod noise = NoiseMethod::Fit;
    DisplayUnits display = DisplayUnits::Ieee;

    EmdavSettings toEmdav() const;
    QString describe() const;
    void load(const QSettings& s);
    void save(QSettings& s) const;
    bool operator==(const AnalysisSettings&) const = default;
};

QString estimatorLabel(Estimator e);
QString stopRuleLabel(StopRule r);
QString methodLabel(EmdMethod m);

} // namespace gp::ui
