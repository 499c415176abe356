#include "main/load_queue.hpp"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "session/session_file.hpp"
#include "widgets/import_dialog.hpp"

namespace gp::ui {

LoadOutcome readLoad(const LoadRequest& req, const Progress* progress) {
    using Kind = LoadRequest::Kind;
    LoadOutcome out;
    const std::string path = req.path.toStdString();
    try {
        const bool session = req.kind == Kind::Session ||
                             (req.kind == Kind::Hdf5 && isResultsFile(req.path, progress));
        if (session) {
            out.session = std::make_shared<LoadedSession>(loadSession(req.path, progress));
            out.rec = std::move(out.session->recording);
        } else if (req.kind == Kind::Bag) {
            out.rec = read_bag_recording(path, req.topic.toStdString(), req.opts);
            if (!req.opts.label.empty()) out.rec.label = req.opts.label;
        } else {
            out.rec = read_recording(path, req.opts, progress);
            out.unreadAccelerometers = ImportDialog::unreadAccelerometers(req.path, req.opts);
        }
    } catch (const Cancelled&) { out.cancelled = true; } catch (const std::exception& e) {
        out.error = QString::fromUtf8(e.what());
    }
    return out;
}

LoadQueue::LoadQueue(QObject* parent) : QObject(parent), poll_(new QTimer(this)) {
    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this, [this] {
        if (state_ && !state_->cancel.cancelled())
            emit progress(state_->name, state_->fraction.load(std::memory_order_relaxed));
    });
}

LoadQueue::~LoadQueue() {
    pending_.clear();
    if (state_) state_->cancel.cancel();
    waitForWorkers();
}

void LoadQueue::enqueue(LoadRequest req) {
    pending_.push_back(std::move(req));
    if (!loading_)
        startNext();
    else if (state_)
        emit queuedBehind(state_->path, int(pending_.size()));
}

void LoadQueue::cancelAll() {
    pending_.clear();
    if (!state_) return;
    state_->cancel.cancel();
    state_->abandoned = true;
    const QString path = state_->path;
    state_.reset();
    loading_ = false;
    poll_->stop();
    emit cancelled(path);
}

void LoadQueue::startNext() {
    if (pending_.empty()) {
        loading_ = false;
        emit drained();
        return;
    }
    loading_ = true;
    LoadRequest req = pending_.front();
    pending_.pop_front();
    auto state = std::make_shared<State>();
    state->name = QFileInfo(req.path).fileName();
    state->path = req.path;
    state_ = state;
    emit started(req.path, int(pending_.size()));
    poll_->start();
    auto* w = new QFutureWatcher<LoadOutcome>(this);
    connect(w, &QFutureWatcher<LoadOutcome>::finished, this, [this, w, req, state] {
        w->deleteLater();
        if (state->abandoned) return;   // cancelled: the queue moved on at the click
        LoadOutcome out = w->result();
        poll_->stop();
        state_.reset();
        emit loaded(req, out);
        startNext();
    });
    const auto future = QtConcurrent::run([req, state] {
        Progress progress;
        progress.cancel = &state->cancel;
        progress.report = [&state](std::string_view, double f) {
            state->fraction.store(f, std::memory_order_relaxed);
        };
        return readLoad(req, &progress);
    });
    workers_.add(QFuture<void>(future));
    w->setFuture(future);
}

}   // namespace gp::ui
