#pragma once
// Runs EMDAV analyses one after the other on a worker thread (QtConcurrent::run + QPromise,
// watched by a QFutureWatcher). Progress is posted back to the GUI thread, throttled; a
// gp::CancelToken stops the engine at its next check. The GUI thread never computes.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <deque>
#include <memory>

#include "gyroprint/common/progress.hpp"
#include "session/dataset.hpp"
#include "tasks/background_task.hpp"

namespace gp::ui {

struct AnalysisOutcome {
    std::vector<std::shared_ptr<const EmdavResult>> results;   // one per job axis, in order
    std::shared_ptr<const EmdavResult> result;
    QString error;
    bool cancelled = false;
};

class AnalysisRunner : public QObject, public BackgroundTask {
    Q_OBJECT
public:
    explicit AnalysisRunner(QObject* parent = nullptr);
    ~AnalysisRunner() override;

    void enqueue(const DatasetPtr& ds, const AnalysisSettings& settings);
    // One run over several axes of the dataset (each analysed in turn on the worker thread;
    // a cancel keeps the axes already finished).
    void enqueueAxes(const DatasetPtr& ds, const AnalysisSettings& settings, std::vector<int> axes);
    // Cancels the running job and drops the queue, at once: the job's dataset gets its status,
    // cancelled(id) and idle() are emitted before this returns. The job's worker is told to stop
    // and ends in the background; whatever it returns then is discarded (results stored before
    // the cancel, e.g. finished axes of a multi-axis run, are kept).
    void cancelAll() override;
    bool busy() const override { return running_ != nullptr || !queue_.empty(); }
    int runningId() const;
    // Worker threads still running: the current job's and cancelled ones not yet stopped.
    int backgroundWorkers() const override;
    // Blocks until every worker ended, cancelled ones included (used on shutdown).
    void waitForWorkers() override;

signals:
    void started(int id, const QString& label);
    void progress(int id, const QString& stage, double fraction);
    void finished(int id);                 // the dataset's result/status fields were updated
    void axisFinished(int id, int axis);   // one axis of a multi-axis run is stored, more follow
    void failed(int id, const QString& message);
    void cancelled(int id);
    void idle();

private:
    struct Job {
        DatasetPtr ds;
        AnalysisSettings settings;
        std::vector<int> axes;
        std::size_t stored = 0;   // axes already stored (axisDone)
        quint64 serial = 0;
    };
    struct Mailbox;
    void startNext();
    void onFinished(quint64 serial, const QFuture<AnalysisOutcome>& future);
    void axisDone(quint64 serial, std::size_t index, std::shared_ptr<const EmdavResult> r);

    std::deque<Job> queue_;
    std::unique_ptr<Job> running_;
    std::shared_ptr<CancelToken> token_;
    std::shared_ptr<Mailbox> mailbox_;
    QFuture<AnalysisOutcome> future_;   // the running job's
    WorkerFutures abandoned_;           // cancelled jobs' workers
    quint64 serial_ = 0;
    QElapsedTimer clock_;
};

}   // namespace gp::ui
