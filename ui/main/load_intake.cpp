#include "main/load_intake.hpp"

#include <QFileInfo>

#include "main/compare_view.hpp"
#include "main/file_opener.hpp"
#include "main/recent_files.hpp"
#include "main/selection_model.hpp"
#include "main/status_line.hpp"
#include "session/analysis_runner.hpp"
#include "session/session_file.hpp"
#include "tasks/background_tasks.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

LoadIntake::LoadIntake(Parts parts, WindowFeedback feedback, bool autoRun, QObject* parent)
    : QObject(parent), p_(parts), feedback_(std::move(feedback)), autoRun_(autoRun) {}

namespace {

QString loadingText(const QString& path, int queued) {
    return queued == 0
               ? LoadIntake::tr("Loading %1…").arg(path)
               : LoadIntake::tr("Loading %1… (%n more queued; Esc cancels all)", nullptr, queued)
                     .arg(path);
}

}   // namespace

void LoadIntake::watch(LoadQueue* loads, FileOpener* opener, BackgroundTasks* tasks) {
    connect(loads, &LoadQueue::started, this, [this, tasks](const QString& path, int queued) {
        tasks->changed();
        feedback_.status(loadingText(path, queued), 0);
        feedback_.progress(tr("loading %1").arg(QFileInfo(path).fileName()), 0);
    });
    connect(loads, &LoadQueue::queuedBehind, this, [this](const QString& path, int queued) {
        feedback_.status(loadingText(path, queued), 0);   // visibly queued behind the one read
    });
    connect(loads, &LoadQueue::progress, this, [this](const QString& name, double f) {
        feedback_.progress(tr("loading %1").arg(name), f);
    });
    connect(loads, &LoadQueue::loaded, this, &LoadIntake::take);
    connect(loads, &LoadQueue::cancelled, this, &LoadIntake::cancelled);
    connect(loads, &LoadQueue::cancelled, tasks, &BackgroundTasks::changed);
    connect(loads, &LoadQueue::drained, tasks, &BackgroundTasks::changed);
    connect(
        opener, &FileOpener::refused, this,
        [this](const QString& path, const QString& message, const QString& status, bool dialog) {
            if (!status.isEmpty()) feedback_.status(status, 15000);
            emit loadFailed(path, message);
            if (dialog) feedback_.error(tr("Open"), message);
        });
    connect(opener, &FileOpener::busy, this,
            [this](const QString& what) { feedback_.status(what, 0); });
}

void LoadIntake::cancelled(const QString& path) {
    feedback_.status(tr("Loading %1 cancelled").arg(path), 8000);
    emit loadFailed(path, tr("cancelled"));
}

void LoadIntake::take(const LoadRequest& req, LoadOutcome& out) {
    if (out.cancelled) {
        cancelled(req.path);
    } else if (!out.error.isEmpty()) {
        feedback_.status(tr("Cannot open %1").arg(req.path), 15000);
        emit loadFailed(req.path, out.error);
        feedback_.error(tr("Cannot open file"), out.error);
    } else if (out.session) {
        takeSession(req, out);
    } else if (out.rec.channels.empty() || out.rec.samples() < 16) {
        const QString msg =
            tr("%1: no usable gyro channel (need at least 16 samples)").arg(req.path);
        emit loadFailed(req.path, msg);
        feedback_.error(tr("Cannot open recording"), msg);
    } else {
        takeRecording(req, out);
    }
}

void LoadIntake::takeSession(const LoadRequest& req, LoadOutcome& out) {
    SettingsPanel* settings = p_.panels->settings;
    auto d = p_.model->add(std::move(out.rec), req.opts, QFileInfo(req.path).absoluteFilePath());
    d->from_session = true;
    d->session_settings = out.session->settingsText;
    d->storeResult(0, out.session->result, out.session->settings);
    d->status = tr("saved results (not recomputed)");
    p_.status->setRun(tr("reopened %1 (not recomputed)").arg(d->name));
    p_.recent->add(d->path);
    if (!out.session->settingsWarning.isEmpty()) {
        feedback_.status(out.session->settingsWarning, 15000);
    } else {
        // The panel takes the file's settings (display units stay the user's), so the
        // reopened result is current and F5 re-runs exactly what the file was made with.
        AnalysisSettings s = out.session->settings;
        s.display = settings->settings().display;
        settings->setSettings(s);
        feedback_.status(
            tr("Reopened %1: %2 levels, analysed with %3 (settings panel set to these)")
                .arg(d->name)
                .arg(d->result->levels.size())
                .arg(d->analysed_with.describe()),
            8000);
    }
    if (p_.selection->dataset() != d->id) emit showRequested(d->id);
    emit datasetLoaded(d->id);
    p_.model->changed(d->id);
    p_.panels->compare->refresh();
    pairFirstTwo();
}

void LoadIntake::takeRecording(const LoadRequest& req, LoadOutcome& out) {
    auto d = p_.model->add(std::move(out.rec), req.opts, QFileInfo(req.path).absoluteFilePath());
    d->unread_accelerometers = out.unreadAccelerometers;
    p_.recent->add(d->path);
    // What the reader said (rate from a comment, accelerometer columns not read) is in the
    // notes under the coefficient table and the dataset's tooltip; the status line names it
    // first.
    const QStringList notes = recordingNotes(d->recording, d->unread_accelerometers);
    const QString loaded = tr("Loaded %1 (%2 samples)").arg(d->name).arg(d->recording.samples());
    if (notes.isEmpty())
        feedback_.status(loaded, 5000);
    else
        feedback_.status(loaded + QStringLiteral(": ") + notes.join(QStringLiteral("; ")), 15000);
    if (!p_.selection->dataset()) emit showRequested(d->id);
    emit datasetLoaded(d->id);
    if (autoRun_) p_.runner->enqueue(d, p_.panels->settings->settings());
    p_.model->changed(d->id);
    pairFirstTwo();
}

void LoadIntake::pairFirstTwo() {
    const auto& all = p_.model->all();
    if (all.size() == 2) p_.panels->compare->setPair(all[0]->id, all[1]->id);
}

}   // namespace gp::ui
