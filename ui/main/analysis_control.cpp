#include "main/analysis_control.hpp"

#include "main/axis_bar.hpp"
#include "main/compare_view.hpp"
#include "main/selection_model.hpp"
#include "main/status_line.hpp"
#include "session/analysis_runner.hpp"
#include "tasks/background_tasks.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

AnalysisControl::AnalysisControl(Parts parts, WindowFeedback feedback, BackgroundTasks* tasks,
                                 QObject* parent)
    : QObject(parent),
      p_(parts),
      feedback_(std::move(feedback)),
      tasks_(tasks),
      runner_(new AnalysisRunner(this)) {
    tasks_->add(runner_);
    connectRunner();
}

void AnalysisControl::connectRunner() {
    connect(runner_, &AnalysisRunner::started, this, [this](int id, const QString& label) {
        tasks_->changed();
        feedback_.progress(tr("%1: starting").arg(label), 0);
        p_.model->changed(id);
    });
    connect(
        runner_, &AnalysisRunner::progress, this, [this](int id, const QString& stage, double f) {
            auto d = p_.model->byId(id);
            feedback_.progress(QStringLiteral("%1: %2").arg(d ? d->label() : QString(), stage), f);
        });
    connect(runner_, &AnalysisRunner::finished, this, &AnalysisControl::onFinished);
    connect(runner_, &AnalysisRunner::axisFinished, this, [this](int id, int axis) {
        p_.model->changed(id);
        if (id != p_.selection->dataset()) return;
        auto d = p_.model->byId(id);
        p_.axisBar->showDataset(d);
        if (d && d->axis == axis) emit shownResultChanged();
    });
    connect(runner_, &AnalysisRunner::failed, this, [this](int id, const QString& msg) {
        p_.model->changed(id);
        auto d = p_.model->byId(id);
        const QString what = tr("Analysis of %1 failed: %2").arg(d ? d->label() : QString(), msg);
        feedback_.status(what, 15000);
        emit failed(id, msg);
        if (feedback_.dialogs()) feedback_.error(tr("Analysis failed"), what);
    });
    connect(runner_, &AnalysisRunner::cancelled, this, [this](int id) {
        // Nothing to redraw: the views still show the previous result (axes finished before
        // the cancel were shown as they came, axisFinished).
        p_.model->changed(id);
        feedback_.status(tr("Analysis cancelled"), 8000);
    });
    connect(runner_, &AnalysisRunner::idle, tasks_, &BackgroundTasks::changed);
}

DatasetPtr AnalysisControl::shownDataset() {
    auto d = p_.model->byId(p_.selection->dataset());
    if (!d) feedback_.status(tr("Open a recording first (Ctrl+O)"), 5000);
    return d;
}

void AnalysisControl::runAllAxes() {
    auto d = shownDataset();
    if (!d) return;
    std::vector<int> axes;
    for (int i = 0; i < int(d->recording.channels.size()); ++i) axes.push_back(i);
    runner_->enqueueAxes(d, p_.panels->settings->settings(), axes);
    p_.model->changed(d->id);
}

void AnalysisControl::runCurrent() {
    auto d = shownDataset();
    if (!d) return;
    d->axis = p_.panels->settings->axis();
    p_.selection->setAxis(d->axis);
    runner_->enqueue(d, p_.panels->settings->settings());
    p_.model->changed(d->id);
}

void AnalysisControl::runAll() {
    for (const auto& d : p_.model->all()) runner_->enqueue(d, p_.panels->settings->settings());
}

void AnalysisControl::onFinished(int id) {
    p_.model->changed(id);
    auto d = p_.model->byId(id);
    if (d && d->result) {
        if (d->analysedAxes() > 1 && d->status.contains(QStringLiteral("axes")))
            p_.status->setRun(
                tr("last run: %1 — %2").arg(QString::fromStdString(d->recording.label), d->status));
        else
            p_.status->setRun(
                tr("last run: %1 in %2 s").arg(d->label()).arg(d->result->elapsed_s, 0, 'f', 2));
        feedback_.status(tr("%1 analysed: %2 levels, recommended denoising level %3")
                             .arg(d->label())
                             .arg(d->result->levels.size())
                             .arg(d->result->recommended_level),
                         8000);
    }
    if (id == p_.selection->dataset()) {
        p_.axisBar->showDataset(d);
        emit shownResultChanged();
    }
    p_.panels->compare->refresh();
}

}   // namespace gp::ui
