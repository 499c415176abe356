#include "session/analysis_settings.hpp"

#include <algorithm>
#include <cmath>

#include <QSettings>
#include <QStringList>

#include "gyroprint/allan/tau_grid.hpp"

namespace gp::ui {

EmdavSettings AnalysisSettings::toEmdav() const {
    EmdavSettings s;
    s.method = method;
    s.estimator = estimator;
    s.noise_method = noise;
    s.tau_min_s = tau_min_s;
    s.tau_max_s = tau_max_s;
    s.emd.rule = rule;
    s.emd.sd_threshold = sd_threshold;
    s.emd.max_imfs = max_imfs;
    s.emd.max_sifts = max_sifts;
    s.emd.fixed_sifts = fixed_sifts;
    s.emd.s_number = s_number;
    s.emd.rilling_theta1 = rilling_theta1;
    s.emd.rilling_theta2 = rilling_theta2;
    s.emd.rilling_alpha = rilling_alpha;
    s.emd.spline = spline;
    s.emd.local_refinement = local_refinement;
    s.ensemble.trials = ensemble_trials;
    s.ensemble.noise_amplitude = ensemble_noise;
    s.ensemble.seed = ensemble_seed;
    s.keep_imfs = true;
    if (tau_grid == QLatin1String("decade")) {
        s.taus.kind = TauGridKind::Decade;
    } else if (tau_grid == QLatin1String("all")) {
        s.taus.kind = TauGridKind::All;
    } else if (tau_grid.endsWith(QLatin1String("/decade"))) {
        s.taus.kind = TauGridKind::Octave;
        s.taus.per_decade = tau_grid.section(QLatin1Char('/'), 0, 0).toInt();
    } else if (!tau_grid.isEmpty() && tau_grid.front().isDigit()) {
        try {
            s.taus = parse_tau_grid(tau_grid.toStdString());   // an explicit list from a results file
        } catch (const std::exception&) {
            s.taus.kind = TauGridKind::Octave;
        }
    } else {
        s.taus.kind = TauGridKind::Octave;
    }
    return s;
}

AnalysisSettings AnalysisSettings::fromEmdav(const EmdavSettings& s) {
    AnalysisSettings a;
    a.estimator = s.estimator;
    a.method = s.method;
    a.noise = s.noise_method;
    a.tau_min_s = s.tau_min_s;
    a.tau_max_s = s.tau_max_s;
    a.rule = s.emd.rule;
    a.sd_threshold = s.emd.sd_threshold;
    a.max_imfs = s.emd.max_imfs;
    a.max_sifts = s.emd.max_sifts;
    a.fixed_sifts = s.emd.fixed_sifts;
    a.s_number = s.emd.s_number;
    a.rilling_theta1 = s.emd.rilling_theta1;
    a.rilling_theta2 = s.emd.rilling_theta2;
    a.rilling_alpha = s.emd.rilling_alpha;
    a.spline = s.emd.spline;
    a.local_refinement = s.emd.local_refinement;
    a.ensemble_trials = s.ensemble.trials;
    a.ensemble_noise = s.ensemble.noise_amplitude;
    a.ensemble_seed = s.ensemble.seed;
    if (s.taus.kind == TauGridKind::Explicit) {
        QStringList m;
        for (std::size_t v : s.taus.explicit_m) m << QString::number(v);
        a.tau_grid = m.join(QLatin1Char(','));
    } else if (s.taus.per_decade > 0) {
        a.tau_grid = QStringLiteral("%1/decade").arg(s.taus.per_decade);
    } else if (s.taus.kind == TauGridKind::Decade) {
        a.tau_grid = QStringLiteral("decade");
    } else if (s.taus.kind == TauGridKind::All) {
        a.tau_grid = QStringLiteral("all");
    } else {
        a.tau_grid = QStringLiteral("octave");
    }
    return a;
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
    const AnalysisSettings d;
    if (rule == StopRule::FixedSifts) s += QStringLiteral(", %1 sifts").arg(fixed_sifts);
    else if (max_sifts != d.max_sifts) s += QStringLiteral(", cap %1 sifts").arg(max_sifts);
    if (spline != d.spline) s += QStringLiteral(", not-a-knot spline");
    if (method != EmdMethod::Emd) s += QStringLiteral(", %1 trials").arg(ensemble_trials);
    if (tau_min_s > 0 || tau_max_s > 0)
        s += QStringLiteral(", coefficient taus %1 to %2")
                 .arg(tau_min_s > 0 ? QStringLiteral("%1 s").arg(tau_min_s) : QStringLiteral("auto"),
                      tau_max_s > 0 ? QStringLiteral("%1 s").arg(tau_max_s) : QStringLiteral("auto"));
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
    auto tauLimit = [&](const char* key) {
        const double v = s.value(key, 0.0).toDouble();
        return std::isfinite(v) && v > 0 ? v : 0.0;
    };
    tau_min_s = tauLimit("analysis/tau_min_s");
    tau_max_s = tauLimit("analysis/tau_max_s");
    display = static_cast<DisplayUnits>(s.value("analysis/display", int(d.display)).toInt());
    fixed_sifts = std::clamp(s.value("analysis/fixed_sifts", d.fixed_sifts).toInt(), 1, 1000);
    s_number = std::clamp(s.value("analysis/s_number", d.s_number).toInt(), 1, 100);
    max_sifts = std::clamp(s.value("analysis/max_sifts", d.max_sifts).toInt(), 1, 100000);
    spline = s.value("analysis/spline", int(d.spline)).toInt() == int(SplineKind::NotAKnot) ? SplineKind::NotAKnot
                                                                                          : SplineKind::Natural;
    ensemble_noise = s.value("analysis/ensemble_noise", d.ensemble_noise).toDouble();
    if (!(ensemble_noise >= 0.001 && ensemble_noise <= 5.0)) ensemble_noise = d.ensemble_noise;
    bool ok = false;
    const qulonglong seed = s.value("analysis/ensemble_seed", QString::number(d.ensemble_seed)).toString().toULongLong(&ok);
    ensemble_seed = ok ? seed : d.ensemble_seed;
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
    s.setValue("analysis/tau_min_s", tau_min_s);
    s.setValue("analysis/tau_max_s", tau_max_s);
    s.setValue("analysis/display", int(display));
    s.setValue("analysis/fixed_sifts", fixed_sifts);
    s.setValue("analysis/s_number", s_number);
    s.setValue("analysis/max_sifts", max_sifts);
    s.setValue("analysis/spline", int(spline));
    s.setValue("analysis/ensemble_noise", ensemble_noise);
    s.setValue("analysis/ensemble_seed", QString::number(ensemble_seed));
}

} // namespace gp::ui
