#include "session/analysis_settings.hpp"

#include <QSettings>

namespace gp::ui {

EmdavSettings AnalysisSettings::toEmdav() const {
    EmdavSettings s;
    s.method = method;
    s.estimator = estimator;
    s.noise_method = noise;
    s.emd.rule = rule;
    s.emd.sd_threshold = sd_threshold;
    s.emd.max_imfs = max_imfs;
    s.ensemble.trials = ensemble_trials;
    s.keep_imfs = true;
    if (tau_grid == QLatin1String("decade")) {
        s.taus.kind = TauGridKind::Decade;
    } else if (tau_grid == QLatin1String("all")) {
        s.taus.kind = TauGridKind::All;
    } else if (tau_grid.endsWith(QLatin1String("/decade"))) {
        s.taus.kind = TauGridKind::Octave;
        s.taus.per_decade = tau_grid.section(QLatin1Char('/'), 0, 0).toInt();
    } else {
        s.taus.kind = TauGridKind::Octave;
    }
    return s;
}

QString estimatorLabel(Estimator e) {
    switch (e) {
    case Estimator::Adev: return QStringLiteral("Allan (ADEV)");
    case Estimator::Oadev: return QStringLiteral("Overlapping Allan (OADEV)");
    case Estimator::Mdev: return QStringLiteral("Modified Allan (MDEV)");
    case Estimator::Tdev: return QStringLiteral("Time (TDEV)");
    case Estimator::Hdev: return QStringLiteral("Hadamard (HDEV)");
    case Estimator::Ohdev: return QStringLiteral("Overlapping Hadamard (OHDEV)");
    case Estimator::Totdev: return QStringLiteral("Total (TOTDEV)");
    }
    return {};
}

QString stopRuleLabel(StopRule r) {
    switch (r) {
    case StopRule::SdWithImfCondition: return QStringLiteral("SD + IMF condition");
    case StopRule::Sd: return QStringLiteral("SD (paper)");
    case StopRule::SNumber: return QStringLiteral("S-number");
    case StopRule::FixedSifts: return QStringLiteral("Fixed sifts");
    case StopRule::Rilling: return QStringLiteral("Rilling");
    }
    return {};
}

QString methodLabel(EmdMethod m) {
    switch (m) {
    case EmdMethod::Emd: return QStringLiteral("EMD");
    case EmdMethod::Eemd: return QStringLiteral("EEMD");
    case EmdMethod::Ceemdan: return QStringLiteral("CEEMDAN");
    }
    return {};
}

QString AnalysisSettings::describe() const {
    QString s = QStringLiteral("%1, %2 grid, %3 (%4, SD %5)")
                    .arg(QString::fromUtf8(estimator_name(estimator).data(),
                                           int(estimator_name(estimator).size())),
                         tau_grid, methodLabel(method), stopRuleLabel(rule))
                    .arg(sd_threshold);
    if (max_imfs > 0) s += QStringLiteral(", max %1 IMFs").arg(max_imfs);
    return s;
}

void AnalysisSettings::load(const QSettings& s) {
    AnalysisSettings d;
    estimator = static_cast<Estimator>(s.value("analysis/estimator", int(d.estimator)).toInt());
    if (int(estimator) < 0 || int(estimator) > int(Estimator::Totdev)) estimator = d.estimator;
    tau_grid = s.value("analysis/tau_grid", d.tau_grid).toString();
    method = static_cast<EmdMethod>(s.value("analysis/method", int(d.method)).toInt());
    if (int(method) < 0 || int(method) > int(EmdMethod::Ceemdan)) method = d.method;
    rule = static_cast<StopRule>(s.value("analysis/rule", int(d.rule)).toInt());
    if (int(rule) < 0 || int(rule) > int(StopRule::Rilling)) rule = d.rule;
    sd_threshold = s.value("analysis/sd_threshold", d.sd_threshold).toDouble();
    if (!(sd_threshold > 0)) sd_threshold = d.sd_threshold;
    max_imfs = std::max(0, s.value("analysis/max_imfs", d.max_imfs).toInt());
    ensemble_trials = std::max(1, s.value("analysis/ensemble_trials", d.ensemble_trials).toInt());
    noise = static_cast<NoiseMethod>(s.value("analysis/noise", int(d.noise)).toInt());
    display = static_cast<DisplayUnits>(s.value("analysis/display", int(d.display)).toInt());
}

void AnalysisSettings::save(QSettings& s) const {
    s.setValue("analysis/estimator", int(estimator));
    s.setValue("analysis/tau_grid", tau_grid);
    s.setValue("analysis/method", int(method));
    s.setValue("analysis/rule", int(rule));
    s.setValue("analysis/sd_threshold", sd_threshold);
    s.setValue("analysis/max_imfs", max_imfs);
    s.setValue("analysis/ensemble_trials", ensemble_trials);
    s.setValue("analysis/noise", int(noise));
    s.setValue("analysis/display", int(display));
}

} // namespace gp::ui
