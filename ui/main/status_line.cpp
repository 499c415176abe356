#include "main/status_line.hpp"

#include <QLabel>
#include <QStatusBar>
#include <QTimer>

namespace gp::ui {

StatusLine::StatusLine(QStatusBar* bar) : QObject(bar) {
    file_ = new QLabel(bar);
    file_->setTextFormat(Qt::PlainText);   // file names and the reader's messages
    file_->setObjectName(QStringLiteral("statusFile"));
    file_->setSizePolicy(QSizePolicy::Ignored,
                         QSizePolicy::Preferred);   // a long message must not widen the window
    run_ = new QLabel(tr("no run yet"), bar);
    run_->setTextFormat(Qt::PlainText);
    run_->setObjectName(QStringLiteral("statusRun"));
    bar->addPermanentWidget(file_, 1);
    clear_ = new QTimer(this);
    clear_->setSingleShot(true);
    connect(clear_, &QTimer::timeout, this, [this] { showMessage(QString()); });
    bar->addPermanentWidget(run_);
}

void StatusLine::showMessage(const QString& text, int timeoutMs) {
    message_ = text;
    file_->setText(text.isEmpty() ? facts_ : text);
    if (timeoutMs > 0 && !text.isEmpty())
        clear_->start(timeoutMs);
    else
        clear_->stop();
}

void StatusLine::setFileFacts(const QString& text) {
    facts_ = text;
    if (message_.isEmpty()) file_->setText(facts_);
}

void StatusLine::setRun(const QString& text) { run_->setText(text); }

}   // namespace gp::ui
