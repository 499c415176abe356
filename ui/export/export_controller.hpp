#pragma once
// The window's exports: each kind of export_registry.hpp's table written now on this thread
// (scripted exports, tests, --export) or started in the background from the Export menu's
// dialogs, one at a time, with progress and Esc like every background task; the outcome is
// told on the status line and by finished().
#include <QObject>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

#include "export/export_registry.hpp"
#include "main/window_feedback.hpp"

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace gp::ui {

class BackgroundTasks;
class ExportRunner;

class ExportController : public QObject {
    Q_OBJECT
public:
    using ContextSource = std::function<ExportContext()>;
    // `window`: the dialogs' parent; `persist`: the dialogs remember folders and sizes.
    ExportController(QWidget* window, ContextSource context, WindowFeedback feedback,
                     BackgroundTasks* tasks, bool persist);
    ~ExportController() override;   // cancels the export in progress, waits for its worker
    ExportRunner* runner() const { return runner_; }

    // `kind` to `path` at once: "" or the reason. fromLevel < 0: the recommended level.
    QString runNow(const QString& kind, const QString& path, QSize size = {}, int fromLevel = 0);
    // Every analysed axis of the recording shown, one results file each; `written` gets them.
    QString saveAllAxes(const QString& path, QStringList* written);
    // In the background; false (the reason shown, finished emitted) if it cannot start.
    bool start(const QString& kind, const QString& path, QSize size = {}, int fromLevel = 0);
    bool busy() const;
    void saveDialog();                        // File ▸ Save results
    void exportDialog(const QString& kind);   // an Export menu entry

signals:
    void finished(const QString& path, const QString& error);   // "" = written, "cancelled"

private:
    void onFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error);

    QWidget* window_;
    ContextSource context_;
    WindowFeedback feedback_;
    BackgroundTasks* tasks_;
    ExportRunner* runner_;
    bool persist_;
};

}   // namespace gp::ui
