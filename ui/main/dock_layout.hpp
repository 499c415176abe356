#pragma once
// The side panels of the main window in their docks: datasets and analysis settings on the
// left, the ADEV chart over the coefficient charts and the noise share on the right, the IMF
// viewer and the coefficient table at the bottom. Builds the panels, lays the docks out
// (View ▸ Reset layout) and makes room for the compare tab.
#include <QList>
#include <QString>

#include "main/panels.hpp"

QT_BEGIN_NAMESPACE
class QDockWidget;
class QMainWindow;
QT_END_NAMESPACE

namespace gp::ui {

class DatasetModel;

class DockLayout {
public:
    // Creates the side panels (the dataset list shows `model`) and their docks in `window`;
    // `panels` gets them.
    DockLayout(QMainWindow* window, DatasetModel* model, Panels& panels);

    void defaultLayout();
    // The compare tab has its own ADEV chart and table: the chart docks are hidden while it
    // is shown, and those that were open come back after.
    void setCompareShown(bool on);
    // The dock of a side panel named as for --view (adev, coefficients, share, imfs, table).
    QDockWidget* dockFor(const QString& panel) const;
    QList<QDockWidget*> docks() const;   // in View menu order

private:
    QMainWindow* window_;
    QDockWidget *datasets_, *settings_, *adev_, *coeffs_, *share_, *imf_, *table_;
};

}   // namespace gp::ui
