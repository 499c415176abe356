#include "session/analysis_settings.hpp"

#include <algorithm>
#include <cmath>

#include <QSettings>
#include <QStringList>

#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/io/emdav_results_file.hpp"

namespace gp::ui {

QString estimatorLabel(Estimator e) {
    switch (e) {
        case Estimator::Adev:
            return QStringLiteral("Allan (ADEV)");
        case Estimator::Oadev:
            return QStringLiteral("Overlapping Allan (OADEV)");
        case Estimator::Mdev:
            return QStringLiteral("Modified Allan (MDEV)");
        case Estimator::Tdev:
            return QStringLiteral("Time (TDEV)");
        case Estimator::Hdev:
            return QStringLiteral("Hadamard (HDEV)");
        case Estimator::Ohdev:
            return QStringLiteral("Overlapping Hadamard (OHDEV)");
        case Estimator::Totdev:
            return QStringLiteral("Total (TOTDEV)");
        case Estimator::Mtotdev:
            return QStringLiteral("Modified total (MTOTDEV)");
        case Estimator::Ttotdev:
            return QStringLiteral("Time total (TTOTDEV)");
        case Estimator::Htotdev:
            return QStringLiteral("Hadamard total (HTOTDEV)");
        case Estimator::Theo1:
            return QStringLiteral("Th\u00eao1 (THEO1)");
        case Estimator::Theoh:
            return QStringLiteral("Hybrid Th\u00eao (THEOH)");
    }
    return {};
}

QString stopRuleLabel(StopRule r) {
    switch (r) {
        case StopRule::SdWithImfCondition:
            return QStringLiteral("SD + IMF condition");
        case StopRule::Sd:
            return QStringLiteral("SD only (paper; few sifts, not true IMFs)");
        case StopRule::SNumber:
            return QStringLiteral("S-number");
        case StopRule::FixedSifts:
            return QStringLiteral("Fixed sifts");
        case StopRule::Rilling:
            return QStringLiteral("Rilling");
        case StopRule::FixedThenImf:
            return QStringLiteral("Fixed sifts + IMF condition");
    }
    return {};
}

QString methodLabel(EmdMethod m) {
    switch (m) {
        case EmdMethod::Emd:
            return QStringLiteral("EMD");
        case EmdMethod::Eemd:
            return QStringLiteral("EEMD");
        case EmdMethod::Ceemdan:
            return QStringLiteral("CEEMDAN");
    }
    return {};
}

QString AnalysisSettings::describe() const {
    return QString::fromStdString(describe_settings(emdav));
}

namespace {
constexpr const char* kSettingsKey = "analysis/settings";
constexpr const char* kDisplayKey = "analysis/display";
}   // namespace

void AnalysisSettings::load(const QSettings& s) {
    *this = AnalysisSettings{};
    const QString json = s.value(kSettingsKey).toString();
    if (!json.isEmpty()) {
        try {
            if (auto rs = parse_results_settings_json(json.toStdString(), "settings"))
                emdav = rs->analysis;
        } catch (const std::exception&) {
            // A profile written by a newer version, or edited by hand: the defaults.
        }
    }
    emdav.keep_imfs = true;   // the IMF views and denoising need them
    const int d = s.value(kDisplayKey, int(DisplayUnits::Ieee)).toInt();
    display = d == int(DisplayUnits::Si) ? DisplayUnits::Si : DisplayUnits::Ieee;
}

void AnalysisSettings::save(QSettings& s) const {
    // The flat keys of older profiles would only mislead someone reading the file.
    for (const QString& k : s.allKeys())
        if (k.startsWith(QLatin1String("analysis/")) && k != QLatin1String(kSettingsKey) &&
            k != QLatin1String(kDisplayKey))
            s.remove(k);
    s.setValue(kSettingsKey, QString::fromStdString(results_settings_json(
                                 {emdav, describe_settings(emdav), "gyroprint"})));
    s.setValue(kDisplayKey, int(display));
}

}   // namespace gp::ui
