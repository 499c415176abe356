#include "export/export_job.hpp"

#include <QFutureWatcher>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace gp::ui {

ExportJob::ExportJob(QString what, QString path) : what_(std::move(what)), path_(std::move(path)) {}

ExportJob::~ExportJob() {
    shared_->cancel.cancel();
    waitForWorker();
}

void ExportJob::add(Where where, QString label, Step step) {
    steps_.push_back({where, std::move(label), std::move(step)});
}

// A step that throws (std::bad_alloc on a huge export, an HDF5 error) fails the export with
// the reason instead of ending the program.
static QString runStep(const ExportJob::Step& step, const CancelToken& cancel) {
    try {
        return step(cancel);
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    } catch (...) {
        return QObject::tr("unexpected error");
    }
}

QString ExportJob::runNow() {
    started_ = true;
    for (const auto& s : steps_) {
        const QString err = runStep(s.run, shared_->cancel);
        if (!err.isEmpty()) {
            ended_ = true;
            return err;
        }
    }
    ended_ = true;
    return {};
}

void ExportJob::start() {
    started_ = true;
    QTimer::singleShot(0, this, &ExportJob::next);
}

void ExportJob::next() {
    if (ended_) return;
    if (index_ == steps_.size()) {
        end(Outcome::Done, {});
        return;
    }
    const StepDef& s = steps_[index_];
    emit stepStarted(s.label, double(index_) / double(steps_.size()));
    if (s.where == Where::Gui) {
        const QString err = runStep(s.run, shared_->cancel);
        ++index_;
        if (!err.isEmpty()) end(Outcome::Failed, err);
        else QTimer::singleShot(0, this, &ExportJob::next);   // input (a Cancel click) is handled first
        return;
    }
    auto* watcher = new QFutureWatcher<void>(this);
    connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher] {
        watcher->deleteLater();
        emit workerEnded();
        if (ended_) return;   // cancelled meanwhile: the outcome was given at the click
        ++index_;
        if (!shared_->error.isEmpty()) end(Outcome::Failed, shared_->error);
        else next();
    });
    worker_ = QtConcurrent::run([shared = shared_, step = s.run] {
        if (shared->cancel.cancelled()) return;
        shared->error = runStep(step, shared->cancel);
    });
    watcher->setFuture(worker_);
}

void ExportJob::cancel() {
    shared_->cancel.cancel();
    if (started_ && !ended_) end(Outcome::Cancelled, {});
}

void ExportJob::end(Outcome o, const QString& error) {
    ended_ = true;
    emit finished(o, error);
}

void ExportJob::noteWritten(const QString& file) {
    std::lock_guard<std::mutex> lock(writtenMutex_);
    written_ << file;
}

QStringList ExportJob::written() const {
    std::lock_guard<std::mutex> lock(writtenMutex_);
    return written_;
}

// A default QFuture is an empty, finished one: no worker yet reads as none running.
bool ExportJob::workerRunning() const { return !worker_.isFinished(); }

void ExportJob::waitForWorker() const { QFuture<void>(worker_).waitForFinished(); }

} // namespace gp::ui
