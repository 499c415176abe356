#pragma once
// The files waiting to be opened and the one being read. One file is read at a time on a
// worker thread (recordings, ROS 2 bags, saved results); the queue reports each outcome in
// the order the files were queued. Cancel drops the queue and gives the load in flight up at
// once: its worker ends in the background and what it returns late is discarded.
#include <QFuture>
#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <deque>
#include <memory>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"
#include "tasks/background_task.hpp"

QT_BEGIN_NAMESPACE
class QTimer;
QT_END_NAMESPACE

namespace gp::ui {

struct LoadedSession;

struct LoadRequest {
    // Hdf5: a recording or a saved results file, told apart on the worker (the probe runs
    // libhdf5 in the helper process, which can take up to its timeout on a hostile file).
    enum class Kind { Recording, Bag, Session, Hdf5 };
    QString path;
    ReadOptions opts;
    Kind kind = Kind::Recording;
    QString topic;   // bags: "" = the only Imu topic
};

struct LoadOutcome {
    Recording rec;
    QString error;
    bool cancelled = false;
    std::shared_ptr<LoadedSession> session;   // a results file: its result and settings
    QStringList unreadAccelerometers;         // text recordings read with explicit columns
};

// Reads one file as `req` says, on the calling thread; `progress` is polled for cancel.
LoadOutcome readLoad(const LoadRequest& req, const Progress* progress);

class LoadQueue : public QObject, public BackgroundTask {
    Q_OBJECT
public:
    explicit LoadQueue(QObject* parent = nullptr);
    ~LoadQueue() override;   // cancels, waits for the workers

    void enqueue(LoadRequest req);
    bool busy() const override { return loading_ || !pending_.empty(); }   // reading, or queued
    int queued() const { return int(pending_.size()); }   // waiting behind the one read
    // Drops the queue and gives up the load in flight (cancelled(path) when one was read).
    void cancelAll() override;
    int backgroundWorkers() const override { return workers_.running(); }
    void waitForWorkers() override { workers_.waitAll(); }

signals:
    void started(const QString& path, int queuedAfter);
    void queuedBehind(const QString& pathInFlight, int queued);   // a file queued while one is read
    void progress(const QString& fileName, double fraction);      // polled while one is read
    // The outcome of a load (not of a cancelled one). busy() still counts it: the next file
    // starts, or drained() follows, after the handlers returned.
    void loaded(const gp::ui::LoadRequest& req, gp::ui::LoadOutcome& outcome);
    void drained();                        // nothing left to read
    void cancelled(const QString& path);   // the load in flight was given up

private:
    // The load in flight, shared with its worker thread (which never touches the queue):
    // cancel sets the flag, the poll timer reports the fraction the reader last reported.
    struct State {
        CancelToken cancel;
        std::atomic<double> fraction{0};
        QString name, path;       // set before the worker starts, read on the GUI thread only
        bool abandoned = false;   // GUI thread only: cancelled, the late outcome is discarded
    };
    void startNext();
    std::deque<LoadRequest> pending_;
    bool loading_ = false;
    std::shared_ptr<State> state_;
    WorkerFutures workers_;   // the load in flight and given-up ones still ending
    QTimer* poll_;
};

}   // namespace gp::ui
