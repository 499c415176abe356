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

namespace gp::ui {

struct AnalysisOutcome {
    std::vector<std::shared_ptr<const EmdavResult>> results;   // one per job axis, in order
    std::shared_ptr<const EmdavResult> result;
    QString error;
    bool cancelled = false;
};

class AnalysisRunner : public QObject {
    Q_OBJECT
public:
    explicit AnalysisRunner(QObject* parent = nullptr);
    ~AnalysisRunner() override;

    void enqueue(const DatasetPtr& ds, const AnalysisSettings& settings);
    // One run over several axes of the dataset (each analysed in turn on the worker thread;
    // a cancel keeps the axes already finished).
    void enqueueAxes(const DatasetPtr& ds, const AnalysisSettings& settings, std::vector<int> axes);
    void cancelAll();          // cancels the running job and drops the queue
    bool busy() const { return running_ != nullptr || !queue_.empty(); }
    int runningId() const;
    // Blocks until the current job ended (used on shutdown).
    void waitForFinished();

signals:
    void started(int id, const QString& label);
    void progress(int id, const QString& stage, double fraction);
    void finished(int id);       // the dataset's result/status fields were updated
    void failed(int id, const QString& message);
    void cancelled(int id);
    void idle();

private:
    struct Job {
        DatasetPtr ds;
        AnalysisSettings settings;
        std::vector<int> axes;
    };
    struct Mailbox;
    void startNext();
    void onFinished();

    std::deque<Job> queue_;
    std::unique_ptr<Job> running_;
    std::shared_ptr<CancelToken> token_;
    std::shared_ptr<Mailbox> mailbox_;
    QFutureWatcher<AnalysisOutcome> watcher_;
    QElapsedTimer clock_;
};

} // namespace gp::ui
