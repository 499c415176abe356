#pragma once
// What the GUI analyses with: the core's one settings model (EmdavSettings, the same defaults
// and the same versioned JSON as gyroprint-cli) plus the display preference, which changes only
// how numbers are shown. Persisted with QSettings as that JSON.
#include <QString>

#include "gyroprint/emdav/emdav.hpp"

class QSettings;

namespace gp::ui {

enum class DisplayUnits { Ieee, Si };

struct AnalysisSettings {
    EmdavSettings emdav;   // everything that determines a result
    DisplayUnits display = DisplayUnits::Ieee;

    // The core's description (describe_settings), as results files and summaries show it.
    QString describe() const;
    // Reads the stored settings JSON (defaults for a missing or unreadable one) and the display.
    void load(const QSettings& s);
    void save(QSettings& s) const;
    bool operator==(const AnalysisSettings&) const = default;
};

QString estimatorLabel(Estimator e);
QString stopRuleLabel(StopRule r);
QString methodLabel(EmdMethod m);

}   // namespace gp::ui
