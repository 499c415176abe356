#include "tasks/background_task.hpp"

#include <algorithm>

namespace gp::ui {

void WorkerFutures::add(QFuture<void> f) {
    prune();
    futures_.push_back(std::move(f));
}

int WorkerFutures::running() const {
    return int(std::count_if(futures_.begin(), futures_.end(),
                             [](const QFuture<void>& f) { return !f.isFinished(); }));
}

void WorkerFutures::waitAll() {
    for (auto& f : futures_) f.waitForFinished();
    futures_.clear();
}

void WorkerFutures::prune() {
    std::erase_if(futures_, [](const QFuture<void>& f) { return f.isFinished(); });
}

}   // namespace gp::ui
