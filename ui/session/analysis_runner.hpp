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
        int axis = 0;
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
