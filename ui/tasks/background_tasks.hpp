#pragma once
// The window's background tasks as one: busy if any is, one cancel for all of them, and the
// progress area's busy state and the window's idle() derived from them in one place.
#include <QObject>
#include <vector>

#include "tasks/background_task.hpp"

namespace gp::ui {

class BackgroundTasks : public QObject {
    Q_OBJECT
public:
    explicit BackgroundTasks(QObject* parent = nullptr) : QObject(parent) {}
    void add(BackgroundTask* task) { tasks_.push_back(task); }   // not owned
    bool busy() const;
    int backgroundWorkers() const;
    // Gives up everything in flight, at once; false if nothing was running.
    bool cancelAll();
    void waitForWorkers();
    // A task started or ended something: emits busyChanged and, when none is busy, idle().
    void changed();

signals:
    void busyChanged(bool busy);
    void idle();

private:
    std::vector<BackgroundTask*> tasks_;
};

}   // namespace gp::ui
