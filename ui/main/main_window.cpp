#include "main/main_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDir>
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
#include "export/export_dialog.hpp"
#include "export/export_runner.hpp"
#include "main/axis_bar.hpp"
#include "main/compare_view.hpp"
#include "main/dock_layout.hpp"
#include "main/file_opener.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/main_actions.hpp"
#include "main/panel_renderer.hpp"
#include "main/recent_files.hpp"
#include "main/selection_model.hpp"
#include "main/status_line.hpp"
#include "session/analysis_runner.hpp"
#include "session/display_units.hpp"
#include "session/session_file.hpp"
#include "session/surface_grid.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

MainWindow::MainWindow(Options options, QWidget* parent) : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("gyroprintMainWindow"));
    setWindowTitle(QStringLiteral("Gyroprint"));
    setWindowIcon(applicationIcon());
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
    model_ = new DatasetModel(this);
    runner_ = new AnalysisRunner(this);
    selection_ = new SelectionModel(this);
    loads_ = new LoadQueue(this);
    opener_ = new FileOpener(this, loads_, options_.persist);
    connect(opener_, &FileOpener::refused, this,
            [this](const QString& path, const QString& message, const QString& status, bool dialog) {
                if (!status.isEmpty()) showStatus(status, 15000);
                emit loadFailed(path, message);
                if (dialog) showError(tr("Open"), message);
            });
    connect(opener_, &FileOpener::busy, this, [this](const QString& what) { showStatus(what, 0); });
    exports_ = new ExportRunner(this);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("centralTabs"));
    tabs_->setDocumentMode(true);
    panels_.fingerprint = new FingerprintPane(tabs_);
    panels_.fingerprint->setObjectName(QStringLiteral("mainFingerprint"));
    panels_.compare = new CompareView(model_, tabs_);
    // The fingerprint tab: the axis tabs of a multi-axis recording above the 3D view.
    auto* fpPage = new QWidget(tabs_);
    fpPage->setObjectName(QStringLiteral("fingerprintPage"));
    auto* fpLay = new QVBoxLayout(fpPage);
    fpLay->setContentsMargins(0, 0, 0, 0);
    fpLay->setSpacing(0);
    axisBar_ = new AxisBar(fpPage);
    fpLay->addWidget(axisBar_);
    fpLay->addWidget(panels_.fingerprint, 1);
    tabs_->addTab(fpPage, tr("Fingerprint"));
    tabs_->addTab(panels_.compare, tr("Compare two gyros"));
    setCentralWidget(tabs_);

    docks_ = new DockLayout(this, model_, panels_);
    actions_ = new MainActions(this, docks_->docks());
    recent_ = new RecentFiles(actions_->recentMenu, options_.persist, this);
    renderer_ = new PanelRenderer(this, panels_, model_, selection_);
    status_ = new StatusLine(statusBar());

    AnalysisSettings s;
    if (options_.persist || options_.readSettings) {
        QSettings qs;
        s.load(qs);
    }
    panels_.settings->setSettings(s);
    panels_.compare->setDisplayUnits(s.display);

    connectViews();
    connectRunner();
    connectLoads();
    connectActions();
    connect(exports_, &ExportRunner::progress, this, [this](const QString& what, const QString& step, double f) {
        panels_.settings->setProgress(tr("exporting %1: %2").arg(what, step), f);
    });
    connect(exports_, &ExportRunner::finished, this, &MainWindow::onExportFinished);
    connect(recent_, &RecentFiles::openRequested, this, [this](const QString& p) { openFiles({p}, false); });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) { showCompare(i == 1); });

    docks_->defaultLayout();
    if (options_.persist) {
        QSettings qs;
        restoreGeometry(qs.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(qs.value(QStringLiteral("window/state")).toByteArray());
    }
    recent_->refresh();
    updateStatus();
    // Drops land on the window wherever they happen: the chart views (QGraphicsView accepts drops
    // and then ignores every drag move its scene does not want, which refuses the drop) leave
    // them to the window.
    for (auto* v : findChildren<QGraphicsView*>()) {
        v->setAcceptDrops(false);
        v->viewport()->setAcceptDrops(false);
    }
}

MainWindow::~MainWindow() {
    runner_->disconnect(this);
    exports_->disconnect(this);
    loads_->disconnect(this);
    delete exports_;   // cancels the export in progress and waits for its worker
    loads_->cancel();
    runner_->cancelAll();
    loads_->waitForWorkers();
    runner_->waitForFinished();
    delete renderer_;
    delete docks_;
}

void MainWindow::connectViews() {
    // Level selection: a pick in any view sets the selection, which every view follows.
    auto* sel = selection_;
    const Panels& p = panels_;
    sel->connectView(p.fingerprint, &FingerprintPane::levelPicked, &FingerprintPane::setHighlightedLevel);
    sel->connectView(p.adev, &AdevChart::levelSelected, &AdevChart::setHighlightedLevel);
    sel->connectView(p.coeffs, &CoefficientCharts::levelSelected, &CoefficientCharts::setHighlightedLevel);
    // The IMF viewer always shows one level: "none" keeps the one it shows.
    sel->connectView(p.imf, &ImfViewer::levelSelected, [imf = p.imf](int l) { if (l >= 0) imf->setHighlightedLevel(l); });
    sel->connectView(p.share, &NoiseShareChart::levelSelected, &NoiseShareChart::setHighlightedLevel);
    sel->connectView(p.table, &CoefficientTable::levelSelected, &CoefficientTable::setHighlightedLevel);
    connect(sel, &SelectionModel::levelChanged, p.notes, &CoefficientNotes::setLevel);
    sel->connectView(p.compare, &CompareView::levelSelected, &CompareView::setHighlightedLevel);
    connect(sel, &SelectionModel::levelChanged, this, &MainWindow::onLevelChanged);

    connect(p.datasetView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& i) {
        auto d = model_->at(i.row());
        if (d && d->id != selection_->dataset()) setCurrentDataset(d->id);
    });
    SettingsPanel* settings = p.settings;
    connect(settings, &SettingsPanel::runRequested, this, &MainWindow::runCurrent);
    connect(settings, &SettingsPanel::cancelRequested, this, &MainWindow::cancelRun);
    connect(p.adev, &AdevChart::tauLimitDragged, settings, &SettingsPanel::setTauLimit);
    connect(settings, &SettingsPanel::settingsChanged, this, [this, settings] {
        panels_.adev->setTauLimits(settings->settings().emdav.tau_min_s, settings->settings().emdav.tau_max_s);
        if (options_.persist) { QSettings qs; settings->settings().save(qs); }
        auto d = currentDataset();
        if (d && d->result && !(d->analysed_with == settings->settings()))
            showStatus(tr("Settings changed — press F5 to run the analysis again"), 8000);
    });
    connect(settings, &SettingsPanel::displayUnitsChanged, this, &MainWindow::setDisplayUnits);
    connect(settings, &SettingsPanel::axisChanged, this, &MainWindow::setAxis);
    connect(axisBar_, &AxisBar::axisSelected, this, &MainWindow::setAxis);
    connect(axisBar_, &AxisBar::analyseAllRequested, this, &MainWindow::runAllAxes);
}

void MainWindow::connectRunner() {
    connect(runner_, &AnalysisRunner::started, this, [this](int id, const QString& label) {
        panels_.settings->setBusy(true);
        panels_.settings->setProgress(tr("%1: starting").arg(label), 0);
        model_->changed(id);
    });
    connect(runner_, &AnalysisRunner::progress, this, [this](int id, const QString& stage, double f) {
        auto d = model_->byId(id);
        panels_.settings->setProgress(QStringLiteral("%1: %2").arg(d ? d->label() : QString(), stage), f);
    });
    connect(runner_, &AnalysisRunner::finished, this, &MainWindow::onAnalysisFinished);
    connect(runner_, &AnalysisRunner::axisFinished, this, [this](int id, int axis) {
        model_->changed(id);
        if (id != selection_->dataset()) return;
        axisBar_->showDataset(currentDataset());
        if (auto d = currentDataset(); d && d->axis == axis) refreshViews();
    });
    connect(runner_, &AnalysisRunner::failed, this, [this](int id, const QString& msg) {
        model_->changed(id);
        auto d = model_->byId(id);
        const QString what = tr("Analysis of %1 failed: %2").arg(d ? d->label() : QString(), msg);
        showStatus(what, 15000);
        emit analysisFailed(id, msg);
        if (!suppressDialogs_) showError(tr("Analysis failed"), what);
    });
    connect(runner_, &AnalysisRunner::cancelled, this, [this](int id) {
        // Nothing to redraw: the views still show the previous result (axes finished before the
        // cancel were shown as they came, axisFinished).
        model_->changed(id);
        showStatus(tr("Analysis cancelled"), 8000);
    });
    connect(runner_, &AnalysisRunner::idle, this, [this] {
        panels_.settings->setBusy(false);
        checkIdle();
    });
}

void MainWindow::connectActions() {
    const MainActions& a = *actions_;
    connect(a.open, &QAction::triggered, opener_, &FileOpener::openDialog);
    connect(a.openDemo, &QAction::triggered, this, [this] {
        if (!openDemo()) showError(tr("Demo"), tr("The demo recordings were not found."));
    });
    connect(a.openBagFolder, &QAction::triggered, opener_, &FileOpener::openBagFolderDialog);
    connect(a.save, &QAction::triggered, this, &MainWindow::saveDialog);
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
        connect(action, &QAction::triggered, this, [this, kind = kind] { exportDialog(kind); });
    connect(a.showFingerprint, &QAction::triggered, this, [this] { showCompare(false); });
    connect(a.showCompare, &QAction::triggered, this, [this] { showCompare(true); });
    connect(a.resetCamera, &QAction::triggered, panels_.fingerprint, &FingerprintPane::resetCamera);
    connect(a.resetLayout, &QAction::triggered, this, [this] { showCompare(false); docks_->defaultLayout(); });
}

void MainWindow::closeCurrent() {
    const int id = selection_->dataset();
    int row = model_->rowOf(id);
    if (row < 0 || runner_->runningId() == id) return;
    model_->remove(row);
    selection_->setDataset(0);
    if (auto d = model_->at(std::max(0, row - 1))) setCurrentDataset(d->id);
    else refreshViews();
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

QString MainWindow::aboutText() { return MainActions::aboutText(); }

// ---------------------------------------------------------------- loading

void MainWindow::openFiles(const QStringList& paths, bool interactive) { opener_->openFiles(paths, interactive); }

void MainWindow::openFile(const QString& path, const ReadOptions& opts) {
    queueLoad({path, opts, LoadRequest::Kind::Recording, {}});
}

void MainWindow::openBag(const QString& path, const QString& topic, const ReadOptions& opts) {
    queueLoad({path, opts, LoadRequest::Kind::Bag, topic});
}

void MainWindow::openSession(const QString& path) {
    queueLoad({path, ReadOptions{}, LoadRequest::Kind::Session, {}});
}

void MainWindow::queueLoad(LoadRequest req) { loads_->enqueue(std::move(req)); }

bool MainWindow::openDemo() { return opener_->openDemo(); }

void MainWindow::connectLoads() {
    auto loadingText = [this](const QString& path, int queued) {
        return queued == 0 ? tr("Loading %1…").arg(path)
                           : tr("Loading %1… (%n more queued; Esc cancels all)", nullptr, queued).arg(path);
    };
    connect(loads_, &LoadQueue::started, this, [this, loadingText](const QString& path, int queued) {
        showStatus(loadingText(path, queued));
        panels_.settings->setBusy(true);
        panels_.settings->setProgress(tr("loading %1").arg(QFileInfo(path).fileName()), 0);
    });
    connect(loads_, &LoadQueue::queuedBehind, this, [this, loadingText](const QString& path, int queued) {
        showStatus(loadingText(path, queued));   // visibly queued behind the file being read
    });
    connect(loads_, &LoadQueue::progress, this, [this](const QString& name, double f) {
        panels_.settings->setProgress(tr("loading %1").arg(name), f);
    });
    connect(loads_, &LoadQueue::loaded, this, &MainWindow::onLoaded);
    connect(loads_, &LoadQueue::drained, this, &MainWindow::checkIdle);
}

void MainWindow::onLoaded(const LoadRequest& req, LoadOutcome& out) {
    if (!runner_->busy()) {
        panels_.settings->setBusy(false);
        panels_.settings->setProgress(QString(), -1);
    }
    if (out.cancelled) {
        showStatus(tr("Loading %1 cancelled").arg(req.path), 8000);
        emit loadFailed(req.path, tr("cancelled"));
    } else if (!out.error.isEmpty()) {
        showStatus(tr("Cannot open %1").arg(req.path), 15000);
        emit loadFailed(req.path, out.error);
        showError(tr("Cannot open file"), out.error);
    } else if (out.session) {
        auto d = model_->add(std::move(out.rec), req.opts, QFileInfo(req.path).absoluteFilePath());
        d->from_session = true;
        d->session_settings = out.session->settingsText;
        d->storeResult(0, out.session->result, out.session->settings);
        d->status = tr("saved results (not recomputed)");
        status_->setRun(tr("reopened %1 (not recomputed)").arg(d->name));
        recent_->add(d->path);
        if (!out.session->settingsWarning.isEmpty()) {
            showStatus(out.session->settingsWarning, 15000);
        } else {
            // The panel takes the file's settings (display units stay the user's), so the
            // reopened result is current and F5 re-runs exactly what the file was made with.
            AnalysisSettings s = out.session->settings;
            s.display = panels_.settings->settings().display;
            panels_.settings->setSettings(s);
            showStatus(tr("Reopened %1: %2 levels, analysed with %3 (settings panel set to these)")
                                         .arg(d->name).arg(d->result->levels.size()).arg(d->analysed_with.describe()), 8000);
        }
        if (selection_->dataset() != d->id) setCurrentDataset(d->id);
        emit datasetLoaded(d->id);
        model_->changed(d->id);
        panels_.compare->refresh();
        if (model_->all().size() == 2) panels_.compare->setPair(model_->all()[0]->id, model_->all()[1]->id);
    } else if (out.rec.channels.empty() || out.rec.samples() < 16) {
        const QString msg = tr("%1: no usable gyro channel (need at least 16 samples)").arg(req.path);
        emit loadFailed(req.path, msg);
        showError(tr("Cannot open recording"), msg);
    } else {
        auto d = model_->add(std::move(out.rec), req.opts, QFileInfo(req.path).absoluteFilePath());
        d->unread_accelerometers = out.unreadAccelerometers;
        recent_->add(d->path);
        // What the reader said (rate from a comment, accelerometer columns not read) is
        // in the notes under the coefficient table and the dataset's tooltip; the status
        // bar names it first.
        const QStringList notes = recordingNotes(d->recording, d->unread_accelerometers);
        if (notes.isEmpty())
            showStatus(tr("Loaded %1 (%2 samples)").arg(d->name).arg(d->recording.samples()), 5000);
        else
            showStatus(tr("Loaded %1 (%2 samples): %3").arg(d->name).arg(d->recording.samples())
                           .arg(notes.join(QStringLiteral("; "))), 15000);
        if (!selection_->dataset()) setCurrentDataset(d->id);
        emit datasetLoaded(d->id);
        if (options_.autoRun) runner_->enqueue(d, panels_.settings->settings());
        model_->changed(d->id);
        if (model_->all().size() == 2) panels_.compare->setPair(model_->all()[0]->id, model_->all()[1]->id);
    }
}

void MainWindow::cancelLoads(bool notify) {
    const QString path = loads_->cancel();
    if (path.isEmpty() || !notify) return;
    showStatus(tr("Loading %1 cancelled").arg(path), 8000);
    emit loadFailed(path, tr("cancelled"));
}

bool MainWindow::busy() const { return loads_->busy() || runner_->busy() || exports_->busy(); }

int MainWindow::backgroundWorkers() const {
    return runner_->backgroundWorkers() + loads_->backgroundWorkers() + exports_->backgroundWorkers();
}

void MainWindow::checkIdle() {
    if (!busy()) emit idle();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (FileOpener::acceptsDrag(e->mimeData())) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) { opener_->drop(e); }

void MainWindow::setSuppressDialogs(bool on) {
    suppressDialogs_ = on;
    opener_->setSuppressDialogs(on);
}

// ---------------------------------------------------------------- analysis

AnalysisSettings MainWindow::analysisSettings() const { return panels_.settings->settings(); }

DatasetPtr MainWindow::currentDataset() const { return model_->byId(selection_->dataset()); }

int MainWindow::selectedLevel() const { return selection_->level(); }

void MainWindow::setCurrentDataset(int id) {
    selection_->setDataset(id);
    const int row = model_->rowOf(id);
    if (row >= 0 && panels_.datasetView->currentIndex().row() != row) panels_.datasetView->selectRow(row);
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
                                     .arg(QString::fromStdString(d->recording.channels[axis].name)), 8000);
}

void MainWindow::runAllAxes() {
    auto d = currentDataset();
    if (!d) {
        showStatus(tr("Open a recording first (Ctrl+O)"), 5000);
        return;
    }
    std::vector<int> axes;
    for (int i = 0; i < int(d->recording.channels.size()); ++i) axes.push_back(i);
    runner_->enqueueAxes(d, panels_.settings->settings(), axes);
    model_->changed(d->id);
}

void MainWindow::runCurrent() {
    auto d = currentDataset();
    if (!d) {
        showStatus(tr("Open a recording first (Ctrl+O)"), 5000);
        return;
    }
    d->axis = panels_.settings->axis();
    selection_->setAxis(d->axis);
    runner_->enqueue(d, panels_.settings->settings());
    model_->changed(d->id);
}

void MainWindow::runAll() {
    for (const auto& d : model_->all()) runner_->enqueue(d, panels_.settings->settings());
}

void MainWindow::cancelRun() {
    // Cancel stops everything in flight: the file being read, the files queued after it, and
    // the analyses. The window is idle when this returns, with the previous results as they
    // were; the workers stop in the background and what they return late is discarded.
    const bool wasLoading = loads_->busy();
    const bool wasRunning = runner_->busy();
    exports_->cancel();   // -> onExportFinished (status, idle) before it returns
    if (!wasLoading && !wasRunning) return;
    if (wasLoading) cancelLoads(true);
    if (wasRunning) runner_->cancelAll();   // emits cancelled and idle (-> settings idle, checkIdle)
    panels_.settings->setBusy(false);
    panels_.settings->setProgress(tr("cancelled"), -1);
    if (!wasRunning) checkIdle();
}

void MainWindow::onAnalysisFinished(int id) {
    model_->changed(id);
    auto d = model_->byId(id);
    if (d && d->result) {
        if (d->analysedAxes() > 1 && d->status.contains(QStringLiteral("axes")))
            status_->setRun(tr("last run: %1 — %2").arg(QString::fromStdString(d->recording.label), d->status));
        else
            status_->setRun(tr("last run: %1 in %2 s").arg(d->label()).arg(d->result->elapsed_s, 0, 'f', 2));
        showStatus(tr("%1 analysed: %2 levels, recommended denoising level %3")
                                     .arg(d->label()).arg(d->result->levels.size()).arg(d->result->recommended_level), 8000);
    }
    if (id == selection_->dataset()) {
        axisBar_->showDataset(currentDataset());
        refreshViews();
    }
    panels_.compare->refresh();
}

void MainWindow::setDisplayUnits() {
    if (options_.persist) { QSettings qs; panels_.settings->settings().save(qs); }
    panels_.compare->setDisplayUnits(panels_.settings->settings().display);
    refreshViews();
}

void MainWindow::refreshViews() {
    auto d = currentDataset();
    const DisplayUnits u = panels_.settings->settings().display;
    DatasetPtr r = d && d->result ? d : nullptr;
    if (r) {
        panels_.fingerprint->setSurface(surfaceFromResult(*r->result, u), tr("%1 — EMDAV fingerprint").arg(r->label()));
    } else {
        panels_.fingerprint->clear();
    }
    panels_.adev->setTauLimits(panels_.settings->settings().emdav.tau_min_s, panels_.settings->settings().emdav.tau_max_s);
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
    if (level >= 0) {
        if (auto d = currentDataset(); d && d->result && level < int(d->result->levels.size())) {
            const auto& lv = d->result->levels[level];
            showStatus(tr("Level %1: mean frequency %2 Hz%3").arg(level).arg(formatValue(lv.mean_freq_hz, 3))
                                         .arg(lv.ridge_tau_s ? tr(", ridge at τ = %1 s").arg(formatValue(*lv.ridge_tau_s, 3)) : QString()), 6000);
        }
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
    status_->setFileFacts(d ? QStringLiteral("%1 — %2 Hz, %3 samples").arg(QFileInfo(d->path).fileName()).arg(d->recording.sample_rate_hz).arg(d->recording.samples())
                            : tr("no recording open (Ctrl+O, drag a file here, or File ▸ Open demo)"));
}

void MainWindow::showStatus(const QString& text, int timeoutMs) { status_->showMessage(text, timeoutMs); }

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
    exports_->cancel();
    cancelLoads(false);
    runner_->cancelAll();
    QMainWindow::closeEvent(e);
}

void MainWindow::changeEvent(QEvent* e) {
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::ThemeChange) {
        QMetaObject::invokeMethod(this, [this] { refreshViews(); panels_.compare->refresh(); }, Qt::QueuedConnection);
    }
    QMainWindow::changeEvent(e);
}

// ---------------------------------------------------------------- rendering and exports
// Each export is an ExportJob built from export_registry.hpp's table: the widgets render on
// the GUI thread in short steps, the 3D view renders a snapshot offscreen on a worker, and data,
// PNG encoding and writing happen on the worker from a copy of the dataset. The exportX() calls
// run the same job at once; the Export menu starts it in the background (startExport).

QImage MainWindow::renderWindow() { return renderer_->renderWindow(); }
QStringList MainWindow::panelNames() { return PanelRenderer::panelNames(); }
QImage MainWindow::renderPanel(const QString& name, QSize size, QString* error) { return renderer_->renderPanel(name, size, error); }
QImage MainWindow::composeReport(QSize size) { return renderer_->composeReport(size); }
QImage MainWindow::reportPreview(int page, int width, bool comparison) { return renderer_->reportPreview(page, width, comparison); }
QTabBar* MainWindow::axisTabs() const { return axisBar_->tabs(); }

void MainWindow::showPanel(const QString& name) {
    showCompare(name == QLatin1String("difference"));
    if (QDockWidget* dock = docks_->dockFor(name)) {
        dock->show();
        dock->raise();
    }
}

ExportContext MainWindow::exportContext() {
    return {panels_, model_, selection_, renderer_, font(), [this](const QString& p) { recent_->add(p); }};
}

QString MainWindow::runExportNow(const QString& kind, const QString& path, QSize size, int fromLevel) {
    QString err;
    auto job = buildExport(exportContext(), kind, path, size, fromLevel, &err);
    return job ? job->runNow() : err;
}

QString MainWindow::exportNow(const QString& kind, const QString& path, QSize size, int fromLevel) {
    if (fromLevel < 0) {
        const auto d = currentDataset();
        fromLevel = d && d->result ? d->result->recommended_level : 0;
    }
    return runExportNow(kind, path, size, fromLevel);
}

QString MainWindow::exportChartPng(Chart which, const QString& path, QSize size) {
    static const char* const kinds[] = {"adev", "coefficients-png", "imf-png", "share-png", "compare-png"};
    return runExportNow(QLatin1String(kinds[int(which)]), path, size, 0);
}
QString MainWindow::exportFingerprintPng(const QString& path, QSize size) { return runExportNow(QStringLiteral("fingerprint"), path, size, 0); }
QString MainWindow::exportAvMatrix(const QString& path) { return runExportNow(QStringLiteral("av"), path, {}, 0); }
QString MainWindow::exportCoefficients(const QString& path) { return runExportNow(QStringLiteral("coefficients"), path, {}, 0); }
QString MainWindow::exportImfs(const QString& path) { return runExportNow(QStringLiteral("imfs"), path, {}, 0); }
QString MainWindow::exportDenoised(const QString& path, int fromLevel) { return runExportNow(QStringLiteral("denoised"), path, {}, fromLevel); }
QString MainWindow::exportReport(const QString& path, QSize size) { return runExportNow(QStringLiteral("report"), path, size, 0); }
QString MainWindow::exportKalibr(const QString& path) { return runExportNow(QStringLiteral("kalibr"), path, {}, 0); }
QString MainWindow::exportPdfReport(const QString& path) { return runExportNow(QStringLiteral("pdf"), path, {}, 0); }
QString MainWindow::exportComparisonPdf(const QString& path) { return runExportNow(QStringLiteral("compare-pdf"), path, {}, 0); }
QStringList MainWindow::allAxesPaths(const QString& path) const { return resultsPaths(currentDataset(), path); }

QString MainWindow::saveResults(const QString& path) {
    auto d = currentDataset();
    if (!d || !d->result) return tr("no analysis result to export: run the analysis first");
    return saveSession(*d, path);
}

QString MainWindow::saveAllAxes(const QString& path, QStringList* written) {
    QString err;
    auto job = buildExport(exportContext(), QStringLiteral("results"), path, {}, 0, &err);
    if (!job) return err;
    err = job->runNow();
    if (written) *written << job->written();
    return err;
}

bool MainWindow::exporting() const { return exports_->busy(); }

bool MainWindow::startExport(const QString& kind, const QString& path, QSize size, int fromLevel) {
    if (const ExportJob* running = exports_->current()) {
        showError(tr("Export"), tr("The %1 export is still running; wait for it or cancel it (Esc).").arg(running->what()));
        return false;
    }
    QString err;
    auto job = buildExport(exportContext(), kind, path, size, fromLevel, &err);
    if (!job) {
        showError(tr("Export failed"), err);
        emit exportFinished(path, err);
        return false;
    }
    panels_.settings->setBusy(true);
    panels_.settings->setProgress(tr("exporting %1").arg(job->what()), 0);
    exports_->start(std::move(job));
    return true;
}

void MainWindow::onExportFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error) {
    if (!loads_->busy() && !runner_->busy()) panels_.settings->setBusy(false);
    const QString path = job->path();
    const QString summary = job->summary ? job->summary(outcome) : QString();
    switch (outcome) {
    case ExportJob::Outcome::Done:
        showStatus(summary.isEmpty() ? tr("Exported %1").arg(path) : summary, 8000);
        emit exportFinished(path, QString());
        break;
    case ExportJob::Outcome::Cancelled:
        panels_.settings->setProgress(tr("cancelled"), -1);
        showStatus(summary.isEmpty() ? tr("Export of the %1 cancelled: %2 was not written").arg(job->what(), path) : summary, 8000);
        emit exportFinished(path, tr("cancelled"));
        break;
    case ExportJob::Outcome::Failed:
        showStatus(summary.isEmpty() ? tr("Export failed: %1").arg(error) : summary + QStringLiteral(": ") + error, 15000);
        emit exportFinished(path, error);
        showError(job->what() == findExport(QStringLiteral("results"))->name() ? tr("Save failed") : tr("Export failed"), error);
        break;
    }
    checkIdle();
}

void MainWindow::saveDialog() {
    auto d = currentDataset();
    if (!d || !d->result) {
        showError(tr("Save results"), tr("Run an analysis first (F5)."));
        return;
    }
    if (auto path = askResultsPath(this, d, options_.persist, !suppressDialogs_))
        startExport(QStringLiteral("results"), *path);   // in the background; Esc cancels it
}

void MainWindow::exportDialog(const QString& kind) {
    const ExportKind* k = findExport(kind);
    auto d = currentDataset();
    if (!k->comparison() && (!d || !d->result)) {
        showError(tr("Export"), tr("Run an analysis first (F5)."));
        return;
    }
    if (auto req = askExport(this, *k, d, options_.persist))
        startExport(kind, req->path, req->size, req->fromLevel);   // in the background; Esc cancels it
}

} // namespace gp::ui
