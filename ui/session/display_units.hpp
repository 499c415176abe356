#pragma once
// Conversions from the engine's units (input unit, SI coefficients) to what the views show.
#include <QString>
#include <optional>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "session/analysis_settings.hpp"

namespace gp::ui {

enum class Term { Q = 0, N, B, K, R };
constexpr int kTermCount = 5;

QString termSymbol(Term t);          // "Q", "N", ...
QString termName(Term t);            // "Quantization", "Angle random walk", ...
QString termUnit(Term t, DisplayUnits u);
const Coefficient& coefficient(const NoiseCoefficients& c, Term t);
// SI value -> display units.
double toDisplay(Term t, double si, DisplayUnits u);
std::optional<double> displayValue(const NoiseCoefficients& c, Term t, DisplayUnits u);

// Rate: factor from rad/s to the display rate unit, and its name.
double rateFactor(DisplayUnits u);
QString rateUnitName(DisplayUnits u);
// Factor from a recording's unit to the display rate unit.
double inputToDisplay(RateUnit in, DisplayUnits u);

QString formatValue(double v, int digits = 4);

} // namespace gp::ui
