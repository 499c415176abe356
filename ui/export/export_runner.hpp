#pragma once
// Runs one export at a time in the background. A job that has ended (finished, failed or
// cancelled) is kept alive until its worker step has returned: a cancel gives the export up at
// once, while the worker only notices at its next check.
#include <QObject>
#include <memory>
#include <vector>

#include "export/export_job.hpp"
#include "tasks/background_task.hpp"

namespace gp::ui {

class ExportRunner : public QObject, public BackgroundTask {
    Q_OBJECT
public:
    explicit ExportRunner(QObject* parent = nullptr);
    ~ExportRunner() override;   // cancels the export in progress, waits for every worker step

    bool busy() const override { return current_ != nullptr; }
    const ExportJob* current() const { return current_.get(); }
    // Starts `job` (the caller checks busy() first: one export at a time).
    void start(std::shared_ptr<ExportJob> job);
    void cancelAll() override;                // finished(Cancelled) is emitted before this returns
    int backgroundWorkers() const override;   // worker steps still running, also of ended exports
    void waitForWorkers() override;

signals:
    void progress(const QString& what, const QString& step, double fraction);
    // Once per job, after busy() turned false; `job` lives until the signal returns.
    void finished(gp::ui::ExportJob* job, gp::ui::ExportJob::Outcome outcome, const QString& error);

private:
    void onFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error);
    void prune();
    std::shared_ptr<ExportJob> current_;
    std::vector<std::shared_ptr<ExportJob>> ended_;
};

}   // namespace gp::ui
