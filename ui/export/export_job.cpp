#include "export/export_job.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QRandomGenerator>
#include <QThreadPool>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

namespace gp::ui {

static std::atomic<int> g_alive{0};

// Exports get threads of their own: in the global pool (2 threads here) they could wait behind
// a running analysis and a cancelled one still ending.
static QThreadPool* exportPool() {
    static QThreadPool pool;
    return &pool;
}

ExportJob::ExportJob(QString what, QString path) : what_(std::move(what)), path_(std::move(path)) {
    ++g_alive;
}

ExportJob::~ExportJob() {
    shared_->cancel.cancel();
    waitForWorker();
    if (!done_) removeStaging();
    --g_alive;
}

QString ExportJob::staged() {
    if (staging_.isEmpty()) {
        const QFileInfo fi(path_);
        const QString suffix = fi.suffix().isEmpty() ? QString() : QLatin1Char('.') + fi.suffix();
        staging_ = fi.dir().filePath(
            QStringLiteral(".%1.part-%2%3")
                .arg(fi.fileName())
                .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'))
                .arg(suffix));
    }
    return staging_;
}

QString ExportJob::commit() {
    if (staging_.isEmpty()) return {};
    // A replaced file keeps its permissions, as with QSaveFile.
    if (QFileInfo::exists(path_)) QFile::setPermissions(staging_, QFile::permissions(path_));
    if (::rename(QFile::encodeName(staging_).constData(), QFile::encodeName(path_).constData()) !=
        0) {
        const QString why = QString::fromLocal8Bit(std::strerror(errno));
        removeStaging();
        return tr("cannot write %1: %2").arg(path_, why);
    }
    return {};
}

void ExportJob::removeStaging() const {
    if (!staging_.isEmpty()) QFile::remove(staging_);
}

int ExportJob::alive() { return g_alive.load(); }

void ExportJob::add(Where where, QString label, Step step) {
    steps_.push_back({where, std::move(label), std::move(step)});
}

// A step that throws (std::bad_alloc on a huge export, an HDF5 error) fails the export with
// the reason instead of ending the program.
static QString runStep(const ExportJob::Step& step, const CancelToken& cancel) {
    try {
        return step(cancel);
    } catch (const std::exception& e) { return QString::fromUtf8(e.what()); } catch (...) {
        return QObject::tr("unexpected error");
    }
}

QString ExportJob::runNow() {
    started_ = true;
    ended_ = true;
    for (const auto& s : steps_) {
        const QString err = runStep(s.run, shared_->cancel);
        if (!err.isEmpty()) {
            removeStaging();
            return visible(err);
        }
    }
    const QString err = commit();
    done_ = err.isEmpty();
    return err;
}

void ExportJob::start() {
    started_ = true;
    QTimer::singleShot(0, this, &ExportJob::next);
}

void ExportJob::next() {
    if (ended_) return;
    if (index_ == steps_.size()) {
        // On the GUI thread, like cancel(): whichever comes first decides, nothing in between.
        const QString err = commit();
        done_ = err.isEmpty();
        end(done_ ? Outcome::Done : Outcome::Failed, err);
        return;
    }
    const StepDef& s = steps_[index_];
    emit stepStarted(s.label, double(index_) / double(steps_.size()));
    if (s.where == Where::Gui) {
        const QString err = runStep(s.run, shared_->cancel);
        ++index_;
        if (!err.isEmpty()) {
            removeStaging();
            end(Outcome::Failed, err);
        } else {
            QTimer::singleShot(0, this,
                               &ExportJob::next);   // input (a Cancel click) is handled first
        }
        return;
    }
    auto* watcher = new QFutureWatcher<void>(this);
    connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher] {
        watcher->deleteLater();
        if (ended_) removeStaging();   // cancelled meanwhile: nothing writes the staging file now
        emit workerEnded();
        if (ended_) return;   // the outcome was given at the click
        ++index_;
        if (!shared_->error.isEmpty()) {
            removeStaging();
            end(Outcome::Failed, shared_->error);
        } else {
            next();
        }
    });
    worker_ = QtConcurrent::run(exportPool(), [shared = shared_, step = s.run] {
        if (shared->cancel.cancelled()) return;
        shared->error = runStep(step, shared->cancel);
    });
    watcher->setFuture(worker_);
}

void ExportJob::cancel() {
    shared_->cancel.cancel();
    if (started_ && !ended_) {
        if (!workerRunning()) removeStaging();   // else once it has ended (it may still write it)
        end(Outcome::Cancelled, {});
    }
}

void ExportJob::end(Outcome o, const QString& error) {
    ended_ = true;
    emit finished(o, visible(error));
}

// Writers name the file they failed on: the user chose path(), not the staging name.
QString ExportJob::visible(QString error) const {
    if (!staging_.isEmpty()) error.replace(staging_, path_);
    return error;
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

}   // namespace gp::ui
