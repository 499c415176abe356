#pragma once
// The status bar: a message for a while (or until replaced), else the facts of the file shown,
// and on the right what the last run did. Not QStatusBar::showMessage, which repaints
// synchronously (a whole-window composition with the GL view in the window: 30-60 ms under
// llvmpipe, e.g. in the middle of a cancel).
#include <QObject>
#include <QString>

QT_BEGIN_NAMESPACE
class QLabel;
class QStatusBar;
class QTimer;
QT_END_NAMESPACE

namespace gp::ui {

class StatusLine : public QObject {
    Q_OBJECT
public:
    explicit StatusLine(QStatusBar* bar);
    // `timeoutMs` > 0: the message goes after that long; "" goes back to the file facts.
    void showMessage(const QString& text, int timeoutMs = 0);
    QString message() const { return message_; }   // "" = none
    void setFileFacts(const QString& text);        // shown while there is no message
    void setRun(const QString& text);

private:
    QLabel* file_;
    QLabel* run_;
    QTimer* clear_;
    QString facts_, message_;
};

}   // namespace gp::ui
