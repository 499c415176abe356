#include "export/export_controller.hpp"

#include <QWidget>

#include "export/export_dialog.hpp"
#include "export/export_runner.hpp"
#include "tasks/background_tasks.hpp"

namespace gp::ui {

ExportController::ExportController(QWidget* window, ContextSource context, WindowFeedback feedback,
                                   BackgroundTasks* tasks, bool persist)
    : QObject(window),
      window_(window),
      context_(std::move(context)),
      feedback_(std::move(feedback)),
      tasks_(tasks),
      runner_(new ExportRunner(this)),
      persist_(persist) {
    tasks_->add(runner_);
    connect(runner_, &ExportRunner::progress, this,
            [this](const QString& what, const QString& step, double f) {
                feedback_.progress(tr("exporting %1: %2").arg(what, step), f);
            });
    connect(runner_, &ExportRunner::finished, this, &ExportController::onFinished);
}

ExportController::~ExportController() {
    runner_->disconnect(this);
    delete runner_;
}

bool ExportController::busy() const { return runner_->busy(); }

QString ExportController::runNow(const QString& kind, const QString& path, QSize size,
                                 int fromLevel) {
    const ExportContext ctx = context_();
    if (fromLevel < 0) {
        const auto d = ctx.current();
        fromLevel = d && d->result ? d->result->recommended_level : 0;
    }
    QString err;
    auto job = buildExport(ctx, kind, path, size, fromLevel, &err);
    return job ? job->runNow() : err;
}

QString ExportController::saveAllAxes(const QString& path, QStringList* written) {
    QString err;
    auto job = buildExport(context_(), QStringLiteral("results"), path, {}, 0, &err);
    if (!job) return err;
    err = job->runNow();
    if (written) *written << job->written();
    return err;
}

bool ExportController::start(const QString& kind, const QString& path, QSize size, int fromLevel) {
    if (const ExportJob* running = runner_->current()) {
        feedback_.error(tr("Export"),
                        tr("The %1 export is still running; wait for it or cancel it (Esc).")
                            .arg(running->what()));
        return false;
    }
    QString err;
    auto job = buildExport(context_(), kind, path, size, fromLevel, &err);
    if (!job) {
        feedback_.error(tr("Export failed"), err);
        emit finished(path, err);
        return false;
    }
    const QString what = job->what();
    runner_->start(std::move(job));
    feedback_.progress(tr("exporting %1").arg(what), 0);
    tasks_->changed();
    return true;
}

void ExportController::onFinished(ExportJob* job, ExportJob::Outcome outcome,
                                  const QString& error) {
    const QString path = job->path();
    const QString summary = job->summary ? job->summary(outcome) : QString();
    switch (outcome) {
        case ExportJob::Outcome::Done:
            feedback_.status(summary.isEmpty() ? tr("Exported %1").arg(path) : summary, 8000);
            emit finished(path, QString());
            break;
        case ExportJob::Outcome::Cancelled:
            feedback_.status(
                summary.isEmpty()
                    ? tr("Export of the %1 cancelled: %2 was not written").arg(job->what(), path)
                    : summary,
                8000);
            emit finished(path, tr("cancelled"));
            break;
        case ExportJob::Outcome::Failed: {
            feedback_.status(summary.isEmpty() ? tr("Export failed: %1").arg(error)
                                               : summary + QStringLiteral(": ") + error,
                             15000);
            emit finished(path, error);
            const bool save = job->what() == findExport(QStringLiteral("results"))->name();
            feedback_.error(save ? tr("Save failed") : tr("Export failed"), error);
            break;
        }
    }
    tasks_->changed();
    if (outcome == ExportJob::Outcome::Cancelled) feedback_.progress(tr("cancelled"), -1);
}

void ExportController::saveDialog() {
    auto d = context_().current();
    if (!d || !d->result) {
        feedback_.error(tr("Save results"), tr("Run an analysis first (F5)."));
        return;
    }
    if (auto path = askResultsPath(window_, d, persist_, feedback_.dialogs()))
        start(QStringLiteral("results"), *path);   // in the background; Esc cancels it
}

void ExportController::exportDialog(const QString& kind) {
    const ExportKind* k = findExport(kind);
    auto d = context_().current();
    if (!k->comparison() && (!d || !d->result)) {
        feedback_.error(tr("Export"), tr("Run an analysis first (F5)."));
        return;
    }
    if (auto req = askExport(window_, *k, d, persist_))
        start(kind, req->path, req->size, req->fromLevel);   // in the background; Esc cancels
}

}   // namespace gp::ui
