#pragma once
// The axis tabs above the fingerprint of a multi-axis recording (hidden for one axis): one tab
// per channel, greyed until that axis is analysed, and the "Analyse all axes" button.
#include <QWidget>

#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QPushButton;
class QTabBar;
QT_END_NAMESPACE

namespace gp::ui {

class AxisBar : public QWidget {
    Q_OBJECT
public:
    explicit AxisBar(QWidget* parent = nullptr);
    // The fingerprint tab's page: `bar` above `view`, both reparented to the page.
    static QWidget* pageWithAxisTabs(AxisBar* bar, QWidget* view);
    void showDataset(const DatasetPtr& d);   // its channels, their state and the axis shown
    QTabBar* tabs() const { return tabs_; }

signals:
    void axisSelected(int axis);   // by the user, not by showDataset
    void analyseAllRequested();

private:
    QTabBar* tabs_;
    QPushButton* allAxes_;
    bool updating_ = false;
};

}   // namespace gp::ui
