#include "session/display_units.hpp"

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
        case Term::Q: return QStringLiteral("arcsec");
        case Term::N: return QStringLiteral("°/√h");
        case Term::B: return QStringLiteral("°/h");
        case Term::K: return QStringLiteral("°/h/√h");
        case Term::R: return QStringLiteral("°/h²");
        }
    }
    switch (t) {
    case Term::Q: return QStringLiteral("rad");
    case Term::N: return QStringLiteral("rad/√s");
    case Term::B: return QStringLiteral("rad/s");
    case Term::K: return QStringLiteral("rad/s/√s");
    case Term::R: return QStringLiteral("rad/s²");
    }
    return {};
}

const Coefficient& coefficient(const NoiseCoefficients& c, Term t) {
    switch (t) {
    case Term::Q: return c.Q;
    case Term::N: return c.N;
    case Term::B: return c.B;
    case Term::K: return c.K;
    case Term::R: return c.R;
    }
    return c.Q;
}

double toDisplay(Term t, double si, DisplayUnits u) {
    if (u == DisplayUnits::Si) return si;
    switch (t) {
    case Term::Q: return IeeeUnits::Q_arcsec(si);
    case Term::N: return IeeeUnits::N_deg_per_sqrt_h(si);
    case Term::B: return IeeeUnits::B_deg_per_h(si);
    case Term::K: return IeeeUnits::K_deg_per_h_per_sqrt_h(si);
    case Term::R: return IeeeUnits::R_deg_per_h2(si);
    }
    return si;
}

std::optional<double> displayValue(const NoiseCoefficients& c, Term t, DisplayUnits u) {
    const auto& k = coefficient(c, t);
    if (!k.value || !std::isfinite(*k.value)) return std::nullopt;
    return toDisplay(t, *k.value, u);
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

} // namespace gp::ui
