#pragma once
// What the window shows: the current dataset, the axis shown of it and the selected level.
// Views connect to it instead of being told one by one: a view's "level picked" signal sets
// the level, and levelChanged reaches every view that shows levels.
#include <QObject>

namespace gp::ui {

struct Panels;

class SelectionModel : public QObject {
    Q_OBJECT
public:
    explicit SelectionModel(QObject* parent = nullptr);

    int dataset() const { return dataset_; }   // dataset id, 0 = none
    int axis() const { return axis_; }         // channel index of the dataset shown
    int level() const { return level_; }       // -1 = no level selected

    // Each emits its signal when the value changes, and only then.
    void setDataset(int id);
    void setAxis(int axis);
    // Ignored while levelChanged is being delivered: a view that reports its own pick again
    // while it is updated from code (a combo box, a table row) must not start a second round.
    void setLevel(int level);
    // The views were given new data: levelChanged is emitted again (also for an unchanged level)
    // so that each view highlights the level in the new data. levelCount >= 0: a level the new
    // data does not have becomes -1 first.
    void reannounceLevel(int levelCount = -1);

    // Every panel of the window that shows levels, linked both ways (connectView).
    void connectPanels(const Panels& panels);
    // Links a view both ways: its pick signal sets the level, levelChanged calls its setter.
    template <class View, class Picked, class Setter>
    void connectView(View* view, Picked picked, Setter set) {
        connect(view, picked, this, &SelectionModel::setLevel);
        connect(this, &SelectionModel::levelChanged, view, set);
    }

signals:
    void datasetChanged(int id);
    void axisChanged(int axis);
    void levelChanged(int level);

private:
    void announce();
    int dataset_ = 0;
    int axis_ = 0;
    int level_ = -1;
    bool announcing_ = false;
};

}   // namespace gp::ui
