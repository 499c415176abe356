#pragma once
// Strings that come from a file (sensor labels, column, topic and file names) as widgets may
// show them. Qt treats many widget texts as rich text when they look like HTML (chart titles,
// legends, axis titles, tool tips, message boxes, QLabel's AutoText): a label of 100 KB lays out
// for tens of seconds and `<img src="...">` makes Qt read a local file on the GUI thread. So every
// such string is made plain and short once, when the recording enters the window, and escaped
// where it meets a rich-text sink.
#include <QString>

#include <string>
#include <string_view>

namespace gp {
struct Recording;
}

namespace gp::ui {

inline constexpr int kDisplayTextMax = 120;   // characters; longer text ends in "…"

// Plain, printable, at most maxChars characters: invalid UTF-8 becomes U+FFFD, control and
// format characters (NUL, line breaks, bidi overrides) become spaces, runs of white space one
// space, and a longer text is cut with "…".
QString displayText(const QString& text, int maxChars = kDisplayTextMax);
QString displayText(std::string_view utf8, int maxChars = kDisplayTextMax);
std::string displayTextUtf8(std::string_view utf8, int maxChars = kDisplayTextMax);

// The recording's label and channel names through displayText, in place.
void makeDisplaySafe(Recording& rec);

// Plain text as a rich-text sink shows it literally (Qt Charts titles, legends, QLabel HTML).
inline QString richEscaped(const QString& plain) { return plain.toHtmlEscaped(); }

// A tool tip that shows `plain` literally: tool tips guess the format, so plain text that
// starts like a tag would be parsed as HTML; wrapped and escaped it is always rich, and inert.
QString plainToolTip(const QString& plain);

}   // namespace gp::ui
