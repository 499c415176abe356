#include "export/export_runner.hpp"

#include <QTimer>

namespace gp::ui {

ExportRunner::ExportRunner(QObject* parent) : QObject(parent) {}

ExportRunner::~ExportRunner() {
    if (current_) {
        current_->disconnect(this);
        current_->cancel();
        current_->waitForWorker();
    }
    waitForWorkers();
}

void ExportRunner::start(std::shared_ptr<ExportJob> job) {
    prune();
    current_ = std::move(job);
    ExportJob* j = current_.get();
    connect(j, &ExportJob::stepStarted, this, [this, j](const QString& label, double f) {
        if (current_.get() == j) emit progress(j->what(), label, f);
    });
    connect(j, &ExportJob::finished, this,
            [this, j](ExportJob::Outcome o, const QString& e) { onFinished(j, o, e); });
    connect(j, &ExportJob::workerEnded, this,
            [this] { QTimer::singleShot(0, this, [this] { prune(); }); });
    j->start();
}

void ExportRunner::cancelAll() {
    if (current_) current_->cancel();
}

int ExportRunner::backgroundWorkers() const {
    int n = 0;
    for (const auto& j : ended_) n += j->workerRunning() ? 1 : 0;
    if (current_ && current_->workerRunning()) ++n;
    return n;
}

void ExportRunner::waitForWorkers() {
    for (const auto& j : ended_) j->waitForWorker();
}

void ExportRunner::onFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error) {
    // The job is still on the stack (this runs inside its signal): keep it alive until later.
    if (current_.get() == job) ended_.push_back(std::move(current_));
    current_.reset();
    QTimer::singleShot(0, this, [this] { prune(); });
    emit finished(job, outcome, error);
}

void ExportRunner::prune() {
    std::erase_if(ended_, [](const std::shared_ptr<ExportJob>& j) { return !j->workerRunning(); });
}

}   // namespace gp::ui
