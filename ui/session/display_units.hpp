#pragma once
// Conversions from the engine's units (input unit, SI coefficients) to what the views show.
#include <QString>
#include <optional>

#include "gyroprint/noise/noise_coefficients.hpp"
#include "session/analysis_settings.hpp"

namespace gp::ui {

enum class Term { Q = 0, N, B, K, R };
constexpr int kTermCount = kNoiseTerms;   // Term indexes noise_term()

QString termSymbol(Term t);   // "Q", "N", ...
QString termName(Term t);     // "Quantization", "Angle random walk", ...
QString termUnit(Term t, DisplayUnits u);
const Coefficient& coefficient(const NoiseCoefficients& c, Term t);
// SI value -> display units.
double toDisplay(Term t, double si, DisplayUnits u);
std::optional<double> displayValue(const NoiseCoefficients& c, Term t, DisplayUnits u);

// One coefficient as a table cell: "value ± sigma", "value" (no sigma), "< bound" (value null,
// its 95 % upper bound) or "—" (neither: e.g. a results file that stores no bounds). Display units.
QString coefficientText(const Coefficient& k, Term t, DisplayUnits u, int digits = 4);
// The value alone (reports, comparisons), else "< bound", else "—".
QString valueOrBound(const NoiseCoefficients& c, Term t, DisplayUnits u, int digits = 4);
// Where the number came from: the source, the taus it used, the 1-sigma and the engine's note.
QString coefficientExplanation(const Coefficient& k, Term t, DisplayUnits u);
QString sourceLabel(CoefficientSource s);   // "fit", "read off", "" (none)
// "τ = a … b s" (or "τ = a s" for one tau); "" when the range is unknown (0).
QString tauRangeText(double lo, double hi);
// Allan deviation of term t alone with coefficient `si` at tau (SI, rad/s): the model's
// sqrt(basis(tau)) x coefficient (noise_coefficients.hpp).
double termDeviation(Term t, double si, double tau);

// Rate: factor from rad/s to the display rate unit, and its name.
double rateFactor(DisplayUnits u);
QString rateUnitName(DisplayUnits u);
// Factor from a recording's unit to the display rate unit.
double inputToDisplay(RateUnit in, DisplayUnits u);

QString formatValue(double v, int digits = 4);
// A bound to two significant digits, without an exponent from 10 to 1e6 ("170", not "1.7e+02").
QString formatBound(double v);

}   // namespace gp::ui
