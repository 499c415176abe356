#include "session/analysis_runner.hpp"

#include <QPointer>
#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <mutex>

#include "gyroprint/common/error.hpp"

namespace gp::ui {

struct AnalysisRunner::Mailbox {
    std::mutex mutex;
    QString stage;
    double fraction = 0;
    std::atomic<bool> pending{false};
};

AnalysisRunner::AnalysisRunner(QObject* parent) : QObject(parent) {}

AnalysisRunner::~AnalysisRunner() {
    queue_.clear();
    if (token_) token_->cancel();
    waitForWorkers();
}

int AnalysisRunner::runningId() const { return running_ ? running_->ds->id : 0; }

void AnalysisRunner::enqueue(const DatasetPtr& ds, const AnalysisSettings& settings) {
    if (ds) enqueueAxes(ds, settings, {ds->axis});
}

void AnalysisRunner::enqueueAxes(const DatasetPtr& ds, const AnalysisSettings& settings,
                                 std::vector<int> axes) {
    if (!ds || axes.empty()) return;
    // Replace a queued job of the same dataset with the newer settings.
    for (auto it = queue_.begin(); it != queue_.end();) {
        if (it->ds->id == ds->id)
            it = queue_.erase(it);
        else
            ++it;
    }
    queue_.push_back(Job{ds, settings, std::move(axes)});
    ds->status = tr("queued");
    if (!running_) startNext();
}

void AnalysisRunner::cancelAll() {
    for (auto& j : queue_) j.ds->status = j.ds->result ? tr("done") : tr("not analysed");
    queue_.clear();
    if (running_) {
        // Give the job up now; its worker stops at the engine's next check, in the background.
        token_->cancel();
        abandoned_.add(QFuture<void>(future_));
        future_ = {};
        token_.reset();
        mailbox_.reset();
        Job job = std::move(*running_);
        running_.reset();
        job.ds->status = job.ds->result ? tr("done (last run cancelled)") : tr("cancelled");
        if (job.stored > 0 && job.axes.size() > 1)
            job.ds->status =
                tr("%1 of %2 axes done (cancelled)").arg(job.stored).arg(job.axes.size());
        emit cancelled(job.ds->id);
    }
    emit idle();
}

int AnalysisRunner::backgroundWorkers() const {
    int n = future_.isValid() && !future_.isFinished() ? 1 : 0;
    return n + abandoned_.running();
}

void AnalysisRunner::waitForWorkers() {
    if (future_.isValid()) future_.waitForFinished();
    abandoned_.waitAll();
}

void AnalysisRunner::startNext() {
    if (queue_.empty()) {
        emit idle();
        return;
    }
    // Cancelled workers that ended: their futures (and the results they hold) go.
    abandoned_.prune();
    running_ = std::make_unique<Job>(std::move(queue_.front()));
    queue_.pop_front();
    running_->serial = ++serial_;
    const quint64 serial = running_->serial;
    token_ = std::make_shared<CancelToken>();
    mailbox_ = std::make_shared<Mailbox>();
    running_->ds->status = tr("running");
    const int id = running_->ds->id;
    emit started(id, running_->ds->label());

    DatasetPtr ds = running_->ds;
    const std::vector<int> axes = running_->axes;
    EmdavSettings es = running_->settings.emdav;
    es.keep_imfs = true;   // the IMF views and denoising read them
    auto token = token_;
    auto mailbox = mailbox_;
    QPointer<AnalysisRunner> self(this);
    clock_.start();

    QFuture<AnalysisOutcome> future = QtConcurrent::run(
        [ds, axes, es, token, mailbox, self, id, serial](QPromise<AnalysisOutcome>& promise) {
            AnalysisOutcome out;
            Progress progress;
            progress.cancel = token.get();
            std::size_t current = 0;   // index into axes
            progress.report = [&](std::string_view stage, double fraction) {
                {
                    std::lock_guard lock(mailbox->mutex);
                    QString st = QString::fromUtf8(stage.data(), int(stage.size()));
                    if (axes.size() > 1) {
                        const int ax = axes[current];
                        const QString name =
                            ax >= 0 && ax < int(ds->recording.channels.size())
                                ? QString::fromStdString(ds->recording.channels[ax].name)
                                : QString::number(ax);
                        st = QStringLiteral("axis %1 (%2/%3): %4")
                                 .arg(name)
                                 .arg(current + 1)
                                 .arg(axes.size())
                                 .arg(st);
                    }
                    mailbox->stage = st;
                    mailbox->fraction = (double(current) + fraction) / double(axes.size());
                }
                if (promise.isCanceled()) token->cancel();
                if (!mailbox->pending.exchange(true) && self) {
                    QMetaObject::invokeMethod(
                        self.data(),
                        [self, mailbox, id] {
                            QString st;
                            double fr;
                            {
                                std::lock_guard lock(mailbox->mutex);
                                st = mailbox->stage;
                                fr = mailbox->fraction;
                            }
                            mailbox->pending = false;
                            // A cancelled job's late reports are dropped (the window is idle).
                            if (self && self->mailbox_ == mailbox) emit self->progress(id, st, fr);
                        },
                        Qt::QueuedConnection);
                }
            };
            try {
                for (current = 0; current < axes.size(); ++current) {
                    const int axis = axes[current];
                    if (axis < 0 || axis >= int(ds->recording.channels.size()))
                        throw InputError(ds->path.toStdString(), "no such axis");
                    const auto& ch = ds->recording.channels[axis];
                    auto r =
                        run_emdav(ch.samples, ds->recording.sample_rate_hz, ch.unit, es, &progress);
                    if (token->cancelled()) throw Cancelled();
                    out.results.push_back(std::make_shared<const EmdavResult>(std::move(r)));
                    // An axis of a multi-axis run is shown as soon as it is done (and kept if
                    // the rest is cancelled); the last one comes with the outcome.
                    if (current + 1 < axes.size() && self) {
                        auto done = out.results.back();
                        const std::size_t index = current;
                        QMetaObject::invokeMethod(
                            self.data(),
                            [self, serial, index, done] {
                                if (self) self->axisDone(serial, index, done);
                            },
                            Qt::QueuedConnection);
                    }
                }
                out.result = out.results.empty() ? nullptr : out.results.front();
            } catch (const Cancelled&) { out.cancelled = true; } catch (const std::exception& e) {
                out.error = QString::fromUtf8(e.what());
            } catch (...) { out.error = QStringLiteral("unknown error"); }
            promise.addResult(std::move(out));
        });
    future_ = future;
    auto* watcher = new QFutureWatcher<AnalysisOutcome>(this);
    connect(watcher, &QFutureWatcher<AnalysisOutcome>::finished, this, [this, watcher, serial] {
        watcher->deleteLater();
        onFinished(serial, watcher->future());
    });
    watcher->setFuture(future);
}

void AnalysisRunner::axisDone(quint64 serial, std::size_t index,
                              std::shared_ptr<const EmdavResult> r) {
    if (!running_ || running_->serial != serial || index != running_->stored ||
        index >= running_->axes.size())
        return;
    running_->ds->storeResult(running_->axes[index], std::move(r), running_->settings);
    ++running_->stored;
    emit axisFinished(running_->ds->id, running_->axes[index]);
}

void AnalysisRunner::onFinished(quint64 serial, const QFuture<AnalysisOutcome>& future) {
    if (!running_ || running_->serial != serial) {
        // A cancelled job's worker ended: its result is discarded.
        abandoned_.prune();
        return;
    }
    Job job = std::move(*running_);
    running_.reset();
    future_ = {};
    AnalysisOutcome out;
    if (future.resultCount() > 0)
        out = future.result();
    else
        out.error = tr("the analysis ended without a result");
    const double seconds = clock_.elapsed() / 1000.0;
    const int id = job.ds->id;
    // Axes finished before an error are kept (those before a cancel were stored by axisDone).
    for (std::size_t i = job.stored; i < out.results.size() && i < job.axes.size(); ++i)
        job.ds->storeResult(job.axes[i], out.results[i], job.settings);
    const bool some = !out.results.empty();
    if (out.cancelled) {
        job.ds->status = job.ds->result ? tr("done (last run cancelled)") : tr("cancelled");
        if (some && job.axes.size() > 1)
            job.ds->status =
                tr("%1 of %2 axes done (cancelled)").arg(out.results.size()).arg(job.axes.size());
        emit cancelled(id);
    } else if (!out.error.isEmpty()) {
        job.ds->status = tr("error: %1").arg(out.error);
        emit failed(id, out.error);
    } else {
        job.ds->status =
            job.axes.size() > 1
                ? tr("%1 axes done in %2 s").arg(job.axes.size()).arg(seconds, 0, 'f', 2)
                : tr("done in %1 s").arg(seconds, 0, 'f', 2);
        emit finished(id);
    }
    token_.reset();
    startNext();
}

}   // namespace gp::ui
