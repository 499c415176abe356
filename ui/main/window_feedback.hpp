#pragma once
// How the window's controllers tell the user something: the status line, message boxes
// (stderr instead while dialogs are suppressed, for tests and headless runs) and the progress
// area. The window provides the functions; controllers hold a copy.
#include <QString>
#include <functional>

namespace gp::ui {

struct WindowFeedback {
    std::function<void(const QString& text, int timeoutMs)> status;
    std::function<void(const QString& title, const QString& message)> error;
    std::function<void(const QString& stage, double fraction)> progress;   // fraction < 0: none
    std::function<bool()> dialogs;   // message and confirmation boxes may be shown
};

}   // namespace gp::ui
