#pragma once
// Text and colour helpers of the fingerprint scene: DejaVu fonts when installed (Greek glyphs),
// ASCII spellings otherwise, nice tick values, Qt colours as VTK triples.
#include <QColor>
#include <QString>

#include <array>
#include <string>
#include <vector>

class vtkTextProperty;

namespace gp::ui::fingerprint {

// Text colours on the dark background.
inline constexpr std::array<double, 3> kForeground{0.90, 0.92, 0.95};
inline constexpr std::array<double, 3> kDim{0.62, 0.67, 0.74};

bool haveUnicodeFont();
// The text as VTK draws it (UTF-8; tau, ^2, - and x spelled out without a Unicode font).
std::string label(const QString& s);
void styleText(vtkTextProperty* p, double size, bool bold, const std::array<double, 3>& rgb,
               double opacity = 1.0);

struct Ticks {
    std::vector<double> values;
    std::string format;
};
// "Nice" tick values (1, 2, 2.5, 5 x 10^k steps) inside [lo, hi], about 5-8 of them.
Ticks niceTicks(double lo, double hi);

std::array<double, 3> rgbOf(const QColor& c);

}   // namespace gp::ui::fingerprint
