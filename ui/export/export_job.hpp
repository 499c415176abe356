#pragma once
// One export (PNG, CSV, PDF ...) as a list of steps, so that Cancel works while it runs.
// Steps that need the GUI thread (rendering a chart widget) run one per event-loop turn and are
// each short; everything else (offscreen 3D render, composing, encoding, writing) runs on a
// worker with a CancelToken. Cancel gives the export up at once: finished(Cancelled) is emitted
// before cancel() returns, the worker notices at its next check. An export of one file writes it
// under a staging name (staged()) that the job renames to the target on the GUI thread once every
// step succeeded: the cancel and that commit are decided on one thread, so a cancelled export
// never leaves a file (old target untouched, staging file removed once the worker has ended) and
// a finished one is never reported as cancelled.
#include <QFuture>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "gyroprint/common/progress.hpp"

namespace gp::ui {

class ExportJob : public QObject {
    Q_OBJECT
public:
    enum class Where { Gui, Worker };
    enum class Outcome { Done, Failed, Cancelled };
    // A step returns "" or the reason the export failed. Worker steps must not touch widgets;
    // they share results with later steps through state the builder captures.
    using Step = std::function<QString(const CancelToken&)>;

    // `what` names the export for the user ("fingerprint PNG"); `path` is the file written.
    ExportJob(QString what, QString path);
    ~ExportJob() override;   // waits for a worker step still running

    void add(Where where, QString label, Step step);
    // The file the steps write instead of path(): a hidden name next to it with the same suffix.
    // Calling it makes the job commit (rename it over path()) when every step has succeeded.
    QString staged();

    void start();   // asynchronous; emits stepStarted per step and finished once
    QString
    runNow();        // every step on this thread, now (tests, scripted exports): "" or the reason
    void cancel();   // the export is given up; finished(Cancelled) is emitted before this returns
    bool active() const { return started_ && !ended_; }   // started, finished not yet emitted
    bool workerRunning() const;   // a worker step still executing (also after a cancel)
    void waitForWorker() const;

    static int alive();   // ExportJob objects in existence (tests: a cancelled export is freed)

    const QString& what() const { return what_; }
    const QString& path() const { return path_; }
    // Optional: the status line's text for an outcome (default: "Exported PATH" and the like),
    // e.g. which of several files were written before a cancel.
    std::function<QString(Outcome)> summary;
    // Exports of several files: a worker step notes each file it has committed (any thread).
    void noteWritten(const QString& file);
    QStringList written() const;

signals:
    void stepStarted(const QString& label, double fraction);
    void finished(gp::ui::ExportJob::Outcome outcome, const QString& error);
    void workerEnded();   // a worker step returned (also one given up by a cancel)

private:
    struct StepDef {
        Where where;
        QString label;
        Step run;
    };
    // Shared with the worker thread, which may outlive a cancel (never the job: ~ExportJob waits).
    struct Shared {
        CancelToken cancel;
        QString error;
    };
    void next();
    void end(Outcome o, const QString& error);
    QString commit();             // staging file -> path(): "" or the reason
    void removeStaging() const;   // after a failure or a cancel, once no worker writes it
    QString visible(QString error) const;

    QString what_, path_, staging_;
    std::vector<StepDef> steps_;
    std::size_t index_ = 0;
    bool started_ = false, ended_ = false, done_ = false;
    std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
    QFuture<void> worker_;
    mutable std::mutex writtenMutex_;
    QStringList written_;
};

}   // namespace gp::ui
