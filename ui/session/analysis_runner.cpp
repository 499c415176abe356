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

AnalysisRunner::AnalysisRunner(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<AnalysisOutcome>::finished, this, &AnalysisRunner::onFinished);
}

AnalysisRunner::~AnalysisRunner() {
    queue_.clear();
    if (token_) token_->cancel();
    watcher_.waitForFinished();
}

int AnalysisRunner::runningId() const { return running_ ? running_->ds->id : 0; }

void AnalysisRunner::enqueue(const DatasetPtr& ds, const AnalysisSettings& settings) {
    if (ds) enqueueAxes(ds, settings, {ds->axis});
}

void AnalysisRunner::enqueueAxes(const DatasetPtr& ds, const AnalysisSettings& settings, std::vector<int> axes) {
    if (!ds || axes.empty()) return;
    // Replace a queued job of the same dataset with the newer settings.
    for (auto it = queue_.begin(); it != queue_.end();) {
        if (it->ds->id == ds->id) it = queue_.erase(it); else ++it;
    }
    queue_.push_back(Job{ds, settings, std::move(axes)});
    ds->status = tr("queued");
    if (!running_) startNext();
}

void AnalysisRunner::cancelAll() {
    for (auto& j : queue_) j.ds->status = j.ds->result ? tr("done") : tr("not analysed");
    queue_.clear();
    if (token_) token_->cancel();
    if (!running_) emit idle();
}

void AnalysisRunner::waitForFinished() { watcher_.waitForFinished(); }

void AnalysisRunner::startNext() {
    if (queue_.empty()) {
        emit idle();
        return;
    }
    running_ = std::make_unique<Job>(std::move(queue_.front()));
    queue_.pop_front();
    token_ = std::make_shared<CancelToken>();
    mailbox_ = std::make_shared<Mailbox>();
    running_->ds->status = tr("running");
    const int id = running_->ds->id;
    emit started(id, running_->ds->label());

    DatasetPtr ds = running_->ds;
    const std::vector<int> axes = running_->axes;
    const EmdavSettings es = running_->settings.toEmdav();
    auto token = token_;
    auto mailbox = mailbox_;
    QPointer<AnalysisRunner> self(this);
    clock_.start();

    QFuture<AnalysisOutcome> future = QtConcurrent::run(
        [ds, axes, es, token, mailbox, self, id](QPromise<AnalysisOutcome>& promise) {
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
                        const QString name = ax >= 0 && ax < int(ds->recording.channels.size())
                                                 ? QString::fromStdString(ds->recording.channels[ax].name) : QString::number(ax);
                        st = QStringLiteral("axis %1 (%2/%3): %4").arg(name).arg(current + 1).arg(axes.size()).arg(st);
                    }
                    mailbox->stage = st;
                    mailbox->fraction = (double(current) + fraction) / double(axes.size());
                }
                if (promise.isCanceled()) token->cancel();
                if (!mailbox->pending.exchange(true) && self) {
                    QMetaObject::invokeMethod(self.data(), [self, mailbox, id] {
                        QString st;
                        double fr;
                        {
                            std::lock_guard lock(mailbox->mutex);
                            st = mailbox->stage;
                            fr = mailbox->fraction;
                        }
                        mailbox->pending = false;
                        if (self) emit self->progress(id, st, fr);
                    }, Qt::QueuedConnection);
                }
            };
            try {
                for (current = 0; current < axes.size(); ++current) {
                    const int axis = axes[current];
                    if (axis < 0 || axis >= int(ds->recording.channels.size()))
                        throw InputError(ds->path.toStdString(), "no such axis");
                    const auto& ch = ds->recording.channels[axis];
                    auto r = run_emdav(ch.samples, ds->recording.sample_rate_hz, ch.unit, es, &progress);
                    if (token->cancelled()) throw Cancelled();
                    out.results.push_back(std::make_shared<const EmdavResult>(std::move(r)));
                }
                out.result = out.results.empty() ? nullptr : out.results.front();
            } catch (const Cancelled&) {
                out.cancelled = true;
            } catch (const std::exception& e) {
                out.error = QString::fromUtf8(e.what());
            } catch (...) {
                out.error = QStringLiteral("unknown error");
            }
            promise.addResult(std::move(out));
        });
    watcher_.setFuture(future);
}

void AnalysisRunner::onFinished() {
    if (!running_) return;
    Job job = std::move(*running_);
    running_.reset();
    AnalysisOutcome out;
    if (watcher_.future().resultCount() > 0) out = watcher_.future().result();
    else out.error = tr("the analysis ended without a result");
    const double seconds = clock_.elapsed() / 1000.0;
    const int id = job.ds->id;
    // Axes finished before a cancel or an error are kept.
    for (std::size_t i = 0; i < out.results.size() && i < job.axes.size(); ++i)
        job.ds->storeResult(job.axes[i], out.results[i], job.settings);
    const bool some = !out.results.empty();
    if (out.cancelled) {
        job.ds->status = job.ds->result ? tr("done (last run cancelled)") : tr("cancelled");
        if (some && job.axes.size() > 1)
            job.ds->status = tr("%1 of %2 axes done (cancelled)").arg(out.results.size()).arg(job.axes.size());
        emit cancelled(id);
    } else if (!out.error.isEmpty()) {
        job.ds->status = tr("error: %1").arg(out.error);
        emit failed(id, out.error);
    } else {
        job.ds->status = job.axes.size() > 1 ? tr("%1 axes done in %2 s").arg(job.axes.size()).arg(seconds, 0, 'f', 2)
                                             : tr("done in %1 s").arg(seconds, 0, 'f', 2);
        emit finished(id);
    }
    token_.reset();
    startNext();
}

} // namespace gp::ui
