#pragma once
// What a finished load becomes: a recording joins the dataset list (and is analysed when the
// window analyses on load), a results file is reopened with its result and its settings put in
// the settings panel, a failure or a cancel is said. Either way the status line tells the user
// and the window's signals report it.
#include <QObject>
#include <QString>

#include "main/load_queue.hpp"
#include "main/panels.hpp"
#include "main/window_feedback.hpp"

namespace gp::ui {

class AnalysisRunner;
class BackgroundTasks;
class FileOpener;
class DatasetModel;
class RecentFiles;
class SelectionModel;
class StatusLine;

class LoadIntake : public QObject {
    Q_OBJECT
public:
    struct Parts {
        DatasetModel* model;
        const Panels* panels;
        SelectionModel* selection;
        StatusLine* status;
        RecentFiles* recent;
        AnalysisRunner* runner;
    };
    LoadIntake(Parts parts, WindowFeedback feedback, bool autoRun, QObject* parent = nullptr);
    // Says what `loads` is doing on the status line and in the progress area, takes what it
    // reads and what `opener` refuses; `tasks` learns when loads start and end.
    void watch(LoadQueue* loads, FileOpener* opener, BackgroundTasks* tasks);
    void take(const LoadRequest& req, LoadOutcome& out);
    void cancelled(const QString& path);

signals:
    // The new dataset is in the model; the window shows it when none is shown (showRequested).
    void datasetLoaded(int id);
    void loadFailed(const QString& path, const QString& message);
    void showRequested(int id);

private:
    void takeSession(const LoadRequest& req, LoadOutcome& out);
    void takeRecording(const LoadRequest& req, LoadOutcome& out);
    void pairFirstTwo();

    Parts p_;
    WindowFeedback feedback_;
    bool autoRun_;
};

}   // namespace gp::ui
