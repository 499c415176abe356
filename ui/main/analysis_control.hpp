#pragma once
// Run ▸ Analyse and its kin: which dataset and axes an analysis runs on, with the settings of
// the settings panel, and what the window says while and after it runs (progress, the status
// line's summary, the axis tabs of a multi-axis run as each axis finishes, the error).
#include <QObject>
#include <QString>

#include "main/panels.hpp"
#include "main/window_feedback.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

class AnalysisRunner;
class AxisBar;
class BackgroundTasks;
class DatasetModel;
class SelectionModel;
class StatusLine;

class AnalysisControl : public QObject {
    Q_OBJECT
public:
    struct Parts {
        DatasetModel* model;
        const Panels* panels;
        SelectionModel* selection;
        AxisBar* axisBar;
        StatusLine* status;
    };
    AnalysisControl(Parts parts, WindowFeedback feedback, BackgroundTasks* tasks,
                    QObject* parent = nullptr);
    AnalysisRunner* runner() const { return runner_; }

    void runCurrent();   // the axis chosen in the settings panel of the dataset shown
    void runAll();       // every dataset, its axis shown
    void runAllAxes();   // every axis of the dataset shown, in one cancellable run

signals:
    void failed(int id, const QString& message);
    void shownResultChanged();   // the dataset shown has a new result: the views redraw

private:
    void connectRunner();
    void onFinished(int id);
    DatasetPtr shownDataset();   // null (and said so) when none is open

    Parts p_;
    WindowFeedback feedback_;
    BackgroundTasks* tasks_;
    AnalysisRunner* runner_;
};

}   // namespace gp::ui
