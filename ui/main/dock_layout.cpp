#include "main/dock_layout.hpp"

#include <QDockWidget>
#include <QHeaderView>
#include <QMainWindow>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "session/dataset.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

DockLayout::DockLayout(QMainWindow* window, DatasetModel* model, Panels& panels) : window_(window) {
    auto makeDock = [window](const QString& title, const QString& name, QWidget* w) {
        auto* d = new QDockWidget(title, window);
        d->setObjectName(name);
        d->setWidget(w);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                       QDockWidget::DockWidgetClosable);
        return d;
    };
    panels.datasetView = new QTableView(window);
    panels.datasetView->setObjectName(QStringLiteral("datasetList"));
    panels.datasetView->setModel(model);
    panels.datasetView->setSelectionBehavior(QAbstractItemView::SelectRows);
    panels.datasetView->setSelectionMode(QAbstractItemView::SingleSelection);
    panels.datasetView->verticalHeader()->hide();
    panels.datasetView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    panels.datasetView->horizontalHeader()->setStretchLastSection(true);
    panels.datasetView->setAlternatingRowColors(true);
    panels.datasetView->setWordWrap(false);
    datasets_ =
        makeDock(QObject::tr("Datasets"), QStringLiteral("datasetsDock"), panels.datasetView);

    panels.settings = new SettingsPanel(window);
    settings_ = makeDock(QObject::tr("Analysis"), QStringLiteral("settingsDock"), panels.settings);
    panels.adev = new AdevChart(window);
    panels.adev->setObjectName(QStringLiteral("adevChart"));
    adev_ = makeDock(QObject::tr("Allan deviation"), QStringLiteral("adevDock"), panels.adev);
    panels.coeffs = new CoefficientCharts(window);
    panels.coeffs->setObjectName(QStringLiteral("coefficientCharts"));
    coeffs_ = makeDock(QObject::tr("Coefficients per level"), QStringLiteral("coefficientsDock"),
                       panels.coeffs);
    panels.share = new NoiseShareChart(window);
    panels.share->setObjectName(QStringLiteral("noiseShareChart"));
    share_ = makeDock(QObject::tr("Noise share"), QStringLiteral("noiseShareDock"), panels.share);
    panels.imf = new ImfViewer(window);
    panels.imf->setObjectName(QStringLiteral("imfViewer"));
    imf_ = makeDock(QObject::tr("IMF viewer"), QStringLiteral("imfDock"), panels.imf);
    // The table with, under it, what level 0's numbers rest on (curve minimum, LSB, tones, warnings).
    panels.tablePanel = new QWidget(window);
    panels.tablePanel->setObjectName(QStringLiteral("coefficientPanel"));
    auto* tableLayout = new QVBoxLayout(panels.tablePanel);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    tableLayout->setSpacing(2);
    panels.table = new CoefficientTable(panels.tablePanel);
    panels.notes = new CoefficientNotes(panels.tablePanel);
    tableLayout->addWidget(panels.table, 1);
    tableLayout->addWidget(panels.notes, 0);
    table_ =
        makeDock(QObject::tr("Coefficient table"), QStringLiteral("tableDock"), panels.tablePanel);
}

QList<QDockWidget*> DockLayout::docks() const {
    return {datasets_, settings_, adev_, coeffs_, share_, imf_, table_};
}

QDockWidget* DockLayout::dockFor(const QString& name) const {
    return name == QLatin1String("adev")           ? adev_
           : name == QLatin1String("coefficients") ? coeffs_
           : name == QLatin1String("share")        ? share_
           : name == QLatin1String("imfs")         ? imf_
           : name == QLatin1String("table")        ? table_
                                                   : nullptr;
}

void DockLayout::defaultLayout() {
    for (auto* d : docks()) {
        window_->removeDockWidget(d);
        d->setFloating(false);
    }
    window_->setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
    window_->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    window_->setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    window_->setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    window_->addDockWidget(Qt::LeftDockWidgetArea, datasets_);
    window_->addDockWidget(Qt::LeftDockWidgetArea, settings_);
    window_->splitDockWidget(datasets_, settings_, Qt::Vertical);
    window_->addDockWidget(Qt::RightDockWidgetArea, adev_);
    window_->addDockWidget(Qt::RightDockWidgetArea, coeffs_);
    window_->splitDockWidget(adev_, coeffs_, Qt::Vertical);
    window_->tabifyDockWidget(coeffs_, share_);
    coeffs_->raise();
    window_->addDockWidget(Qt::BottomDockWidgetArea, imf_);
    window_->addDockWidget(Qt::BottomDockWidgetArea, table_);
    window_->splitDockWidget(imf_, table_, Qt::Horizontal);
    for (auto* d : docks()) d->show();
    const int w = std::max(window_->width(), 1200), h = std::max(window_->height(), 800);
    window_->resizeDocks({datasets_, adev_}, {int(w * 0.2), int(w * 0.36)}, Qt::Horizontal);
    window_->resizeDocks({datasets_, settings_}, {int(h * 0.22), int(h * 0.7)}, Qt::Vertical);
    window_->resizeDocks({adev_, coeffs_}, {int(h * 0.36), int(h * 0.34)}, Qt::Vertical);
    window_->resizeDocks({imf_}, {int(h * 0.27)}, Qt::Vertical);
    window_->resizeDocks({imf_, table_}, {int(w * 0.4), int(w * 0.4)}, Qt::Horizontal);
}

void DockLayout::setCompareShown(bool on) {
    // The comparison has its own ADEV chart and table: give it the room of the side panels.
    static const char* kHidden = "hiddenForCompare";
    for (auto* d : {adev_, coeffs_, share_, imf_, table_}) {
        if (on) {
            if (!d->isHidden()) {
                d->setProperty(kHidden, true);
                d->hide();
            }
        } else if (d->property(kHidden).toBool()) {
            d->setProperty(kHidden, false);
            d->show();
        }
    }
    if (!on) coeffs_->raise();
}

}   // namespace gp::ui
