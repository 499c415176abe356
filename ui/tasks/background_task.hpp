#pragma once
// The one behaviour shared by everything the window runs on worker threads (file loads,
// analyses, exports). A task is busy while work is queued or running. Cancel gives all of it up
// at once: the task is idle when cancelAll() returns, its signals have told the window, and the
// workers still running end in the background; what they return late is discarded. Only on
// shutdown does anyone wait for them.
#include <QFuture>
#include <vector>

namespace gp::ui {

class BackgroundTask {
public:
    virtual ~BackgroundTask() = default;
    virtual bool busy() const = 0;
    virtual void cancelAll() = 0;
    // Worker threads still running: the current work's and given-up ones not yet ended.
    virtual int backgroundWorkers() const = 0;
    virtual void waitForWorkers() = 0;
};

// Worker futures a task has given up on (or still runs), until each has ended.
class WorkerFutures {
public:
    void add(QFuture<void> f);
    int running() const;   // not finished yet
    void waitAll();        // blocks until every one ended; forgets them
    void prune();          // forgets the finished ones

private:
    std::vector<QFuture<void>> futures_;
};

}   // namespace gp::ui
