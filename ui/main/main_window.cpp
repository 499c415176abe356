#include "main/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGraphicsView>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QTabBar>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <iostream>
#include <map>

#include "app/app_identity.hpp"
#include "charts/adev_chart.hpp"
#include "charts/chart_style.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/export_job.hpp"
#include "export/exporters.hpp"
#include "export/kalibr.hpp"
#include "export/pdf_report.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "session/session_file.hpp"
#include "widgets/bag_dialog.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "session/analysis_runner.hpp"
#include "session/display_units.hpp"
#include "session/surface_grid.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

QString findDemoDir() {
    QStringList candidates;
    const QString env = qEnvironmentVariable("GYROPRINT_DEMO_DIR");
    if (!env.isEmpty()) candidates << env;
    const QString exe = QCoreApplication::applicationDirPath();
    candidates << exe + QStringLiteral("/../share/gyroprint/demo") << exe + QStringLiteral("/resources/demo")
               << exe + QStringLiteral("/../resources/demo") << exe + QStringLiteral("/../../resources/demo")
               << QStringLiteral(GYROPRINT_SOURCE_RESOURCES "/demo");
    for (const auto& c : candidates) {
        QDir d(c);
        if (d.exists(QStringLiteral("fog_demo.csv")) && d.exists(QStringLiteral("mems_demo.csv")))
            return d.canonicalPath();
    }
    return {};
}

struct LoadOutcome {
    Recording rec;
    QString error;
    bool cancelled = false;
    std::shared_ptr<LoadedSession> session;   // LoadKind::Session
    QStringList unreadAccelerometers;         // text recordings read with explicit columns
};

// What can be opened, for the messages about what cannot.
static QString openableKinds() {
    return QObject::tr("Gyroprint opens recordings (CSV, TSV or whitespace text; HDF5), saved results "
                       "(.gyroprint.h5) and ROS 2 bags (folder, .db3, .mcap).");
}

MainWindow::MainWindow(Options options, QWidget* parent) : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("gyroprintMainWindow"));
    setWindowTitle(QStringLiteral("Gyroprint"));
    setWindowIcon(applicationIcon());
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
    model_ = new DatasetModel(this);
    runner_ = new AnalysisRunner(this);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("centralTabs"));
    tabs_->setDocumentMode(true);
    fingerprint_ = new FingerprintPane(tabs_);
    fingerprint_->setObjectName(QStringLiteral("mainFingerprint"));
    compare_ = new CompareView(model_, tabs_);
    // The fingerprint tab: the axis tabs of a multi-axis recording above the 3D view.
    auto* fpPage = new QWidget(tabs_);
    fpPage->setObjectName(QStringLiteral("fingerprintPage"));
    auto* fpLay = new QVBoxLayout(fpPage);
    fpLay->setContentsMargins(0, 0, 0, 0);
    fpLay->setSpacing(0);
    axisBar_ = new QWidget(fpPage);
    axisBar_->setObjectName(QStringLiteral("axisBar"));
    auto* axLay = new QHBoxLayout(axisBar_);
    axLay->setContentsMargins(6, 2, 6, 2);
    axLay->addWidget(new QLabel(tr("Axis:"), axisBar_));
    axisTabs_ = new QTabBar(axisBar_);
    axisTabs_->setObjectName(QStringLiteral("axisTabs"));
    axisTabs_->setDocumentMode(true);
    axisTabs_->setExpanding(false);
    axisTabs_->setDrawBase(false);
    axLay->addWidget(axisTabs_);
    axLay->addStretch(1);
    allAxes_ = new QPushButton(tr("Analyse all axes"), axisBar_);
    allAxes_->setObjectName(QStringLiteral("allAxesButton"));
    allAxes_->setToolTip(tr("Analyse every axis of this recording in one run (Ctrl+F5); Esc cancels"));
    axLay->addWidget(allAxes_);
    fpLay->addWidget(axisBar_);
    fpLay->addWidget(fingerprint_, 1);
    axisBar_->hide();
    tabs_->addTab(fpPage, tr("Fingerprint"));
    tabs_->addTab(compare_, tr("Compare two gyros"));
    setCentralWidget(tabs_);

    buildDocks();
    buildMenus();

    fileLabel_ = new QLabel(this);
    fileLabel_->setObjectName(QStringLiteral("statusFile"));
    fileLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);   // a long message must not widen the window
    runLabel_ = new QLabel(tr("no run yet"), this);
    runLabel_->setObjectName(QStringLiteral("statusRun"));
    statusBar()->addPermanentWidget(fileLabel_, 1);
    statusClear_ = new QTimer(this);
    statusClear_->setSingleShot(true);
    connect(statusClear_, &QTimer::timeout, this, [this] { showStatus(QString()); });
    statusBar()->addPermanentWidget(runLabel_);

    AnalysisSettings s;
    if (options_.persist || options_.readSettings) {
        QSettings qs;
        s.load(qs);
    }
    settings_->setSettings(s);
    compare_->setDisplayUnits(s.display);

    // Level selection: every view emits levelSelected, selectLevel sets it everywhere.
    connect(fingerprint_, &FingerprintPane::levelPicked, this, &MainWindow::selectLevel);
    connect(adev_, &AdevChart::levelSelected, this, &MainWindow::selectLevel);
    connect(coeffs_, &CoefficientCharts::levelSelected, this, &MainWindow::selectLevel);
    connect(imf_, &ImfViewer::levelSelected, this, &MainWindow::selectLevel);
    connect(share_, &NoiseShareChart::levelSelected, this, &MainWindow::selectLevel);
    connect(table_, &CoefficientTable::levelSelected, this, &MainWindow::selectLevel);
    connect(compare_, &CompareView::levelSelected, this, &MainWindow::selectLevel);

    connect(settings_, &SettingsPanel::runRequested, this, &MainWindow::runCurrent);
    connect(settings_, &SettingsPanel::cancelRequested, this, &MainWindow::cancelRun);
    connect(adev_, &AdevChart::tauLimitDragged, settings_, &SettingsPanel::setTauLimit);
    connect(settings_, &SettingsPanel::settingsChanged, this, [this] {
        adev_->setTauLimits(settings_->settings().emdav.tau_min_s, settings_->settings().emdav.tau_max_s);
        if (options_.persist) { QSettings qs; settings_->settings().save(qs); }
        auto d = currentDataset();
        if (d && d->result && !(d->analysed_with == settings_->settings()))
            showStatus(tr("Settings changed — press F5 to run the analysis again"), 8000);
    });
    connect(settings_, &SettingsPanel::displayUnitsChanged, this, &MainWindow::setDisplayUnits);
    connect(settings_, &SettingsPanel::axisChanged, this, &MainWindow::setAxis);
    connect(axisTabs_, &QTabBar::currentChanged, this, [this](int i) { if (!axisUpdating_ && i >= 0) setAxis(i); });
    connect(allAxes_, &QPushButton::clicked, this, &MainWindow::runAllAxes);

    connect(runner_, &AnalysisRunner::started, this, [this](int id, const QString& label) {
        settings_->setBusy(true);
        settings_->setProgress(tr("%1: starting").arg(label), 0);
        model_->changed(id);
    });
    connect(runner_, &AnalysisRunner::progress, this, [this](int id, const QString& stage, double f) {
        auto d = model_->byId(id);
        settings_->setProgress(QStringLiteral("%1: %2").arg(d ? d->label() : QString(), stage), f);
    });
    connect(runner_, &AnalysisRunner::finished, this, &MainWindow::onAnalysisFinished);
    connect(runner_, &AnalysisRunner::axisFinished, this, [this](int id, int axis) {
        model_->changed(id);
        if (id != currentId_) return;
        refreshAxisTabs();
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
        settings_->setBusy(false);
        checkIdle();
    });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) { showCompare(i == 1); });

    defaultLayout();
    if (options_.persist) {
        QSettings qs;
        restoreGeometry(qs.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(qs.value(QStringLiteral("window/state")).toByteArray());
    }
    refreshRecent();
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
    if (export_) {
        export_->disconnect(this);
        export_->cancel();
    }
    if (export_) export_->waitForWorker();
    for (auto& j : endedExports_) j->waitForWorker();
    cancelLoads(false);
    runner_->cancelAll();
    for (auto& f : loadFutures_) f.waitForFinished();
    runner_->waitForFinished();
}

void MainWindow::cancelLoads(bool notify) {
    loads_.clear();
    if (!loadState_) return;
    loadState_->cancel.cancel();
    loadState_->abandoned = true;
    const QString path = loadState_->path;
    loadState_.reset();
    loading_ = false;
    if (loadPoll_) loadPoll_->stop();
    if (!notify) return;
    showStatus(tr("Loading %1 cancelled").arg(path), 8000);
    emit loadFailed(path, tr("cancelled"));
}

int MainWindow::backgroundWorkers() const {
    int n = runner_->backgroundWorkers();
    for (const auto& f : loadFutures_) n += f.isFinished() ? 0 : 1;
    for (const auto& j : endedExports_) n += j->workerRunning() ? 1 : 0;
    if (export_ && export_->workerRunning()) ++n;
    return n;
}

void MainWindow::buildDocks() {
    auto makeDock = [this](const QString& title, const QString& name, QWidget* w) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
        return d;
    };
    datasetView_ = new QTableView(this);
    datasetView_->setObjectName(QStringLiteral("datasetList"));
    datasetView_->setModel(model_);
    datasetView_->setSelectionBehavior(QAbstractItemView::SelectRows);
    datasetView_->setSelectionMode(QAbstractItemView::SingleSelection);
    datasetView_->verticalHeader()->hide();
    datasetView_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    datasetView_->horizontalHeader()->setStretchLastSection(true);
    datasetView_->setAlternatingRowColors(true);
    datasetView_->setWordWrap(false);
    connect(datasetView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& i) {
        auto d = model_->at(i.row());
        if (d && d->id != currentId_) setCurrentDataset(d->id);
    });
    dsDock_ = makeDock(tr("Datasets"), QStringLiteral("datasetsDock"), datasetView_);

    settings_ = new SettingsPanel(this);
    settingsDock_ = makeDock(tr("Analysis"), QStringLiteral("settingsDock"), settings_);
    adev_ = new AdevChart(this);
    adev_->setObjectName(QStringLiteral("adevChart"));
    adevDock_ = makeDock(tr("Allan deviation"), QStringLiteral("adevDock"), adev_);
    coeffs_ = new CoefficientCharts(this);
    coeffs_->setObjectName(QStringLiteral("coefficientCharts"));
    coeffDock_ = makeDock(tr("Coefficients per level"), QStringLiteral("coefficientsDock"), coeffs_);
    share_ = new NoiseShareChart(this);
    share_->setObjectName(QStringLiteral("noiseShareChart"));
    shareDock_ = makeDock(tr("Noise share"), QStringLiteral("noiseShareDock"), share_);
    imf_ = new ImfViewer(this);
    imf_->setObjectName(QStringLiteral("imfViewer"));
    imfDock_ = makeDock(tr("IMF viewer"), QStringLiteral("imfDock"), imf_);
    // The table with, under it, what level 0's numbers rest on (curve minimum, LSB, tones, warnings).
    tablePanel_ = new QWidget(this);
    tablePanel_->setObjectName(QStringLiteral("coefficientPanel"));
    auto* tableLayout = new QVBoxLayout(tablePanel_);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    tableLayout->setSpacing(2);
    table_ = new CoefficientTable(tablePanel_);
    notes_ = new CoefficientNotes(tablePanel_);
    tableLayout->addWidget(table_, 1);
    tableLayout->addWidget(notes_, 0);
    tableDock_ = makeDock(tr("Coefficient table"), QStringLiteral("tableDock"), tablePanel_);
}

void MainWindow::defaultLayout() {
    for (auto* d : {dsDock_, settingsDock_, adevDock_, coeffDock_, shareDock_, imfDock_, tableDock_}) {
        removeDockWidget(d);
        d->setFloating(false);
    }
    setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    addDockWidget(Qt::LeftDockWidgetArea, dsDock_);
    addDockWidget(Qt::LeftDockWidgetArea, settingsDock_);
    splitDockWidget(dsDock_, settingsDock_, Qt::Vertical);
    addDockWidget(Qt::RightDockWidgetArea, adevDock_);
    addDockWidget(Qt::RightDockWidgetArea, coeffDock_);
    splitDockWidget(adevDock_, coeffDock_, Qt::Vertical);
    tabifyDockWidget(coeffDock_, shareDock_);
    coeffDock_->raise();
    addDockWidget(Qt::BottomDockWidgetArea, imfDock_);
    addDockWidget(Qt::BottomDockWidgetArea, tableDock_);
    splitDockWidget(imfDock_, tableDock_, Qt::Horizontal);
    for (auto* d : {dsDock_, settingsDock_, adevDock_, coeffDock_, shareDock_, imfDock_, tableDock_}) d->show();
    const int w = std::max(width(), 1200), h = std::max(height(), 800);
    resizeDocks({dsDock_, adevDock_}, {int(w * 0.2), int(w * 0.36)}, Qt::Horizontal);
    resizeDocks({dsDock_, settingsDock_}, {int(h * 0.22), int(h * 0.7)}, Qt::Vertical);
    resizeDocks({adevDock_, coeffDock_}, {int(h * 0.36), int(h * 0.34)}, Qt::Vertical);
    resizeDocks({imfDock_}, {int(h * 0.27)}, Qt::Vertical);
    resizeDocks({imfDock_, tableDock_}, {int(w * 0.4), int(w * 0.4)}, Qt::Horizontal);
}

void MainWindow::buildMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto* open = file->addAction(tr("&Open recording…"), this, &MainWindow::openDialog);
    open->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &demo recordings"), this, [this] {
        if (!openDemo()) showError(tr("Demo"), tr("The demo recordings were not found."));
    });
    file->addAction(tr("Open ROS 2 &bag folder…"), this, &MainWindow::openBagFolderDialog);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    auto* save = file->addAction(tr("&Save results…"), this, &MainWindow::saveDialog);
    save->setShortcut(QKeySequence::Save);
    save->setToolTip(tr("Save the analysis as a .gyroprint.h5 session (reopens without recomputing)"));
    auto* close = file->addAction(tr("&Close dataset"), this, [this] {
        int row = model_->rowOf(currentId_);
        if (row < 0 || runner_->runningId() == currentId_) return;
        model_->remove(row);
        currentId_ = 0;
        if (auto d = model_->at(std::max(0, row - 1))) setCurrentDataset(d->id);
        else refreshViews();
    });
    close->setShortcut(QKeySequence::Close);
    file->addSeparator();
    auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    auto* an = menuBar()->addMenu(tr("&Analysis"));
    auto* run = an->addAction(tr("&Run"), this, &MainWindow::runCurrent);
    run->setShortcut(Qt::Key_F5);
    auto* runAll = an->addAction(tr("Run &all datasets"), this, &MainWindow::runAll);
    runAll->setShortcut(Qt::SHIFT | Qt::Key_F5);
    auto* runAxes = an->addAction(tr("Analyse all a&xes of this recording"), this, &MainWindow::runAllAxes);
    runAxes->setShortcut(Qt::CTRL | Qt::Key_F5);
    auto* cancel = an->addAction(tr("&Cancel"), this, &MainWindow::cancelRun);
    cancel->setShortcut(Qt::Key_Escape);
    an->addSeparator();
    auto* next = an->addAction(tr("&Next level"), this, [this] { stepLevel(+1); });
    next->setShortcut(Qt::Key_BracketRight);
    auto* prev = an->addAction(tr("&Previous level"), this, [this] { stepLevel(-1); });
    prev->setShortcut(Qt::Key_BracketLeft);
    auto* rec = an->addAction(tr("Select &recommended level"), this, [this] {
        if (auto d = currentDataset(); d && d->result) selectLevel(d->result->recommended_level);
    });
    rec->setShortcut(Qt::CTRL | Qt::Key_L);

    auto* ex = menuBar()->addMenu(tr("&Export"));
    auto* exFp = ex->addAction(tr("&Fingerprint (3D view) PNG…"), this, [this] { exportDialog(QStringLiteral("fingerprint")); });
    exFp->setShortcut(Qt::CTRL | Qt::Key_E);
    ex->addAction(tr("&Allan deviation chart PNG…"), this, [this] { exportDialog(QStringLiteral("adev")); });
    ex->addAction(tr("&Coefficient charts PNG…"), this, [this] { exportDialog(QStringLiteral("coefficients-png")); });
    ex->addAction(tr("&IMF chart PNG…"), this, [this] { exportDialog(QStringLiteral("imf-png")); });
    ex->addAction(tr("&Noise share chart PNG…"), this, [this] { exportDialog(QStringLiteral("share-png")); });
    ex->addAction(tr("Co&mparison ADEV chart PNG…"), this, [this] { exportDialog(QStringLiteral("compare-png")); });
    ex->addSeparator();
    auto* exAv = ex->addAction(tr("AV &matrix CSV…"), this, [this] { exportDialog(QStringLiteral("av")); });
    exAv->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_M);
    ex->addAction(tr("C&oefficients CSV…"), this, [this] { exportDialog(QStringLiteral("coefficients")); });
    ex->addAction(tr("IMF&s CSV…"), this, [this] { exportDialog(QStringLiteral("imfs")); });
    auto* exDn = ex->addAction(tr("&Denoised signal (CSV or HDF5)…"), this, [this] { exportDialog(QStringLiteral("denoised")); });
    exDn->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_D);
    ex->addSeparator();
    ex->addAction(tr("For &Kalibr / VINS (imu.yaml)…"), this, [this] { exportDialog(QStringLiteral("kalibr")); });
    ex->addSeparator();
    auto* exPdf = ex->addAction(tr("&PDF report…"), this, [this] { exportDialog(QStringLiteral("pdf")); });
    exPdf->setShortcut(Qt::CTRL | Qt::Key_P);
    ex->addAction(tr("Comparison PDF &report (two gyros)…"), this, [this] { exportDialog(QStringLiteral("compare-pdf")); });
    auto* exRep = ex->addAction(tr("One-page &report PNG…"), this, [this] { exportDialog(QStringLiteral("report")); });
    exRep->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_E);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    auto* v1 = viewMenu_->addAction(tr("&Fingerprint"), this, [this] { showCompare(false); });
    v1->setShortcut(Qt::CTRL | Qt::Key_1);
    auto* v2 = viewMenu_->addAction(tr("&Compare two gyros"), this, [this] { showCompare(true); });
    v2->setShortcut(Qt::CTRL | Qt::Key_2);
    auto* rc = viewMenu_->addAction(tr("&Reset camera"), this, [this] { fingerprint_->resetCamera(); });
    rc->setShortcut(Qt::CTRL | Qt::Key_R);
    viewMenu_->addAction(tr("Reset &layout"), this, [this] { showCompare(false); defaultLayout(); });
    viewMenu_->addSeparator();
    for (auto* d : {dsDock_, settingsDock_, adevDock_, coeffDock_, shareDock_, imfDock_, tableDock_})
        viewMenu_->addAction(d->toggleViewAction());

    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        QMessageBox::information(this, tr("Keyboard shortcuts"),
            tr("Ctrl+O  open a recording\nF5  run the analysis (Shift+F5: all datasets)\nEsc  cancel the run\n"
               "[ / ]  previous / next level\nCtrl+L  recommended level\nCtrl+1 / Ctrl+2  fingerprint / compare\n"
               "Ctrl+R  reset the 3D camera\nCtrl+E  export the 3D view\nCtrl+Shift+E  one-page report\n"
               "Ctrl+Shift+M  AV matrix CSV\nCtrl+Shift+D  denoised signal\nCtrl+P  PDF report\nCtrl+S  save results\n"
               "Ctrl+F5  analyse all axes\nCtrl+W  close dataset\nCtrl+Q  quit"));
    });
    help->addAction(tr("&About Gyroprint"), this, [this] {
        QMessageBox::about(this, tr("About Gyroprint"), aboutText());
    });

    auto* tb = addToolBar(tr("Main"));
    tb->setObjectName(QStringLiteral("mainToolbar"));
    tb->setMovable(false);
    tb->addAction(open);
    tb->addAction(run);
    tb->addAction(cancel);
    tb->addSeparator();
    tb->addAction(v1);
    tb->addAction(v2);
    tb->addSeparator();
    tb->addAction(exFp);
    tb->addAction(exRep);
}

void MainWindow::showError(const QString& title, const QString& message) {
    if (suppressDialogs_) {
        std::cerr << message.toStdString() << '\n';
        return;
    }
    QMessageBox::warning(this, title, message);
}

QString MainWindow::aboutText() {
    return tr("Gyro characterisation by Allan variance, IEEE-952 noise coefficients and EMDAV fingerprints.") +
           QStringLiteral("\n\n") + versionText();
}

// ---------------------------------------------------------------- loading

void MainWindow::openDialog() {
    QSettings qs;
    const QString dir = qs.value(QStringLiteral("recent/dir")).toString();
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open recordings"), dir,
        tr("Recordings and sessions (*.csv *.txt *.tsv *.dat *.h5 *.hdf5 *.gyroprint.h5 *.db3 *.mcap metadata.yaml);;"
           "Gyroprint results (*.gyroprint.h5);;ROS 2 bags (*.db3 *.mcap metadata.yaml);;All files (*)"));
    if (files.isEmpty()) return;
    if (options_.persist) qs.setValue(QStringLiteral("recent/dir"), QFileInfo(files.first()).absolutePath());
    openFiles(files, true);
}

void MainWindow::openBagFolderDialog() {
    QSettings qs;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open ROS 2 bag folder"),
                                                          qs.value(QStringLiteral("recent/dir")).toString());
    if (dir.isEmpty()) return;
    if (options_.persist) qs.setValue(QStringLiteral("recent/dir"), QFileInfo(dir).absolutePath());
    openFiles({dir}, true);
}

void MainWindow::openFiles(const QStringList& paths, bool interactive) {
    for (const auto& p : paths) {
        if (isHdf5File(p)) {   // recording or saved results: the worker's probe decides
            queueLoad({p, ReadOptions{}, LoadKind::Hdf5, {}});
            continue;
        }
        if (!isHdf5File(p) && looks_like_bag(p.toStdString())) {
            QString topic;
            ReadOptions opts;
            if (interactive && !suppressDialogs_) {
                BagDialog dlg(p, this);
                if (!dlg.valid()) {
                    showError(tr("Open"), dlg.error());
                    continue;
                }
                if (dlg.exec() != QDialog::Accepted) continue;
                topic = dlg.topic();
                opts = dlg.options();
            } else {
                try {
                    topic = BagDialog::defaultTopic(list_bag_topics(p.toStdString()));
                } catch (...) {
                    // the reader names the problem
                }
            }
            openBag(p, topic, opts);
            continue;
        }
        ReadOptions opts;
        if (!isHdf5File(p)) {
            if (interactive && !suppressDialogs_) {
                ImportDialog dlg(p, this);
                if (!dlg.valid()) {
                    const QString msg = tr("Cannot open %1:\n%2\n\n%3").arg(p, dlg.error(), openableKinds());
                    showStatus(tr("Cannot open %1").arg(p), 15000);
                    emit loadFailed(p, msg);
                    showError(tr("Open"), msg);
                    continue;
                }
                if (dlg.exec() != QDialog::Accepted) continue;
                opts = dlg.options();
            } else if (auto o = ImportDialog::remembered(p)) {
                opts = *o;
            }
        }
        openFile(p, opts);
    }
}

void MainWindow::openFile(const QString& path, const ReadOptions& opts) {
    queueLoad({path, opts, LoadKind::Recording, {}});
}

void MainWindow::openBag(const QString& path, const QString& topic, const ReadOptions& opts) {
    queueLoad({path, opts, LoadKind::Bag, topic});
}

void MainWindow::openSession(const QString& path) {
    queueLoad({path, ReadOptions{}, LoadKind::Session, {}});
}

void MainWindow::queueLoad(PendingLoad job) {
    loads_.push_back(std::move(job));
    if (!loading_) startNextLoad();
    else if (loadState_)   // visibly queued behind the file being read
        showStatus(tr("Loading %1… (%n more queued; Esc cancels all)", nullptr, int(loads_.size()))
                                     .arg(loadState_->path));
}

bool MainWindow::openDemo() {
    const QString dir = findDemoDir();
    if (dir.isEmpty()) return false;
    openFile(dir + QStringLiteral("/fog_demo.csv"), ReadOptions{});
    openFile(dir + QStringLiteral("/mems_demo.csv"), ReadOptions{});
    return true;
}

void MainWindow::startNextLoad() {
    if (loads_.empty()) {
        loading_ = false;
        checkIdle();
        return;
    }
    loading_ = true;
    PendingLoad job = loads_.front();
    loads_.pop_front();
    showStatus(loads_.empty() ? tr("Loading %1…").arg(job.path)
                                            : tr("Loading %1… (%n more queued; Esc cancels all)", nullptr, int(loads_.size())).arg(job.path));
    std::erase_if(loadFutures_, [](const QFuture<void>& f) { return f.isFinished(); });
    auto state = std::make_shared<LoadState>();
    state->name = QFileInfo(job.path).fileName();
    state->path = job.path;
    loadState_ = state;
    settings_->setBusy(true);
    settings_->setProgress(tr("loading %1").arg(state->name), 0);
    if (!loadPoll_) {
        loadPoll_ = new QTimer(this);
        loadPoll_->setInterval(100);
        connect(loadPoll_, &QTimer::timeout, this, [this] {
            if (loadState_ && !loadState_->cancel.cancelled())
                settings_->setProgress(tr("loading %1").arg(loadState_->name),
                                       loadState_->fraction.load(std::memory_order_relaxed));
        });
    }
    loadPoll_->start();
    auto* w = new QFutureWatcher<LoadOutcome>(this);
    connect(w, &QFutureWatcher<LoadOutcome>::finished, this, [this, w, job, state] {
        w->deleteLater();
        if (state->abandoned) {   // cancelled: the window moved on at the click
            std::erase_if(loadFutures_, [](const QFuture<void>& f) { return f.isFinished(); });
            return;
        }
        LoadOutcome out = w->result();
        loadPoll_->stop();
        loadState_.reset();
        if (!runner_->busy()) {
            settings_->setBusy(false);
            settings_->setProgress(QString(), -1);
        }
        if (out.cancelled) {
            showStatus(tr("Loading %1 cancelled").arg(job.path), 8000);
            emit loadFailed(job.path, tr("cancelled"));
        } else if (!out.error.isEmpty()) {
            showStatus(tr("Cannot open %1").arg(job.path), 15000);
            emit loadFailed(job.path, out.error);
            showError(tr("Cannot open file"), out.error);
        } else if (out.session) {
            auto d = model_->add(std::move(out.rec), job.opts, QFileInfo(job.path).absoluteFilePath());
            d->from_session = true;
            d->session_settings = out.session->settingsText;
            d->storeResult(0, out.session->result, out.session->settings);
            d->status = tr("saved results (not recomputed)");
            runLabel_->setText(tr("reopened %1 (not recomputed)").arg(d->name));
            addRecent(d->path);
            if (!out.session->settingsWarning.isEmpty()) {
                showStatus(out.session->settingsWarning, 15000);
            } else {
                // The panel takes the file's settings (display units stay the user's), so the
                // reopened result is current and F5 re-runs exactly what the file was made with.
                AnalysisSettings s = out.session->settings;
                s.display = settings_->settings().display;
                settings_->setSettings(s);
                showStatus(tr("Reopened %1: %2 levels, analysed with %3 (settings panel set to these)")
                                             .arg(d->name).arg(d->result->levels.size()).arg(d->analysed_with.describe()), 8000);
            }
            if (!currentId_ || currentId_ != d->id) setCurrentDataset(d->id);
            emit datasetLoaded(d->id);
            model_->changed(d->id);
            compare_->refresh();
            if (model_->all().size() == 2) compare_->setPair(model_->all()[0]->id, model_->all()[1]->id);
        } else if (out.rec.channels.empty() || out.rec.samples() < 16) {
            const QString msg = tr("%1: no usable gyro channel (need at least 16 samples)").arg(job.path);
            emit loadFailed(job.path, msg);
            showError(tr("Cannot open recording"), msg);
        } else {
            auto d = model_->add(std::move(out.rec), job.opts, QFileInfo(job.path).absoluteFilePath());
            d->unread_accelerometers = out.unreadAccelerometers;
            addRecent(d->path);
            // What the reader said (rate from a comment, accelerometer columns not read) is
            // in the notes under the coefficient table and the dataset's tooltip; the status
            // bar names it first.
            const QStringList notes = recordingNotes(d->recording, d->unread_accelerometers);
            if (notes.isEmpty())
                showStatus(tr("Loaded %1 (%2 samples)").arg(d->name).arg(d->recording.samples()), 5000);
            else
                showStatus(tr("Loaded %1 (%2 samples): %3").arg(d->name).arg(d->recording.samples())
                               .arg(notes.join(QStringLiteral("; "))), 15000);
            if (!currentId_) setCurrentDataset(d->id);
            emit datasetLoaded(d->id);
            if (options_.autoRun) runner_->enqueue(d, settings_->settings());
            model_->changed(d->id);
            if (model_->all().size() == 2) compare_->setPair(model_->all()[0]->id, model_->all()[1]->id);
        }
        startNextLoad();
    });
    const std::string path = job.path.toStdString();
    const ReadOptions opts = job.opts;
    const LoadKind kind = job.kind;
    const std::string topic = job.topic.toStdString();
    const QString qpath = job.path;
    const auto future = QtConcurrent::run([path, opts, kind, topic, qpath, state] {
        LoadOutcome out;
        Progress progress;
        progress.cancel = &state->cancel;
        progress.report = [&state](std::string_view, double f) {
            state->fraction.store(f, std::memory_order_relaxed);
        };
        try {
            const bool session = kind == LoadKind::Session ||
                                 (kind == LoadKind::Hdf5 && isResultsFile(qpath, &progress));
            if (session) {
                out.session = std::make_shared<LoadedSession>(loadSession(qpath, &progress));
                out.rec = std::move(out.session->recording);
            } else if (kind == LoadKind::Bag) {
                out.rec = read_bag_recording(path, topic, opts);
                if (!opts.label.empty()) out.rec.label = opts.label;
            } else {
                out.rec = read_recording(path, opts, &progress);
                out.unreadAccelerometers = ImportDialog::unreadAccelerometers(qpath, opts);
            }
        } catch (const Cancelled&) {
            out.cancelled = true;
        } catch (const std::exception& e) {
            out.error = QString::fromUtf8(e.what());
        }
        return out;
    });
    loadFutures_.push_back(QFuture<void>(future));
    w->setFuture(future);
}

bool MainWindow::busy() const { return loading_ || !loads_.empty() || runner_->busy() || export_; }

void MainWindow::checkIdle() {
    if (!busy()) emit idle();
}

void MainWindow::addRecent(const QString& path) {
    if (!options_.persist) return;
    QSettings qs;
    QStringList r = qs.value(QStringLiteral("recent/files")).toStringList();
    r.removeAll(path);
    r.prepend(path);
    while (r.size() > 10) r.removeLast();
    qs.setValue(QStringLiteral("recent/files"), r);
    refreshRecent();
}

void MainWindow::refreshRecent() {
    recentMenu_->clear();
    QStringList r;
    if (options_.persist) r = QSettings().value(QStringLiteral("recent/files")).toStringList();
    int i = 1;
    for (const auto& p : r) {
        auto* a = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(i % 10).arg(QFileInfo(p).fileName()),
                                         this, [this, p] { openFiles({p}, false); });
        a->setToolTip(p);
        if (i <= 9) a->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(Qt::Key_0 + i)));
        ++i;
    }
    recentMenu_->setEnabled(!r.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    // Files are opened; text and web links are accepted too, so that the drop can say why they
    // cannot be.
    if (e->mimeData()->hasUrls() || e->mimeData()->hasText()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    // Files, bag folders and .gyroprint.h5 sessions.
    QStringList files, others;
    for (const auto& u : e->mimeData()->urls()) {
        if (u.isLocalFile()) files << u.toLocalFile();
        else others << u.toDisplayString();
    }
    if (!e->mimeData()->hasUrls() && e->mimeData()->hasText()) {
        QString t = e->mimeData()->text().simplified();
        if (t.size() > 120) t = t.left(120) + QChar(0x2026);
        others << tr("text \"%1\"").arg(t);
    }
    if (files.isEmpty() && others.isEmpty()) return;
    e->acceptProposedAction();
    // Open after the drop event returns (the import dialog is modal).
    QMetaObject::invokeMethod(this, [this, files, others] {
        if (!others.isEmpty()) {
            const QString msg = tr("Only local files can be dropped here; not a file: %1.\n%2")
                                    .arg(others.join(QStringLiteral(", ")), openableKinds());
            showStatus(tr("Cannot open a drop that is not a local file"), 15000);
            for (const auto& o : others) emit loadFailed(o, msg);
            showError(tr("Open"), msg);
        }
        if (!files.isEmpty()) openFiles(files, true);
    }, Qt::QueuedConnection);
}

// ---------------------------------------------------------------- analysis

AnalysisSettings MainWindow::analysisSettings() const { return settings_->settings(); }

DatasetPtr MainWindow::currentDataset() const { return model_->byId(currentId_); }

void MainWindow::setCurrentDataset(int id) {
    currentId_ = id;
    const int row = model_->rowOf(id);
    if (row >= 0 && datasetView_->currentIndex().row() != row) datasetView_->selectRow(row);
    settings_->setDataset(currentDataset());
    refreshAxisTabs();
    refreshViews();
    updateStatus();
}

void MainWindow::refreshAxisTabs() {
    auto d = currentDataset();
    const int n = d ? int(d->recording.channels.size()) : 0;
    axisUpdating_ = true;
    while (axisTabs_->count() > n) axisTabs_->removeTab(axisTabs_->count() - 1);
    while (axisTabs_->count() < n) axisTabs_->addTab(QString());
    const QColor done = palette().color(QPalette::WindowText);
    const QColor pending = palette().color(QPalette::Disabled, QPalette::WindowText);
    for (int i = 0; i < n; ++i) {
        const auto& c = d->recording.channels[i];
        const bool analysed = d->axisAnalysed(i);
        axisTabs_->setTabText(i, QString::fromStdString(c.name));
        axisTabs_->setTabTextColor(i, analysed ? done : pending);
        const auto un = unit_name(c.unit);
        axisTabs_->setTabToolTip(i, tr("%1 [%2] — %3").arg(QString::fromStdString(c.name),
                                                            QString::fromUtf8(un.data(), int(un.size())),
                                                            analysed ? tr("analysed") : tr("not analysed yet (F5, or Analyse all axes)")));
    }
    if (d && d->axis < n) axisTabs_->setCurrentIndex(d->axis);
    axisUpdating_ = false;
    axisBar_->setVisible(n > 1);
    if (d) allAxes_->setText(d->analysedAxes() >= n ? tr("Re-analyse all axes") : tr("Analyse all axes"));
}

void MainWindow::setAxis(int axis) {
    auto d = currentDataset();
    if (!d || axis < 0 || axis >= int(d->recording.channels.size())) return;
    if (axis != d->axis || (d->axisAnalysed(axis) && d->result != d->axis_results[axis])) {
        d->showAxis(axis);
        settings_->setAxis(axis);
        model_->changed(d->id);
        refreshAxisTabs();
        refreshViews();
        compare_->refresh();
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
    runner_->enqueueAxes(d, settings_->settings(), axes);
    model_->changed(d->id);
}

void MainWindow::runCurrent() {
    auto d = currentDataset();
    if (!d) {
        showStatus(tr("Open a recording first (Ctrl+O)"), 5000);
        return;
    }
    d->axis = settings_->axis();
    runner_->enqueue(d, settings_->settings());
    model_->changed(d->id);
}

void MainWindow::runAll() {
    for (const auto& d : model_->all()) runner_->enqueue(d, settings_->settings());
}

void MainWindow::cancelRun() {
    // Cancel stops everything in flight: the file being read, the files queued after it, and
    // the analyses. The window is idle when this returns, with the previous results as they
    // were; the workers stop in the background and what they return late is discarded.
    const bool wasLoading = loading_ || !loads_.empty();
    const bool wasRunning = runner_->busy();
    if (export_) export_->cancel();   // -> onExportFinished (status, idle) before it returns
    if (!wasLoading && !wasRunning) return;
    if (wasLoading) cancelLoads(true);
    if (wasRunning) runner_->cancelAll();   // emits cancelled and idle (-> settings idle, checkIdle)
    settings_->setBusy(false);
    settings_->setProgress(tr("cancelled"), -1);
    if (!wasRunning) checkIdle();
}

void MainWindow::onAnalysisFinished(int id) {
    model_->changed(id);
    auto d = model_->byId(id);
    if (d && d->result) {
        if (d->analysedAxes() > 1 && d->status.contains(QStringLiteral("axes")))
            runLabel_->setText(tr("last run: %1 — %2").arg(QString::fromStdString(d->recording.label), d->status));
        else
            runLabel_->setText(tr("last run: %1 in %2 s").arg(d->label()).arg(d->result->elapsed_s, 0, 'f', 2));
        showStatus(tr("%1 analysed: %2 levels, recommended denoising level %3")
                                     .arg(d->label()).arg(d->result->levels.size()).arg(d->result->recommended_level), 8000);
    }
    if (id == currentId_) {
        refreshAxisTabs();
        refreshViews();
    }
    compare_->refresh();
}

void MainWindow::setDisplayUnits() {
    if (options_.persist) { QSettings qs; settings_->settings().save(qs); }
    compare_->setDisplayUnits(settings_->settings().display);
    refreshViews();
}

void MainWindow::refreshViews() {
    auto d = currentDataset();
    const DisplayUnits u = settings_->settings().display;
    DatasetPtr r = d && d->result ? d : nullptr;
    if (r) {
        fingerprint_->setSurface(surfaceFromResult(*r->result, u), tr("%1 — EMDAV fingerprint").arg(r->label()));
        if (level_ >= int(r->result->levels.size())) level_ = -1;
    } else {
        fingerprint_->clear();
    }
    adev_->setTauLimits(settings_->settings().emdav.tau_min_s, settings_->settings().emdav.tau_max_s);
    adev_->setDataset(r, u);
    coeffs_->setDataset(r, u);
    imf_->setDataset(r, u);
    share_->setDataset(r);
    table_->setDataset(r);
    notes_->setDataset(d, u);   // the file's notes show before the analysis too
    const int lvl = level_;
    level_ = -2;
    selectLevel(lvl);
    setWindowTitle(d ? QStringLiteral("Gyroprint — %1").arg(d->name) : QStringLiteral("Gyroprint"));
}

void MainWindow::selectLevel(int level) {
    if (selecting_ || level == level_) return;
    selecting_ = true;
    level_ = level;
    fingerprint_->setHighlightedLevel(level);
    adev_->setHighlightedLevel(level);
    coeffs_->setHighlightedLevel(level);
    if (level >= 0) imf_->setHighlightedLevel(level);
    share_->setHighlightedLevel(level);
    table_->setHighlightedLevel(level);
    notes_->setLevel(level);
    compare_->setHighlightedLevel(level);
    if (level >= 0) {
        if (auto d = currentDataset(); d && d->result && level < int(d->result->levels.size())) {
            const auto& lv = d->result->levels[level];
            showStatus(tr("Level %1: mean frequency %2 Hz%3").arg(level).arg(formatValue(lv.mean_freq_hz, 3))
                                         .arg(lv.ridge_tau_s ? tr(", ridge at τ = %1 s").arg(formatValue(*lv.ridge_tau_s, 3)) : QString()), 6000);
        }
    }
    selecting_ = false;
    emit levelChanged(level);
}

void MainWindow::stepLevel(int delta) {
    auto d = currentDataset();
    if (!d || !d->result) return;
    const int n = int(d->result->levels.size());
    selectLevel(std::clamp(level_ < 0 ? 0 : level_ + delta, 0, n - 1));
}

void MainWindow::updateStatus() {
    auto d = currentDataset();
    fileText_ = d ? QStringLiteral("%1 — %2 Hz, %3 samples").arg(d->path).arg(d->recording.sample_rate_hz).arg(d->recording.samples())
                  : tr("no recording open (Ctrl+O, drag a file here, or File ▸ Open demo)");
    if (statusText_.isEmpty()) fileLabel_->setText(fileText_);
}

void MainWindow::showStatus(const QString& text, int timeoutMs) {
    statusText_ = text;
    fileLabel_->setText(text.isEmpty() ? fileText_ : text);
    if (timeoutMs > 0 && !text.isEmpty()) statusClear_->start(timeoutMs);
    else statusClear_->stop();
}

void MainWindow::showCompare(bool on) {
    if (tabs_->currentIndex() != (on ? 1 : 0)) {
        tabs_->setCurrentIndex(on ? 1 : 0);   // re-enters through currentChanged
        return;
    }
    // The comparison has its own ADEV chart and table: give it the room of the side panels.
    static const char* kHidden = "hiddenForCompare";
    for (auto* d : {adevDock_, coeffDock_, shareDock_, imfDock_, tableDock_}) {
        if (on) {
            if (!d->isHidden()) { d->setProperty(kHidden, true); d->hide(); }
        } else if (d->property(kHidden).toBool()) {
            d->setProperty(kHidden, false);
            d->show();
        }
    }
    if (!on) coeffDock_->raise();
}

bool MainWindow::compareShown() const { return tabs_->currentIndex() == 1; }

void MainWindow::compare(int idA, int idB) {
    compare_->setPair(idA, idB);
    showCompare(true);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (options_.persist) {
        showCompare(false);
        QSettings qs;
        qs.setValue(QStringLiteral("window/geometry"), saveGeometry());
        qs.setValue(QStringLiteral("window/state"), saveState());
        settings_->settings().save(qs);
    }
    if (export_) export_->cancel();
    cancelLoads(false);
    runner_->cancelAll();
    QMainWindow::closeEvent(e);
}

void MainWindow::changeEvent(QEvent* e) {
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::ThemeChange) {
        QMetaObject::invokeMethod(this, [this] { refreshViews(); compare_->refresh(); }, Qt::QueuedConnection);
    }
    QMainWindow::changeEvent(e);
}

// ---------------------------------------------------------------- exports

QImage MainWindow::renderWindow() {
    QImage img = grab().toImage();
    QPainter p(&img);
    for (auto* pane : findChildren<FingerprintPane*>()) {
        QWidget* gl = pane->glWidget();
        if (!gl || !gl->isVisible() || gl->width() < 2 || gl->height() < 2) continue;
        const QRect r(gl->mapTo(this, QPoint(0, 0)), gl->size());
        const qreal dpr = img.devicePixelRatio();
        QImage sub = pane->renderImage(gl->size() * dpr);
        if (!sub.isNull()) p.drawImage(r, sub);
    }
    p.end();
    return img;
}

QStringList MainWindow::panelNames() {
    return {QStringLiteral("fingerprint"), QStringLiteral("adev"), QStringLiteral("coefficients"),
            QStringLiteral("share"), QStringLiteral("imfs"), QStringLiteral("table"),
            QStringLiteral("difference"), QStringLiteral("report"), QStringLiteral("report2")};
}

void MainWindow::showPanel(const QString& name) {
    const bool diff = name == QLatin1String("difference");
    showCompare(diff);
    QDockWidget* dock = name == QLatin1String("adev") ? adevDock_ : name == QLatin1String("coefficients") ? coeffDock_
                      : name == QLatin1String("share") ? shareDock_ : name == QLatin1String("imfs") ? imfDock_
                      : name == QLatin1String("table") ? tableDock_ : nullptr;
    if (dock) {
        dock->show();
        dock->raise();
    }
}

QImage MainWindow::renderPanel(const QString& name, QSize size, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return QImage();
    };
    auto d = currentDataset();
    const bool diff = name == QLatin1String("difference");
    if (!diff && (!d || !d->result)) return fail(tr("no analysis result to show"));
    if (name == QLatin1String("fingerprint")) {
        if (!fingerprint_->hasSurface()) return fail(tr("no fingerprint surface"));
        return fingerprint_->renderImage(size);
    }
    if (diff) {
        const auto [ia, ib] = compare_->pair();
        if (ia == ib || !compare_->ready() || !compare_->paneDiff()->hasSurface())
            return fail(tr("the difference surface needs two analysed datasets (--demo or two files)"));
        return compare_->paneDiff()->renderImage(size);
    }
    if (name == QLatin1String("adev")) return adev_->renderImage(size);
    if (name == QLatin1String("coefficients")) return coeffs_->renderImage(size);
    if (name == QLatin1String("share")) return share_->renderImage(size);
    if (name == QLatin1String("imfs")) return imf_->renderImage(size);
    if (name == QLatin1String("report") || name == QLatin1String("report2")) {
        // The A4 page as large as fits into the size, centred on white.
        const int pw = std::min(size.width(), int(size.height() * Report::kPageW / Report::kPageH));
        const QImage page = reportPreview(name == QLatin1String("report") ? 0 : 1, pw);
        if (page.isNull()) return fail(tr("the report could not be rendered"));
        QImage img(size, QImage::Format_ARGB32);
        img.fill(Qt::white);
        QPainter p(&img);
        p.drawImage(QPoint((size.width() - page.width()) / 2, (size.height() - page.height()) / 2), page);
        p.setPen(QColor(190, 195, 205));
        p.drawRect(QRect(QPoint((size.width() - page.width()) / 2, (size.height() - page.height()) / 2), page.size()).adjusted(0, 0, -1, -1));
        return img;
    }
    if (name == QLatin1String("table")) {
        // The table widget laid out at the requested size / 1.5, rendered at 1.5x (so the text is
        // as legible as the charts' at that size), then back in its dock.
        constexpr qreal zoom = 1.5;
        // The table and its notes (the dock's content).
        const QSize keep = tablePanel_->size();
        const QSize logical(int(size.width() / zoom), int(size.height() / zoom));
        tablePanel_->resize(logical);
        tablePanel_->layout()->activate();
        table_->resizeColumnsToContents();
        QImage img(size, QImage::Format_ARGB32);
        img.fill(table_->palette().color(QPalette::Base));
        {
            QPainter p(&img);
            p.setRenderHint(QPainter::TextAntialiasing);
            p.scale(zoom, zoom);
            tablePanel_->render(&p);
        }
        tablePanel_->resize(keep);
        tablePanel_->layout()->activate();
        return img;
    }
    return fail(tr("unknown panel '%1'").arg(name));
}

void MainWindow::rebuildCharts() {
    auto d = currentDataset();
    const DisplayUnits u = settings_->settings().display;
    DatasetPtr r = d && d->result ? d : nullptr;
    adev_->setTauLimits(settings_->settings().emdav.tau_min_s, settings_->settings().emdav.tau_max_s);
    adev_->setDataset(r, u);
    coeffs_->setDataset(r, u);
    imf_->setDataset(r, u);
    share_->setDataset(r);
    compare_->refresh();
    const int lvl = level_;
    level_ = -2;
    selectLevel(lvl);
}

void MainWindow::withPrintStyle(const std::function<void()>& render) {
    if (!isDarkPalette()) {
        render();
        return;
    }
    {
        PrintStyle light;   // the charts are rebuilt light for the export ...
        rebuildCharts();
        render();
    }
    rebuildCharts();        // ... and dark again for the screen
}

// ---------------------------------------------------------------- exports
// Each export is built as an ExportJob (export/export_job.hpp): the widgets render on the GUI
// thread in short steps, the 3D view renders a snapshot offscreen on a worker, and data, PNG
// encoding and writing happen on the worker from a copy of the dataset. The exportX() calls
// run the same job at once; the Export menu starts it in the background (startExport).

QString MainWindow::exportFingerprintPng(const QString& path, QSize size) {
    return runExportNow(QStringLiteral("fingerprint"), path, size, 0);
}

static QString chartKind(MainWindow::Chart which) {
    switch (which) {
    case MainWindow::Chart::Adev: return QStringLiteral("adev");
    case MainWindow::Chart::Coefficients: return QStringLiteral("coefficients-png");
    case MainWindow::Chart::Imf: return QStringLiteral("imf-png");
    case MainWindow::Chart::NoiseShare: return QStringLiteral("share-png");
    case MainWindow::Chart::CompareAdev: return QStringLiteral("compare-png");
    }
    return {};
}

QString MainWindow::exportChartPng(Chart which, const QString& path, QSize size) {
    return runExportNow(chartKind(which), path, size, 0);
}

QString MainWindow::exportAvMatrix(const QString& path) { return runExportNow(QStringLiteral("av"), path, {}, 0); }
QString MainWindow::exportCoefficients(const QString& path) { return runExportNow(QStringLiteral("coefficients"), path, {}, 0); }
QString MainWindow::exportImfs(const QString& path) { return runExportNow(QStringLiteral("imfs"), path, {}, 0); }
QString MainWindow::exportDenoised(const QString& path, int fromLevel) {
    return runExportNow(QStringLiteral("denoised"), path, {}, fromLevel);
}

QString MainWindow::exportNow(const QString& kind, const QString& path, QSize size, int fromLevel) {
    if (fromLevel < 0) {
        const auto d = currentDataset();
        fromLevel = d && d->result ? d->result->recommended_level : 0;
    }
    return runExportNow(kind, path, size, fromLevel);
}

static QString needResult(const DatasetPtr& d) {
    return d && d->result ? QString() : QObject::tr("no analysis result to export: run the analysis first");
}

QString MainWindow::runExportNow(const QString& kind, const QString& path, QSize size, int fromLevel) {
    QString err;
    auto job = buildExport(kind, path, size, fromLevel, &err);
    return job ? job->runNow() : err;
}

// The Export menu's exports: kind (startExport) and what the user is told it is.
static const std::pair<const char*, const char*> kExports[] = {
    {"fingerprint", QT_TR_NOOP("fingerprint PNG")},
    {"adev", QT_TR_NOOP("Allan deviation chart PNG")},
    {"coefficients-png", QT_TR_NOOP("coefficient charts PNG")},
    {"imf-png", QT_TR_NOOP("IMF chart PNG")},
    {"share-png", QT_TR_NOOP("noise share chart PNG")},
    {"compare-png", QT_TR_NOOP("comparison chart PNG")},
    {"av", QT_TR_NOOP("AV matrix CSV")},
    {"coefficients", QT_TR_NOOP("coefficients CSV")},
    {"imfs", QT_TR_NOOP("IMFs CSV")},
    {"denoised", QT_TR_NOOP("denoised signal")},
    {"report", QT_TR_NOOP("report PNG")},
    {"kalibr", QT_TR_NOOP("Kalibr imu.yaml")},
    {"pdf", QT_TR_NOOP("PDF report")},
    {"compare-pdf", QT_TR_NOOP("comparison PDF report")},
    {"results", QT_TR_NOOP("results file")}};

QStringList MainWindow::exportKinds() {
    QStringList out;
    for (const auto& [kind, name] : kExports) out << QLatin1String(kind);
    return out;
}

static QString exportName(const QString& kind) {
    for (const auto& [k, name] : kExports)
        if (kind == QLatin1String(k)) return QObject::tr(name);
    return kind;
}

static std::unique_ptr<DatasetReport> datasetReport(const DatasetPtr& d, FingerprintPane* fp, AdevChart* adev,
                                             CoefficientCharts* coeffs);
static std::unique_ptr<ComparisonReport> comparisonReport(CompareView* c, DatasetModel* model, DisplayUnits u, int level);

// A report whose images were rendered ahead: the sources look the finished images up (by source
// and size, in the order the dry run asked for them), so the pages can be painted on a worker.
static void useRendered(Report& r, const std::vector<ImageRequest>& requests,
                        const std::shared_ptr<std::vector<QImage>>& images) {
    const auto sources = r.sources();
    for (std::size_t i = 0; i < sources.size(); ++i) {
        if (!*sources[i]) continue;
        *sources[i] = [requests, images, i](QSize size) {
            for (std::size_t k = 0; k < requests.size(); ++k)
                if (requests[k].source == int(i) && requests[k].size == size) return (*images)[k];
            return QImage();
        };
    }
}

std::shared_ptr<ExportJob> MainWindow::buildExport(const QString& kind, const QString& path, QSize size,
                                                   int fromLevel, QString* error) {
    using W = ExportJob::Where;
    auto fail = [error](const QString& e) { *error = e; return std::shared_ptr<ExportJob>(); };
    if (!exportKinds().contains(kind)) return fail(tr("unknown export \"%1\"").arg(kind));
    auto job = std::make_shared<ExportJob>(exportName(kind), path);
    // One-file exports write a staging file that the job renames to `path` when all went well
    // (results: one file per axis, each written atomically by the core).
    const QString out = kind == QLatin1String("results") ? path : job->staged();
    const bool comparison = kind == QLatin1String("compare-png") || kind == QLatin1String("compare-pdf");
    const DatasetPtr d = currentDataset();
    if (comparison && !compare_->ready()) return fail(tr("the comparison needs two analysed datasets (Compare tab)"));
    if (!comparison) {
        if (kind == QLatin1String("fingerprint") && !fingerprint_->hasSurface())
            return fail(tr("no fingerprint to export: run an analysis first"));
        if (auto e = needResult(d); !e.isEmpty()) return fail(e);
    }
    // Workers read a copy, so a rerun or a closed dataset cannot change what they write; the GUI
    // steps render widgets, which must still show what the export started from. Only the
    // exports whose workers read the dataset copy it (the recording's samples included).
    static const QStringList kReadsDataset{QStringLiteral("av"), QStringLiteral("coefficients"), QStringLiteral("imfs"),
                                           QStringLiteral("kalibr"), QStringLiteral("denoised"), QStringLiteral("results"),
                                           QStringLiteral("pdf")};
    const auto snap = d && kReadsDataset.contains(kind) ? std::make_shared<Dataset>(*d) : nullptr;
    const std::shared_ptr<const EmdavResult> shownResult = d ? d->result : nullptr;
    const auto shownPair = compare_->pair();
    auto unchanged = [this, comparison, id = d ? d->id : -1, shownResult, shownPair]() -> QString {
        if (comparison) return compare_->ready() && compare_->pair() == shownPair
                                   ? QString() : tr("the comparison changed during the export; export again");
        const auto c = currentDataset();
        return c && c->id == id && c->result == shownResult
                   ? QString() : tr("the dataset shown changed during the export; export again");
    };
    auto image = std::make_shared<QImage>();
    auto writeImage = [image, out](const CancelToken& c) { return writePng(*image, out, &c); };

    if (kind == QLatin1String("fingerprint")) {
        if (auto render = fingerprint_->detachedRenderer()) {
            job->add(W::Worker, tr("rendering the 3D view"), [image, render, size](const CancelToken&) {
                *image = render(size);
                return QString();
            });
            // Offscreen GL can fail on some drivers (blank image): the widget's framebuffer then.
            job->add(W::Gui, tr("checking the image"), [this, image, size, unchanged](const CancelToken&) {
                if (imageVariance(*image) >= 1e-6) return QString();
                if (auto e = unchanged(); !e.isEmpty()) return e;
                *image = fingerprint_->renderImage(size);
                return QString();
            });
        } else {
            job->add(W::Gui, tr("rendering the fingerprint"), [this, image, size](const CancelToken&) {
                *image = fingerprint_->renderImage(size);
                return QString();
            });
        }
        job->add(W::Worker, tr("writing PNG"), writeImage);
        return job;
    }
    for (const Chart which : {Chart::Adev, Chart::Coefficients, Chart::Imf, Chart::NoiseShare, Chart::CompareAdev}) {
        if (kind != chartKind(which)) continue;
        job->add(W::Gui, tr("rendering the chart"), [this, which, image, size, unchanged](const CancelToken&) {
            if (auto e = unchanged(); !e.isEmpty()) return e;
            withPrintStyle([&] {
                switch (which) {
                case Chart::Adev: *image = adev_->renderImage(size); break;
                case Chart::Coefficients: *image = coeffs_->renderImage(size); break;
                case Chart::Imf: *image = imf_->renderImage(size); break;
                case Chart::NoiseShare: *image = share_->renderImage(size); break;
                case Chart::CompareAdev: *image = compare_->adev()->renderImage(size); break;
                }
            });
            return QString();
        });
        job->add(W::Worker, tr("writing PNG"), writeImage);
        return job;
    }
    auto text = [job, out](QString label, std::function<QByteArray(const CancelToken&)> make) {
        job->add(W::Worker, std::move(label), [out, make = std::move(make)](const CancelToken& c) {
            const QByteArray content = make(c);
            return writeTextFile(out, content, &c);
        });
        return job;
    };
    if (kind == QLatin1String("av")) return text(tr("writing CSV"), [snap](const CancelToken&) { return avMatrixCsv(*snap); });
    if (kind == QLatin1String("coefficients"))
        return text(tr("writing CSV"), [snap](const CancelToken&) { return coefficientsCsv(*snap); });
    if (kind == QLatin1String("imfs")) {
        job->add(W::Worker, tr("writing CSV"), [snap, out](const CancelToken& c) { return writeImfsCsv(*snap, out, &c); });
        return job;
    }
    if (kind == QLatin1String("kalibr")) return text(tr("writing YAML"), [snap](const CancelToken&) { return kalibrYaml(*snap); });
    if (kind == QLatin1String("denoised")) {
        job->add(W::Worker, tr("writing"), [snap, fromLevel, out](const CancelToken& c) {
            return writeDenoised(*snap, fromLevel, out, &c);
        });
        return job;
    }
    if (kind == QLatin1String("results")) {
        // One file per analysed axis (allAxesPaths), each atomic: a cancel or a failure between
        // axes keeps the files already written, and says which.
        const QStringList paths = allAxesPaths(path);
        std::vector<int> axes;
        if (paths.size() == 1) axes.push_back(-1);
        else for (int a = 0; a < int(snap->recording.channels.size()); ++a) if (snap->axisAnalysed(a)) axes.push_back(a);
        ExportJob* j = job.get();   // the steps are the job's: it outlives them
        for (std::size_t i = 0; i < axes.size(); ++i) {
            const int axis = axes[i];
            const QString axisName = axis >= 0 ? QString::fromStdString(snap->recording.channels[std::size_t(axis)].name) : QString();
            job->add(W::Worker, axis >= 0 ? tr("saving axis %1").arg(axisName) : tr("saving"),
                     [snap, p = paths[int(i)], axis, axisName, j](const CancelToken& c) {
                         const QString err = saveSession(*snap, p, axis, &c);
                         if (err.isEmpty()) j->noteWritten(p);
                         return err.isEmpty() || axis < 0 ? err : tr("%1 (axis %2): %3").arg(p, axisName, err);
                     });
        }
        job->add(W::Gui, tr("done"), [this, j](const CancelToken&) {
            for (const auto& p : j->written()) addRecent(QFileInfo(p).absoluteFilePath());
            return QString();
        });
        job->summary = [j, path](ExportJob::Outcome o) {
            const QStringList written = j->written();
            const QStringList names = QStringList(written).replaceInStrings(QRegularExpression(QStringLiteral("^.*/")), QString());
            if (o == ExportJob::Outcome::Done)
                return written.size() > 1 ? tr("Saved %1 axes: %2 (reopen them with File ▸ Open)").arg(written.size()).arg(names.join(QStringLiteral(", ")))
                                          : tr("Saved %1 (reopen it with File ▸ Open)").arg(path);
            const QString what = o == ExportJob::Outcome::Cancelled ? tr("Save cancelled") : tr("Save failed");
            return names.isEmpty() ? tr("%1: nothing was written").arg(what)
                                   : tr("%1 after writing %2").arg(what, names.join(QStringLiteral(", ")));
        };
        return job;
    }
    if (kind == QLatin1String("report")) {
        if (!size.isValid() || size.isEmpty()) size = QSize(2000, 1414);
        const QSize fpSize = reportFingerprintSize(size);
        auto fp = std::make_shared<QImage>();
        if (auto render = fingerprint_->detachedRenderer())
            job->add(W::Worker, tr("rendering the 3D view"), [fp, render, fpSize](const CancelToken&) {
                *fp = render(fpSize);
                return QString();
            });
        job->add(W::Gui, tr("composing the page"), [this, fp, image, size, unchanged](const CancelToken&) {
            if (auto e = unchanged(); !e.isEmpty()) return e;
            withPrintStyle([&] { *image = composeReportPage(size, fp->isNull() ? nullptr : fp.get()); });
            return QString();
        });
        job->add(W::Worker, tr("writing PNG"), writeImage);
        return job;
    }
    // PDF reports: a dry run finds every image the pages ask for; each is rendered where it can
    // be (3D views on the worker, charts on the GUI thread, one step each), then the worker
    // paints and writes the PDF from those images.
    std::shared_ptr<Report> report;
    std::vector<bool> detached;   // per source: rendered on the worker
    if (kind == QLatin1String("pdf")) {
        std::shared_ptr<DatasetReport> r = datasetReport(d, fingerprint_, adev_, coeffs_);
        r->dataset = snap;
        auto render = fingerprint_->detachedRenderer();   // one snapshot of the view
        if (render) r->fingerprint = render;
        detached = {bool(render), false, false};
        report = r;
    } else {
        std::shared_ptr<ComparisonReport> r = comparisonReport(compare_, model_, settings_->settings().display, level_);
        if (!r->a || !r->b) return fail(tr("the comparison needs two analysed datasets (Compare tab)"));
        r->a = std::make_shared<Dataset>(*r->a);
        r->b = std::make_shared<Dataset>(*r->b);
        const FingerprintPane* panes[3] = {compare_->paneA(), compare_->paneB(), compare_->paneDiff()};
        ImageSource* targets[3] = {&r->fingerprintA, &r->fingerprintB, &r->difference};
        for (int i = 0; i < 3; ++i) {
            auto render = panes[i]->detachedRenderer();
            if (render) *targets[i] = render;
            detached.push_back(bool(render));
        }
        detached.push_back(false);
        report = r;
    }
    const auto requests = imageRequests(*report);
    auto images = std::make_shared<std::vector<QImage>>(requests.size());
    const auto sources = report->sources();
    for (std::size_t k = 0; k < requests.size(); ++k) {
        const ImageRequest rq = requests[k];
        const ImageSource src = *sources[std::size_t(rq.source)];
        if (detached[std::size_t(rq.source)]) {
            job->add(W::Worker, tr("rendering a 3D view"), [src, rq, images, k](const CancelToken&) {
                (*images)[k] = src(rq.size);
                return QString();
            });
        } else {
            job->add(W::Gui, tr("rendering a chart"), [this, src, rq, images, k, unchanged](const CancelToken&) {
                if (auto e = unchanged(); !e.isEmpty()) return e;
                withPrintStyle([&] { (*images)[k] = src(rq.size); });
                return QString();
            });
        }
    }
    useRendered(*report, requests, images);
    job->add(W::Worker, tr("writing PDF"), [report, out](const CancelToken& c) { return writePdfReport(*report, out, &c); });
    return job;
}

bool MainWindow::exporting() const { return export_ != nullptr; }

bool MainWindow::startExport(const QString& kind, const QString& path, QSize size, int fromLevel) {
    pruneExports();
    if (export_) {
        showError(tr("Export"), tr("The %1 export is still running; wait for it or cancel it (Esc).").arg(export_->what()));
        return false;
    }
    QString err;
    auto job = buildExport(kind, path, size, fromLevel, &err);
    if (!job) {
        showError(tr("Export failed"), err);
        emit exportFinished(path, err);
        return false;
    }
    export_ = job;
    ExportJob* j = job.get();
    settings_->setBusy(true);
    settings_->setProgress(tr("exporting %1").arg(j->what()), 0);
    connect(j, &ExportJob::stepStarted, this, [this, j](const QString& label, double f) {
        if (export_.get() == j) settings_->setProgress(tr("exporting %1: %2").arg(j->what(), label), f);
    });
    connect(j, &ExportJob::finished, this, [this, j](ExportJob::Outcome o, const QString& e) { onExportFinished(j, o, e); });
    connect(j, &ExportJob::workerEnded, this, [this] { QTimer::singleShot(0, this, [this] { pruneExports(); }); });
    j->start();
    return true;
}

void MainWindow::onExportFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error) {
    // The job is still on the stack (this runs inside its signal): keep it alive until later.
    if (export_.get() == job) endedExports_.push_back(std::move(export_));
    export_.reset();
    QTimer::singleShot(0, this, [this] { pruneExports(); });
    if (!loading_ && loads_.empty() && !runner_->busy()) settings_->setBusy(false);
    const QString path = job->path();
    const QString summary = job->summary ? job->summary(outcome) : QString();
    switch (outcome) {
    case ExportJob::Outcome::Done:
        showStatus(summary.isEmpty() ? tr("Exported %1").arg(path) : summary, 8000);
        emit exportFinished(path, QString());
        break;
    case ExportJob::Outcome::Cancelled:
        settings_->setProgress(tr("cancelled"), -1);
        showStatus(summary.isEmpty() ? tr("Export of the %1 cancelled: %2 was not written").arg(job->what(), path) : summary, 8000);
        emit exportFinished(path, tr("cancelled"));
        break;
    case ExportJob::Outcome::Failed:
        showStatus(summary.isEmpty() ? tr("Export failed: %1").arg(error) : summary + QStringLiteral(": ") + error, 15000);
        emit exportFinished(path, error);
        showError(job->what() == exportName(QStringLiteral("results")) ? tr("Save failed") : tr("Export failed"), error);
        break;
    }
    checkIdle();
}

void MainWindow::pruneExports() {
    std::erase_if(endedExports_, [](const std::shared_ptr<ExportJob>& j) { return !j->workerRunning(); });
}

QImage MainWindow::composeReport(QSize size) {
    QImage img;
    withPrintStyle([&] { img = composeReportPage(size); });
    return img;
}

QSize MainWindow::reportFingerprintSize(QSize page) {
    const double W = page.width(), H = page.height();
    const double m = W * 0.02;
    return QSize(int((W - 3 * m) * 0.5), int(H * 0.5));
}

QImage MainWindow::composeReportPage(QSize size, const QImage* fingerprint) {
    auto d = currentDataset();
    QImage img(size, QImage::Format_ARGB32);
    img.fill(Qt::white);
    if (!d || !d->result) return img;
    const auto& r = *d->result;
    const DisplayUnits u = settings_->settings().display;
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    const double W = size.width(), H = size.height();
    const double m = W * 0.02;
    QFont title = font();
    title.setPixelSize(int(H * 0.03));
    title.setBold(true);
    p.setFont(title);
    p.setPen(Qt::black);
    p.drawText(QRectF(m, m * 0.5, W - 2 * m, H * 0.045), Qt::AlignLeft | Qt::AlignVCenter,
               tr("Gyroprint report — %1").arg(d->label()));
    QFont body = font();
    body.setPixelSize(int(H * 0.0135));
    p.setFont(body);
    const QString info = tr("File: %1    Sensor: %2    Axis: %3\nRate: %4 Hz    Duration: %5 s    Samples: %6\n"
                            "Analysis: %7    Levels: %8    Recommended denoising level: %9 (%10)    Run time: %11 s")
        .arg(d->path, QString::fromStdString(d->recording.label),
             d->analysed_axis >= 0 && d->analysed_axis < int(d->recording.channels.size())
                 ? QString::fromStdString(d->recording.channels[d->analysed_axis].name) : QString())
        .arg(d->recording.sample_rate_hz).arg(d->recording.duration_s(), 0, 'f', 1).arg(d->recording.samples())
        .arg(d->analysed_with.describe()).arg(r.levels.size()).arg(r.recommended_level)
        .arg(QString::fromStdString(r.recommendation_criterion)).arg(r.elapsed_s, 0, 'f', 2);
    const double infoTop = m * 0.5 + H * 0.05;
    p.drawText(QRectF(m, infoTop, W - 2 * m, H * 0.07), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, info);
    const double top = infoTop + H * 0.08;
    const double imgH = H * 0.5;
    const QSize fpSize = reportFingerprintSize(size);
    QImage fp = fingerprint ? *fingerprint : fingerprint_->hasSurface() ? fingerprint_->renderImage(fpSize) : QImage();
    if (!fp.isNull()) p.drawImage(QRectF(m, top, fpSize.width(), fpSize.height()), fp);
    QImage ad = adev_->renderImage(fpSize);
    p.drawImage(QRectF(2 * m + fpSize.width(), top, fpSize.width(), fpSize.height()), ad);
    // Coefficient table (IEEE units).
    const double tTop = top + imgH + m * 0.5;
    const int rows = int(r.levels.size()) + 1;
    const double rowH = std::min((H - tTop - m) / rows, H * 0.025);
    QFont tf = font();
    tf.setPixelSize(int(rowH * 0.62));
    p.setFont(tf);
    QStringList heads{tr("Level"), tr("f mean [Hz]")};
    for (int t = 0; t < kTermCount; ++t) heads << QStringLiteral("%1 [%2]").arg(termSymbol(Term(t)), termUnit(Term(t), u));
    const double colW = (W - 2 * m) / heads.size();
    for (int row = 0; row < rows; ++row) {
        const double y = tTop + row * rowH;
        if (row == 0) p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(225, 230, 240));
        else if (row - 1 == r.recommended_level) p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(255, 243, 205));
        else if (row % 2 == 0) p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(245, 245, 245));
        for (int c = 0; c < heads.size(); ++c) {
            QString text;
            if (row == 0) text = heads[c];
            else {
                const auto& lv = r.levels[row - 1];
                if (c == 0) text = row == 1 ? tr("0 (AV)") : QString::number(row - 1);
                else if (c == 1) text = formatValue(lv.mean_freq_hz, 4);
                else {
                    text = valueOrBound(lv.coefficients, Term(c - 2), u);
                }
            }
            p.drawText(QRectF(m + c * colW + 4, y, colW - 8, rowH), (c < 1 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter, text);
        }
    }
    p.setPen(QColor(120, 120, 120));
    p.drawText(QRectF(m, H - m * 0.9, W - 2 * m, m * 0.8), Qt::AlignRight | Qt::AlignVCenter,
               tr("Gyroprint %1 — highlighted row: recommended denoising level").arg(QStringLiteral(GYROPRINT_VERSION)));
    p.end();
    return img;
}

QString MainWindow::exportReport(const QString& path, QSize size) {
    return runExportNow(QStringLiteral("report"), path, size, 0);
}

QString MainWindow::saveResults(const QString& path) {
    auto d = currentDataset();
    if (auto e = needResult(d); !e.isEmpty()) return e;
    return saveSession(*d, path);
}

QStringList MainWindow::allAxesPaths(const QString& path) const {
    auto d = currentDataset();
    if (!d || !d->result) return {};
    QStringList out;
    if (d->recording.channels.size() > 1 && d->analysedAxes() > 1 && !d->from_session) {
        for (int a = 0; a < int(d->recording.channels.size()); ++a)
            if (d->axisAnalysed(a)) out << axisSessionPath(path, QString::fromStdString(d->recording.channels[a].name));
    } else {
        out << path;
    }
    return out;
}

QString MainWindow::saveAllAxes(const QString& path, QStringList* written) {
    QString err;
    auto job = buildExport(QStringLiteral("results"), path, {}, 0, &err);
    if (!job) return err;
    err = job->runNow();
    if (written) *written << job->written();
    return err;
}

QString MainWindow::exportKalibr(const QString& path) { return runExportNow(QStringLiteral("kalibr"), path, {}, 0); }

static std::unique_ptr<DatasetReport> datasetReport(const DatasetPtr& d, FingerprintPane* fp, AdevChart* adev,
                                             CoefficientCharts* coeffs) {
    auto r = std::make_unique<DatasetReport>();
    r->dataset = d;
    r->fingerprint = [fp](QSize s) { return fp->hasSurface() ? fp->renderImage(s) : QImage(); };
    r->adev = [adev](QSize s) { return adev->renderImage(s); };
    r->coefficients = [coeffs](QSize s) { return coeffs->renderImage(s); };
    return r;
}

static std::unique_ptr<ComparisonReport> comparisonReport(CompareView* c, DatasetModel* model, DisplayUnits u, int level) {
    auto r = std::make_unique<ComparisonReport>();
    auto [ia, ib] = c->pair();
    r->a = model->byId(ia);
    r->b = model->byId(ib);
    r->units = u;
    r->level = level;
    auto pane = [](FingerprintPane* p) { return [p](QSize s) { return p->hasSurface() ? p->renderImage(s) : QImage(); }; };
    r->fingerprintA = pane(c->paneA());
    r->fingerprintB = pane(c->paneB());
    r->difference = pane(c->paneDiff());
    r->adev = [c](QSize s) { return c->adev()->renderImage(s); };
    return r;
}

QString MainWindow::exportPdfReport(const QString& path) { return runExportNow(QStringLiteral("pdf"), path, {}, 0); }

QString MainWindow::exportComparisonPdf(const QString& path) {
    return runExportNow(QStringLiteral("compare-pdf"), path, {}, 0);
}

QImage MainWindow::reportPreview(int page, int width, bool comparison) {
    QImage img;
    withPrintStyle([&] { img = reportPage(page, width, comparison); });
    return img;
}

QImage MainWindow::reportPage(int page, int width, bool comparison) {
    if (comparison) {
        if (!compare_->ready()) return {};
        return renderReportPage(*comparisonReport(compare_, model_, settings_->settings().display, level_), page, width);
    }
    auto d = currentDataset();
    if (!d || !d->result) return {};
    return renderReportPage(*datasetReport(d, fingerprint_, adev_, coeffs_), page, width);
}

void MainWindow::saveDialog() {
    auto d = currentDataset();
    if (!d || !d->result) {
        showError(tr("Save results"), tr("Run an analysis first (F5)."));
        return;
    }
    QSettings qs;
    const QString dir = qs.value(QStringLiteral("export/dir"), QDir::homePath()).toString();
    QString base = QFileInfo(d->path).fileName();
    for (const char* suf : {".gyroprint.h5", ".h5", ".hdf5", ".csv", ".txt", ".tsv", ".dat", ".db3", ".mcap"})
        if (base.endsWith(QLatin1String(suf), Qt::CaseInsensitive)) { base.chop(int(qstrlen(suf))); break; }
    // Several analysed axes: one file per axis, NAME_AXIS.gyroprint.h5 (the name asked for is
    // the common part); one axis: that axis' file.
    const int axis = d->analysed_axis;
    const bool several = allAxesPaths(QStringLiteral("x.gyroprint.h5")).size() > 1;
    if (d->recording.channels.size() > 1 && axis >= 0 && !d->from_session && !several)
        base += QLatin1Char('_') + QString::fromStdString(d->recording.channels[axis].name);
    QString path = QFileDialog::getSaveFileName(this, several ? tr("Save results of every analysed axis") : tr("Save results"),
                                                dir + QLatin1Char('/') + base + QStringLiteral(".gyroprint.h5"),
                                                tr("Gyroprint results (*.gyroprint.h5)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1String(".h5"), Qt::CaseInsensitive)) path += QStringLiteral(".gyroprint.h5");
    if (options_.persist) qs.setValue(QStringLiteral("export/dir"), QFileInfo(path).absolutePath());
    const QStringList paths = allAxesPaths(path);
    QStringList existing;
    for (const auto& p : paths)
        if (p != path && QFileInfo::exists(p)) existing << QFileInfo(p).fileName();
    if (!existing.isEmpty() && !suppressDialogs_ &&
        QMessageBox::question(this, tr("Save results"), tr("Replace %1?").arg(existing.join(QStringLiteral(", ")))) != QMessageBox::Yes)
        return;
    startExport(QStringLiteral("results"), path);   // in the background; Esc cancels it
}

bool MainWindow::askSize(QSize& size, const QString& title) {
    QDialog dlg(this);
    dlg.setWindowTitle(title);
    auto* form = new QFormLayout(&dlg);
    auto* w = new QSpinBox(&dlg);
    auto* h = new QSpinBox(&dlg);
    for (auto* s : {w, h}) { s->setRange(64, 16384); s->setSuffix(QStringLiteral(" px")); }
    w->setValue(size.width());
    h->setValue(size.height());
    form->addRow(tr("Width:"), w);
    form->addRow(tr("Height:"), h);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    form->addRow(bb);
    if (dlg.exec() != QDialog::Accepted) return false;
    size = QSize(w->value(), h->value());
    return true;
}

void MainWindow::exportDialog(const QString& kind) {
    auto d = currentDataset();
    const bool comparison = kind == QLatin1String("compare-png") || kind == QLatin1String("compare-pdf");
    if (!comparison && (!d || !d->result)) {
        showError(tr("Export"), tr("Run an analysis first (F5)."));
        return;
    }
    const QString base = d && !comparison ? QFileInfo(d->path).completeBaseName() : QStringLiteral("comparison");
    QSettings qs;
    const QString dir = qs.value(QStringLiteral("export/dir"), QDir::homePath()).toString();
    const bool png = kind.endsWith(QLatin1String("png")) || kind == QLatin1String("fingerprint") ||
                     kind == QLatin1String("adev") || kind == QLatin1String("report");
    const bool pdf = kind.endsWith(QLatin1String("pdf"));
    const bool yaml = kind == QLatin1String("kalibr");
    QString suggested = dir + QLatin1Char('/') + base + QLatin1Char('_') + kind +
                        (png ? QStringLiteral(".png") : pdf ? QStringLiteral(".pdf") : yaml ? QStringLiteral(".yaml") : QStringLiteral(".csv"));
    suggested.replace(QStringLiteral("-png.png"), QStringLiteral(".png"));
    suggested.replace(QStringLiteral("-pdf.pdf"), QStringLiteral(".pdf"));
    suggested.replace(QStringLiteral("_pdf.pdf"), QStringLiteral("_report.pdf"));
    if (yaml) suggested = dir + QStringLiteral("/imu.yaml");
    QSize size = kind == QLatin1String("report") ? QSize(2000, 1414) : kind == QLatin1String("fingerprint") ? QSize(1920, 1200) : QSize(1600, 1000);
    int fromLevel = 0;
    if (kind == QLatin1String("denoised")) {
        bool ok = false;
        fromLevel = QInputDialog::getInt(this, tr("Denoised signal"),
            tr("Sum the levels from this level on (recommended: %1).\nLevel 0 keeps the original signal.")
                .arg(d->result->recommended_level),
            d->result->recommended_level, 0, int(d->result->levels.size()), 1, &ok);
        if (!ok) return;
    }
    if (png && !askSize(size, tr("Image size"))) return;
    const QString filter = png ? tr("PNG image (*.png)") : pdf ? tr("PDF (*.pdf)") : yaml ? tr("YAML (*.yaml *.yml)")
                               : kind == QLatin1String("denoised") ? tr("CSV (*.csv);;HDF5 (*.h5)") : tr("CSV (*.csv)");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export"), suggested, filter);
    if (path.isEmpty()) return;
    if (options_.persist) qs.setValue(QStringLiteral("export/dir"), QFileInfo(path).absolutePath());
    startExport(kind, path, size, fromLevel);   // in the background; Esc cancels it
}

} // namespace gp::ui
