#pragma once
// Renders the window's panels off the screen: the whole window with its GL views (which
// QWidget::grab cannot capture), one panel at a given size (gyroprint --view NAME --screenshot),
// report pages, and anything else in the light print style while the screen is dark.
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

#include "main/panels.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace gp::ui {

class SelectionModel;

class PanelRenderer {
public:
    PanelRenderer(QWidget* window, const Panels& panels, DatasetModel* model,
                  SelectionModel* selection);

    QImage renderWindow();
    // fingerprint, adev, coefficients, share, imfs, table, difference, report, report2.
    static QStringList panelNames();
    // One panel alone at `size` pixels; a null image and *error when there is nothing to show.
    QImage renderPanel(const QString& name, QSize size, QString* error);

    // Runs `render` with the charts rebuilt in the light print style (when the screen is dark),
    // and rebuilds them for the screen afterwards.
    void printStyled(const std::function<void()>& render);
    QImage composeReport(QSize size);   // the one-page report, print style
    QImage reportPreview(int page, int width,
                         bool comparison = false);   // a PDF report page, print style
    // Unstyled: a PDF report page as the panels are now (null image when there is no report).
    QImage reportPage(int page, int width, bool comparison);

private:
    DatasetPtr current() const;
    void rebuildCharts();   // the charts only, in the style now in force
    QWidget* window_;
    Panels panels_;
    DatasetModel* model_;
    SelectionModel* selection_;
};

}   // namespace gp::ui
