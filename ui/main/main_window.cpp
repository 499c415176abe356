#include "main/main_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QGraphicsView>
#include <QItemSelectionModel>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <iostream>

#include "app/app_identity.hpp"
#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/export_controller.hpp"
#include "export/export_runner.hpp"
#include "main/analysis_control.hpp"
#include "main/axis_bar.hpp"
#include "main/compare_view.hpp"
#include "main/dock_layout.hpp"
#include "main/file_opener.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/load_intake.hpp"
#include "main/main_actions.hpp"
#include "main/panel_renderer.hpp"
#include "main/recent_files.hpp"
#include "main/selection_model.hpp"
#include "main/status_line.hpp"
#include "session/analysis_runner.hpp"
#include "session/display_units.hpp"
#include "session/session_file.hpp"
#include "session/surface_grid.hpp"
#include "tasks/background_tasks.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

MainWindow::MainWindow(Options options, QWidget* parent) : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("gyroprintMainWindow"));
    setWindowTitle(QStringLiteral("Gyroprint"));
    setWindowIcon(applicationIcon());
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);
    model_ = new DatasetModel(this);
    selection_ = new SelectionModel(this);
    tasks_ = new BackgroundTasks(this);
    loads_ = new LoadQueue(this);
    tasks_->add(loads_);
    opener_ = new FileOpener(this, loads_, options_.persist);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("centralTabs"));
    tabs_->setDocumentMode(true);
    panels_.fingerprint = new FingerprintPane(tabs_);
    panels_.fingerprint->setObjectName(QStringLiteral("mainFingerprint"));
    panels_.compare = new CompareView(model_, tabs_);
    axisBar_ = new AxisBar(tabs_);
    tabs_->addTab(AxisBar::pageWithAxisTabs(axisBar_, panels_.fingerprint), tr("Fingerprint"));
    tabs_->addTab(panels_.compare, tr("Compare two gyros"));
    setCentralWidget(tabs_);

    docks_ = new DockLayout(this, model_, panels_);
    actions_ = new MainActions(this, docks_->docks());
    recent_ = new RecentFiles(actions_->recentMenu, options_.persist, this);
    renderer_ = new PanelRenderer(this, panels_, model_, selection_);
    status_ = new StatusLine(statusBar());
    analysis_ = new AnalysisControl({model_, &panels_, selection_, axisBar_, status_}, feedback(),
                                    tasks_, this);
    intake_ = new LoadIntake({model_, &panels_, selection_, status_, recent_, runner()}, feedback(),
                             options_.autoRun, this);
    exports_ = new ExportController(
        this,
        [this] {
            return ExportContext{panels_,   model_, selection_,
                                 renderer_, font(), [this](const QString& p) { recent_->add(p); }};
        },
        feedback(), tasks_, options_.persist);

    AnalysisSettings s;
    if (options_.persist || options_.readSettings) {
        QSettings qs;
        s.load(qs);
    }
    panels_.settings->setSettings(s);
    panels_.compare->setDisplayUnits(s.display);

    connectTasks();
    connectViews();
    connectActions();

    docks_->defaultLayout();
    if (options_.persist) {
        QSettings qs;
        restoreGeometry(qs.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(qs.value(QStringLiteral("window/state")).toByteArray());
    }
    recent_->refresh();
    updateStatus();
    // Drops land on the window wherever they happen: the chart views (QGraphicsView accepts
    // drops and then ignores every drag move its scene does not want, which refuses the drop)
    // leave them to the window.
    for (auto* v : findChildren<QGraphicsView*>()) {
        v->setAcceptDrops(false);
        v->viewport()->setAcceptDrops(false);
    }
}

MainWindow::~MainWindow() {
    // Nothing reaches the window while it goes: cancel everything, wait for every worker.
    tasks_->disconnect();
    for (QObject* task : {static_cast<QObject*>(loads_), static_cast<QObject*>(runner()),
                          static_cast<QObject*>(exports_->runner())})
        task->disconnect();
    tasks_->cancelAll();
    tasks_->waitForWorkers();
    delete exports_;
    delete renderer_;
    delete docks_;
}

WindowFeedback MainWindow::feedback() {
    return {[this](const QString& text, int ms) { status_->showMessage(text, ms); },
            [this](const QString& title, const QString& message) { showError(title, message); },
            [this](const QString& stage, double f) { panels_.settings->setProgress(stage, f); },
            [this] { return !suppressDialogs_; }};
}

void MainWindow::connectTasks() {
    connect(tasks_, &BackgroundTasks::busyChanged, panels_.settings, &SettingsPanel::setBusy);
    connect(tasks_, &BackgroundTasks::idle, this, &MainWindow::idle);
    intake_->watch(loads_, opener_, tasks_);
    connect(intake_, &LoadIntake::showRequested, this, &MainWindow::setCurrentDataset);
    connect(intake_, &LoadIntake::datasetLoaded, this, &MainWindow::datasetLoaded);
    connect(intake_, &LoadIntake::loadFailed, this, &MainWindow::loadFailed);
    connect(analysis_, &AnalysisControl::failed, this, &MainWindow::analysisFailed);
    connect(analysis_, &AnalysisControl::shownResultChanged, this, &MainWindow::refreshViews);
    connect(exports_, &ExportController::finished, this, &MainWindow::exportFinished);
}

void MainWindow::connectViews() {
    // Level selection: a pick in any view sets the selection, which every view follows.
    selection_->connectPanels(panels_);
    const Panels& p = panels_;
    connect(selection_, &SelectionModel::levelChanged, this, &MainWindow::onLevelChanged);

    connect(p.datasetView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& i) {
                auto d = model_->at(i.row());
                if (d && d->id != selection_->dataset()) setCurrentDataset(d->id);
            });
    SettingsPanel* settings = p.settings;
    connect(settings, &SettingsPanel::runRequested, this, &MainWindow::runCurrent);
    connect(settings, &SettingsPanel::cancelRequested, this, &MainWindow::cancelRun);
    connect(p.adev, &AdevChart::tauLimitDragged, settings, &SettingsPanel::setTauLimit);
    connect(settings, &SettingsPanel::settingsChanged, this, [this, settings] {
        const AnalysisSettings s = settings->settings();
        panels_.adev->setTauLimits(s.emdav.tau_min_s, s.emdav.tau_max_s);
        saveSettings();
        auto d = currentDataset();
        if (d && d->result && !(d->analysed_with == s))
            showStatus(tr("Settings changed — press F5 to run the analysis again"), 8000);
    });
    connect(settings, &SettingsPanel::displayUnitsChanged, this, &MainWindow::setDisplayUnits);
    connect(settings, &SettingsPanel::axisChanged, this, &MainWindow::setAxis);
    connect(axisBar_, &AxisBar::axisSelected, this, &MainWindow::setAxis);
    connect(axisBar_, &AxisBar::analyseAllRequested, this, &MainWindow::runAllAxes);
    connect(recent_, &RecentFiles::openRequested, this,
            [this](const QString& path) { openFiles({path}, false); });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) { showCompare(i == 1); });
}

void MainWindow::connectActions() {
    const MainActions& a = *actions_;
    connect(a.open, &QAction::triggered, opener_, &FileOpener::openDialog);
    connect(a.openDemo, &QAction::triggered, this, [this] {
        if (!openDemo()) showError(tr("Demo"), tr("The demo recordings were not found."));
    });
    connect(a.openBagFolder, &QAction::triggered, opener_, &FileOpener::openBagFolderDialog);
    connect(a.save, &QAction::triggered, exports_, &ExportController::saveDialog);
    connect(a.closeDataset, &QAction::triggered, this, &MainWindow::closeCurrent);
    connect(a.quit, &QAction::triggered, this, &QWidget::close);
    connect(a.run, &QAction::triggered, this, &MainWindow::runCurrent);
    connect(a.runAll, &QAction::triggered, this, &MainWindow::runAll);
    connect(a.runAllAxes, &QAction::triggered, this, &MainWindow::runAllAxes);
    connect(a.cancel, &QAction::triggered, this, &MainWindow::cancelRun);
    connect(a.nextLevel, &QAction::triggered, this, [this] { stepLevel(+1); });
    connect(a.previousLevel, &QAction::triggered, this, [this] { stepLevel(-1); });
    connect(a.recommendedLevel, &QAction::triggered, this, [this] {
        if (auto d = currentDataset(); d && d->result) selectLevel(d->result->recommended_level);
    });
    for (const auto& [action, kind] : a.exports)
        connect(action, &QAction::triggered, this,
                [this, kind = kind] { exports_->exportDialog(kind); });
    connect(a.showFingerprint, &QAction::triggered, this, [this] { showCompare(false); });
    connect(a.showCompare, &QAction::triggered, this, [this] { showCompare(true); });
    connect(a.resetCamera, &QAction::triggered, panels_.fingerprint, &FingerprintPane::resetCamera);
    connect(a.resetLayout, &QAction::triggered, this, [this] {
        showCompare(false);
        docks_->defaultLayout();
    });
}

void MainWindow::closeCurrent() {
    const int id = selection_->dataset();
    int row = model_->rowOf(id);
    if (row < 0 || runner()->runningId() == id) return;
    model_->remove(row);
    selection_->setDataset(0);
    if (auto d = model_->at(std::max(0, row - 1)))
        setCurrentDataset(d->id);
    else
        refreshViews();
}

void MainWindow::showError(const QString& title, const QString& message) {
    if (suppressDialogs_) {
        std::cerr << message.toStdString() << '\n';
        return;
    }
    // Messages quote the file (names, header cells): shown as plain text, never as HTML.
    QMessageBox box(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
    box.setTextFormat(Qt::PlainText);
    box.exec();
}

void MainWindow::saveSettings() const {
    if (!options_.persist) return;
    QSettings qs;
    panels_.settings->settings().save(qs);
}

QString MainWindow::aboutText() { return MainActions::aboutText(); }

// ---------------------------------------------------------------- loading

void MainWindow::openFiles(const QStringList& paths, bool interactive) {
    opener_->openFiles(paths, interactive);
}

void MainWindow::openFile(const QString& path, const ReadOptions& opts) {
    loads_->enqueue({path, opts, LoadRequest::Kind::Recording, {}});
}

void MainWindow::openBag(const QString& path, const QString& topic, const ReadOptions& opts) {
    loads_->enqueue({path, opts, LoadRequest::Kind::Bag, topic});
}

void MainWindow::openSession(const QString& path) {
    loads_->enqueue({path, ReadOptions{}, LoadRequest::Kind::Session, {}});
}

bool MainWindow::openDemo() { return opener_->openDemo(); }

bool MainWindow::busy() const { return tasks_->busy(); }

int MainWindow::backgroundWorkers() const { return tasks_->backgroundWorkers(); }

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (FileOpener::acceptsDrag(e->mimeData())) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) { opener_->drop(e); }

void MainWindow::setSuppressDialogs(bool on) {
    suppressDialogs_ = on;
    opener_->setSuppressDialogs(on);
}

// ---------------------------------------------------------------- analysis

AnalysisRunner* MainWindow::runner() const { return analysis_->runner(); }

AnalysisSettings MainWindow::analysisSettings() const { return panels_.settings->settings(); }

DatasetPtr MainWindow::currentDataset() const { return model_->byId(selection_->dataset()); }

int MainWindow::selectedLevel() const { return selection_->level(); }

void MainWindow::setCurrentDataset(int id) {
    selection_->setDataset(id);
    const int row = model_->rowOf(id);
    if (row >= 0 && panels_.datasetView->currentIndex().row() != row)
        panels_.datasetView->selectRow(row);
    if (auto d = currentDataset()) selection_->setAxis(d->axis);
    panels_.settings->setDataset(currentDataset());
    axisBar_->showDataset(currentDataset());
    refreshViews();
    updateStatus();
}

void MainWindow::setAxis(int axis) {
    auto d = currentDataset();
    if (!d || axis < 0 || axis >= int(d->recording.channels.size())) return;
    if (axis != d->axis || (d->axisAnalysed(axis) && d->result != d->axis_results[axis])) {
        d->showAxis(axis);
        selection_->setAxis(axis);
        panels_.settings->setAxis(axis);
        model_->changed(d->id);
        axisBar_->showDataset(currentDataset());
        refreshViews();
        panels_.compare->refresh();
    }
    if (!d->axisAnalysed(axis))
        showStatus(tr("Axis %1 is not analysed yet — press F5 (this axis) or Ctrl+F5 (all axes)")
                       .arg(QString::fromStdString(d->recording.channels[axis].name)),
                   8000);
}

void MainWindow::runAllAxes() { analysis_->runAllAxes(); }
void MainWindow::runCurrent() { analysis_->runCurrent(); }
void MainWindow::runAll() { analysis_->runAll(); }

void MainWindow::cancelRun() {
    // Cancel stops everything in flight: the file being read, the files queued after it, the
    // analyses and the export. The window is idle when this returns, with the previous results
    // as they were; the workers stop in the background and what they return late is discarded.
    if (tasks_->cancelAll()) panels_.settings->setProgress(tr("cancelled"), -1);
}

void MainWindow::setDisplayUnits() {
    saveSettings();
    panels_.compare->setDisplayUnits(panels_.settings->settings().display);
    refreshViews();
}

void MainWindow::refreshViews() {
    auto d = currentDataset();
    const AnalysisSettings s = panels_.settings->settings();
    const DisplayUnits u = s.display;
    DatasetPtr r = d && d->result ? d : nullptr;
    if (r)
        panels_.fingerprint->setSurface(surfaceFromResult(*r->result, u),
                                        tr("%1 — EMDAV fingerprint").arg(r->label()));
    else
        panels_.fingerprint->clear();
    panels_.adev->setTauLimits(s.emdav.tau_min_s, s.emdav.tau_max_s);
    panels_.adev->setDataset(r, u);
    panels_.coeffs->setDataset(r, u);
    panels_.imf->setDataset(r, u);
    panels_.share->setDataset(r);
    panels_.table->setDataset(r);
    panels_.notes->setDataset(d, u);   // the file's notes show before the analysis too
    selection_->reannounceLevel(r ? int(r->result->levels.size()) : -1);
    setWindowTitle(d ? QStringLiteral("Gyroprint — %1").arg(d->name) : QStringLiteral("Gyroprint"));
}

void MainWindow::selectLevel(int level) { selection_->setLevel(level); }

void MainWindow::onLevelChanged(int level) {
    auto d = currentDataset();
    if (level >= 0 && d && d->result && level < int(d->result->levels.size())) {
        const auto& lv = d->result->levels[level];
        const QString ridge = lv.ridge_tau_s
                                  ? tr(", ridge at τ = %1 s").arg(formatValue(*lv.ridge_tau_s, 3))
                                  : QString();
        showStatus(tr("Level %1: mean frequency %2 Hz%3")
                       .arg(level)
                       .arg(formatValue(lv.mean_freq_hz, 3))
                       .arg(ridge),
                   6000);
    }
    emit levelChanged(level);
}

void MainWindow::stepLevel(int delta) {
    auto d = currentDataset();
    if (!d || !d->result) return;
    const int n = int(d->result->levels.size());
    const int level = selection_->level();
    selectLevel(std::clamp(level < 0 ? 0 : level + delta, 0, n - 1));
}

void MainWindow::updateStatus() {
    auto d = currentDataset();
    // The file name, not the machine's path (that is in the dataset list's tooltip).
    status_->setFileFacts(
        d ? QStringLiteral("%1 — %2 Hz, %3 samples")
                .arg(QFileInfo(d->path).fileName())
                .arg(d->recording.sample_rate_hz)
                .arg(d->recording.samples())
          : tr("no recording open (Ctrl+O, drag a file here, or File ▸ Open demo)"));
}

void MainWindow::showStatus(const QString& text, int timeoutMs) {
    status_->showMessage(text, timeoutMs);
}

QString MainWindow::statusMessage() const { return status_->message(); }

void MainWindow::showCompare(bool on) {
    if (tabs_->currentIndex() != (on ? 1 : 0)) {
        tabs_->setCurrentIndex(on ? 1 : 0);   // re-enters through currentChanged
        return;
    }
    docks_->setCompareShown(on);
}

bool MainWindow::compareShown() const { return tabs_->currentIndex() == 1; }

void MainWindow::compare(int idA, int idB) {
    panels_.compare->setPair(idA, idB);
    showCompare(true);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (options_.persist) {
        showCompare(false);
        QSettings qs;
        qs.setValue(QStringLiteral("window/geometry"), saveGeometry());
        qs.setValue(QStringLiteral("window/state"), saveState());
        panels_.settings->settings().save(qs);
    }
    tasks_->cancelAll();
    QMainWindow::closeEvent(e);
}

void MainWindow::changeEvent(QEvent* e) {
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::ThemeChange) {
        QMetaObject::invokeMethod(
            this,
            [this] {
                refreshViews();
                panels_.compare->refresh();
            },
            Qt::QueuedConnection);
    }
    QMainWindow::changeEvent(e);
}

// ---------------------------------------------------------------- rendering and exports
// Each export is an ExportJob built from export_registry.hpp's table (ExportController): the
// widgets render on the GUI thread in short steps, the 3D view renders a snapshot offscreen on a
// worker, and data, PNG encoding and writing happen on the worker from a copy of the dataset.

QImage MainWindow::renderWindow() { return renderer_->renderWindow(); }
QStringList MainWindow::panelNames() { return PanelRenderer::panelNames(); }
QImage MainWindow::renderPanel(const QString& name, QSize size, QString* error) {
    return renderer_->renderPanel(name, size, error);
}
QImage MainWindow::composeReport(QSize size) { return renderer_->composeReport(size); }
QImage MainWindow::reportPreview(int page, int width, bool comparison) {
    return renderer_->reportPreview(page, width, comparison);
}
QTabBar* MainWindow::axisTabs() const { return axisBar_->tabs(); }

void MainWindow::showPanel(const QString& name) {
    showCompare(name == QLatin1String("difference"));
    if (QDockWidget* dock = docks_->dockFor(name)) {
        dock->show();
        dock->raise();
    }
}

QString MainWindow::exportNow(const QString& kind, const QString& path, QSize size, int fromLevel) {
    return exports_->runNow(kind, path, size, fromLevel);
}

QString MainWindow::exportChartPng(Chart which, const QString& path, QSize size) {
    static const char* const kinds[] = {"adev", "coefficients-png", "imf-png", "share-png",
                                        "compare-png"};
    return exports_->runNow(QLatin1String(kinds[int(which)]), path, size);
}

QString MainWindow::saveResults(const QString& path) {
    auto d = currentDataset();
    if (!d || !d->result) return tr("no analysis result to export: run the analysis first");
    return saveSession(*d, path);
}

QString MainWindow::saveAllAxes(const QString& path, QStringList* written) {
    return exports_->saveAllAxes(path, written);
}

QStringList MainWindow::allAxesPaths(const QString& path) const {
    return resultsPaths(currentDataset(), path);
}

bool MainWindow::exporting() const { return exports_->busy(); }

bool MainWindow::startExport(const QString& kind, const QString& path, QSize size, int fromLevel) {
    return exports_->start(kind, path, size, fromLevel);
}

}   // namespace gp::ui
