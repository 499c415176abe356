#include "tasks/background_tasks.hpp"

#include <algorithm>

namespace gp::ui {

bool BackgroundTasks::busy() const {
    return std::any_of(tasks_.begin(), tasks_.end(),
                       [](const BackgroundTask* t) { return t->busy(); });
}

int BackgroundTasks::backgroundWorkers() const {
    int n = 0;
    for (const BackgroundTask* t : tasks_) n += t->backgroundWorkers();
    return n;
}

bool BackgroundTasks::cancelAll() {
    bool any = false;
    for (BackgroundTask* t : tasks_) {
        if (!t->busy()) continue;
        any = true;
        t->cancelAll();
    }
    return any;
}

void BackgroundTasks::waitForWorkers() {
    for (BackgroundTask* t : tasks_) t->waitForWorkers();
}

void BackgroundTasks::changed() {
    const bool b = busy();
    emit busyChanged(b);
    if (!b) emit idle();
}

}   // namespace gp::ui
