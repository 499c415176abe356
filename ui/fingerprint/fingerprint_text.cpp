#include "fingerprint_text.hpp"

#include <vtkTextProperty.h>

#include <QFile>

#include <algorithm>
#include <cmath>

namespace gp::ui::fingerprint {

namespace {
const char* const kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const char* const kBoldFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
}   // namespace

bool haveUnicodeFont() {
    static const bool have = QFile::exists(QString::fromLatin1(kFontFile)) &&
                             QFile::exists(QString::fromLatin1(kBoldFontFile));
    return have;
}

// Falls back to ASCII spellings when no font with Greek glyphs is available.
std::string label(const QString& s) {
    QString t = s;
    if (!haveUnicodeFont()) {
        t.replace(QChar(0x03C4), QStringLiteral("tau"));
        t.replace(QChar(0x00B2), QStringLiteral("^2"));
        t.replace(QChar(0x2014), QStringLiteral("-"));
        t.replace(QChar(0x00B7), QStringLiteral("-"));
        t.replace(QChar(0x00D7), QStringLiteral("x"));
    }
    return t.toStdString();
}

void styleText(vtkTextProperty* p, double size, bool bold, const std::array<double, 3>& rgb,
               double opacity) {
    if (haveUnicodeFont()) {
        p->SetFontFamily(VTK_FONT_FILE);
        p->SetFontFile(bold ? kBoldFontFile : kFontFile);
    } else {
        p->SetFontFamilyToArial();
        p->SetBold(bold);
    }
    p->SetFontSize(std::max(6, static_cast<int>(std::lround(size))));
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetOpacity(opacity);
    p->SetShadow(false);
    p->SetItalic(false);
}

Ticks niceTicks(double lo, double hi) {
    Ticks t;
    const double span = hi - lo;
    if (!(span > 0.0)) {
        t.values = {lo};
        t.format = "%.2f";
        return t;
    }
    const double raw = span / 6.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    const double eps = step * 1e-6;
    for (double v = std::ceil((lo - eps) / step) * step; v <= hi + eps; v += step)
        t.values.push_back(std::abs(v) < eps ? 0.0 : v);
    const int digits = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    t.format = "%." + std::to_string(digits + (std::fmod(step / mag, 1.0) > 0.01 ? 1 : 0)) + "f";
    return t;
}

std::array<double, 3> rgbOf(const QColor& c) { return {c.redF(), c.greenF(), c.blueF()}; }

}   // namespace gp::ui::fingerprint
