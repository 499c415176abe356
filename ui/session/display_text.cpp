#include "session/display_text.hpp"

#include "gyroprint/recording/recording.hpp"

namespace gp::ui {

QString displayText(const QString& text, int maxChars) {
    QString out;
    out.reserve(std::min<qsizetype>(text.size(), qsizetype(maxChars) + 1));
    bool space = false;
    int chars = 0;
    for (auto it = text.cbegin(); it != text.cend(); ++it) {
        char32_t c = it->unicode();
        if (it->isHighSurrogate() && it + 1 != text.cend() && (it + 1)->isLowSurrogate()) {
            c = QChar::surrogateToUcs4(*it, *(it + 1));
            ++it;
        } else if (it->isSurrogate()) {
            c = 0xFFFD;
        }
        const auto cat = QChar::category(c);
        const bool blank = QChar::isSpace(c) || cat == QChar::Other_Control ||
                           cat == QChar::Other_Format || cat == QChar::Separator_Line ||
                           cat == QChar::Separator_Paragraph;
        if (blank) {
            space = !out.isEmpty();
            continue;
        }
        if (space) {
            if (chars + 1 >= maxChars) {
                out += QChar(0x2026);
                return out;
            }
            out += QLatin1Char(' ');
            ++chars;
            space = false;
        }
        if (chars >= maxChars) {
            out += QChar(0x2026);
            return out;
        }
        if (QChar::requiresSurrogates(c)) {
            out += QChar(QChar::highSurrogate(c));
            out += QChar(QChar::lowSurrogate(c));
        } else {
            out += QChar(char16_t(c));
        }
        ++chars;
    }
    return out;
}

QString displayText(std::string_view utf8, int maxChars) {
    // Only a bounded prefix is decoded: 4 bytes per character is the most UTF-8 needs, and the
    // white space that collapses is allowed for generously.
    const std::size_t keep = std::min<std::size_t>(utf8.size(), std::size_t(maxChars) * 16 + 64);
    QString s = displayText(QString::fromUtf8(utf8.data(), qsizetype(keep)), maxChars);
    if (keep < utf8.size() && !s.endsWith(QChar(0x2026))) s += QChar(0x2026);
    return s;
}

std::string displayTextUtf8(std::string_view utf8, int maxChars) {
    return displayText(utf8, maxChars).toStdString();
}

void makeDisplaySafe(Recording& rec) {
    rec.label = displayTextUtf8(rec.label);
    for (auto& c : rec.channels) c.name = displayTextUtf8(c.name);
}

QString plainToolTip(const QString& plain) {
    if (plain.isEmpty()) return plain;
    return QStringLiteral("<p style='white-space:pre-wrap'>") + plain.toHtmlEscaped() +
           QStringLiteral("</p>");
}

}   // namespace gp::ui
