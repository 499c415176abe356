#include "session/display_units.hpp"

#include <QObject>
#include <QStringList>
#include <cmath>
#include <numbers>

namespace gp::ui {

QString termSymbol(Term t) {
    static const char* s[] = {"Q", "N", "B", "K", "R"};
    return QString::fromLatin1(s[int(t)]);
}

QString termName(Term t) {
    static const char* s[] = {"Quantization", "Angle random walk", "Bias instability",
                              "Rate random walk", "Rate ramp"};
    return QString::fromLatin1(s[int(t)]);
}

QString termUnit(Term t, DisplayUnits u) {
    if (u == DisplayUnits::Ieee) {
        switch (t) {
            case Term::Q:
                return QStringLiteral("arcsec");
            case Term::N:
                return QStringLiteral("°/√h");
            case Term::B:
                return QStringLiteral("°/h");
            case Term::K:
                return QStringLiteral("°/h/√h");
            case Term::R:
                return QStringLiteral("°/h²");
        }
    }
    switch (t) {
        case Term::Q:
            return QStringLiteral("rad");
        case Term::N:
            return QStringLiteral("rad/√s");
        case Term::B:
            return QStringLiteral("rad/s");
        case Term::K:
            return QStringLiteral("rad/s/√s");
        case Term::R:
            return QStringLiteral("rad/s²");
    }
    return {};
}

const Coefficient& coefficient(const NoiseCoefficients& c, Term t) {
    return noise_term(c, static_cast<int>(t));
}

double toDisplay(Term t, double si, DisplayUnits u) {
    if (u == DisplayUnits::Si) return si;
    switch (t) {
        case Term::Q:
            return IeeeUnits::Q_arcsec(si);
        case Term::N:
            return IeeeUnits::N_deg_per_sqrt_h(si);
        case Term::B:
            return IeeeUnits::B_deg_per_h(si);
        case Term::K:
            return IeeeUnits::K_deg_per_h_per_sqrt_h(si);
        case Term::R:
            return IeeeUnits::R_deg_per_h2(si);
    }
    return si;
}

std::optional<double> displayValue(const NoiseCoefficients& c, Term t, DisplayUnits u) {
    const auto& k = coefficient(c, t);
    if (!k.value || !std::isfinite(*k.value)) return std::nullopt;
    return toDisplay(t, *k.value, u);
}

QString coefficientText(const Coefficient& k, Term t, DisplayUnits u, int digits) {
    if (k.value && std::isfinite(*k.value)) {
        const QString v = formatValue(toDisplay(t, *k.value, u), digits);
        if (k.sigma && std::isfinite(*k.sigma))
            return QStringLiteral("%1 ± %2").arg(v, formatValue(toDisplay(t, *k.sigma, u), 2));
        return v;
    }
    if (k.upper_95 && std::isfinite(*k.upper_95))
        return QStringLiteral("< %1").arg(formatBound(toDisplay(t, *k.upper_95, u)));
    return QStringLiteral("—");
}

QString valueOrBound(const NoiseCoefficients& c, Term t, DisplayUnits u, int digits) {
    if (auto v = displayValue(c, t, u)) return formatValue(*v, digits);
    return coefficientText(coefficient(c, t), t, u, digits);
}

QString sourceLabel(CoefficientSource s) {
    switch (s) {
        case CoefficientSource::Fit:
            return QObject::tr("fit");
        case CoefficientSource::ReadOff:
            return QObject::tr("read off");
        case CoefficientSource::None:
            break;
    }
    return {};
}

QString tauRangeText(double lo, double hi) {
    if (!(hi > 0)) return {};
    if (!(lo > 0) || std::abs(hi - lo) <= 1e-12 * hi)
        return QStringLiteral("τ = %1 s").arg(formatValue(hi, 3));
    return QStringLiteral("τ = %1 … %2 s").arg(formatValue(lo, 3), formatValue(hi, 3));
}

QString coefficientExplanation(const Coefficient& k, Term t, DisplayUnits u) {
    QStringList lines;
    const QString head = QStringLiteral("%1 (%2)").arg(termSymbol(t), termName(t));
    const QString range = tauRangeText(k.tau_lo, k.tau_hi);
    if (k.value && std::isfinite(*k.value)) {
        lines << QStringLiteral("%1 = %2 %3%4")
                     .arg(head, coefficientText(k, t, u), termUnit(t, u),
                          k.sigma ? QObject::tr(" (± 1 σ)") : QString());
        switch (k.source) {
            case CoefficientSource::Fit:
                lines << QObject::tr("source: fit of the noise model");
                break;
            case CoefficientSource::ReadOff:
                lines << QObject::tr("source: read off the curve");
                break;
            case CoefficientSource::None:
                lines << QObject::tr("source: not stored in this results file");
                break;
        }
        if (!range.isEmpty()) lines << QObject::tr("from %1").arg(range);
    } else if (k.upper_95 && std::isfinite(*k.upper_95)) {
        lines << QObject::tr("%1 < %2 %3 (95 % upper bound)")
                     .arg(head, formatBound(toDisplay(t, *k.upper_95, u)), termUnit(t, u));
        lines << QObject::tr("not observable: no value, the curve only bounds it");
        if (!range.isEmpty()) lines << QObject::tr("bound set by the curve at %1").arg(range);
    } else {
        lines << QObject::tr("%1: not observable").arg(head);
        lines << QObject::tr(
            "no bound stored (a results file of an older Gyroprint); run the analysis again (F5) "
            "for it");
    }
    if (!k.note.empty()) lines << QString::fromStdString(k.note);
    return lines.join(QLatin1Char('\n'));
}

double termDeviation(Term t, double si, double tau) {
    NoiseCoefficients one;   // the core's model with this term alone
    noise_term(one, static_cast<int>(t)).value = si;
    return std::sqrt(model_avar(one, tau));
}

double rateFactor(DisplayUnits u) {
    return u == DisplayUnits::Ieee ? 180.0 / std::numbers::pi * 3600.0 : 1.0;
}

QString rateUnitName(DisplayUnits u) {
    return u == DisplayUnits::Ieee ? QStringLiteral("°/h") : QStringLiteral("rad/s");
}

double inputToDisplay(RateUnit in, DisplayUnits u) { return to_rad_per_s(in) * rateFactor(u); }

QString formatValue(double v, int digits) {
    if (!std::isfinite(v)) return QStringLiteral("—");
    return QString::number(v, 'g', digits);
}

QString formatBound(double v) {
    if (!std::isfinite(v)) return QStringLiteral("—");
    const double a = std::abs(v);
    if (a >= 10 && a < 1e6) {
        const double step = std::pow(10.0, std::floor(std::log10(a)) - 1);
        return QString::number(std::round(v / step) * step, 'f', 0);
    }
    return formatValue(v, 2);
}

}   // namespace gp::ui
