#pragma once
// The Gyroprint main window: dataset list, analysis settings, the fingerprint in the centre,
// Qt Charts side panels, the comparison tab, exports. Analyses run on worker threads.
#include <QFuture>
#include <QMainWindow>
#include <QString>
#include <atomic>
#include <deque>
#include <functional>
#include <memory>

#include "export/export_job.hpp"
#include "gyroprint/common/progress.hpp"
#include "gyroprint/io/read_options.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QDockWidget;
class QLabel;
class QMenu;
class QPushButton;
class QTabBar;
class QTabWidget;
class QTableView;
class QTimer;
QT_END_NAMESPACE

namespace gp::ui {

class AnalysisRunner;
class AdevChart;
class CoefficientCharts;
class CoefficientNotes;
class CoefficientTable;
class CompareView;
class FingerprintPane;
class ImfViewer;
class NoiseShareChart;
class SettingsPanel;

struct MainWindowOptions {
    bool persist = true;   // read/write QSettings (window state, settings, recent files)
    bool autoRun = true;   // analyse each recording as soon as it is loaded
    bool readSettings = false;   // read the saved analysis settings even when not persisting
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    using Options = MainWindowOptions;
    explicit MainWindow(Options options = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loading: `interactive` shows the import dialog for text files.
    void openFiles(const QStringList& paths, bool interactive);
    void openFile(const QString& path, const ReadOptions& opts);   // no dialog
    // A ROS 2 bag (folder, .db3 or .mcap): angular_velocity of `topic` ("" = the only Imu topic).
    void openBag(const QString& path, const QString& topic, const ReadOptions& opts = {});
    // A results file (*.gyroprint.h5): reopened as a dataset with its result, not recomputed.
    void openSession(const QString& path);
    bool openDemo();                                                // false if not found
    bool busy() const;
    // Worker threads still running: loads and analyses, including cancelled ones that have not
    // noticed yet (the window is idle as soon as Cancel is clicked; these end in the background).
    int backgroundWorkers() const;

    DatasetModel* datasets() const { return model_; }
    AnalysisRunner* runner() const { return runner_; }
    DatasetPtr currentDataset() const;
    void setCurrentDataset(int id);
    AnalysisSettings analysisSettings() const;

    void runCurrent();
    void runAll();
    void runAllAxes();          // every axis of the current dataset, in one cancellable run
    void setAxis(int axis);     // the axis shown (its stored result, or none yet)
    QTabBar* axisTabs() const { return axisTabs_; }
    void cancelRun();

    void selectLevel(int level);
    int selectedLevel() const { return level_; }

    void showCompare(bool on);
    bool compareShown() const;
    void compare(int idA, int idB);

    enum class Chart { Adev, Coefficients, Imf, NoiseShare, CompareAdev };
    // Exports without dialogs; each returns "" or the reason it failed.
    QString exportFingerprintPng(const QString& path, QSize size);
    QString exportChartPng(Chart which, const QString& path, QSize size);
    QString exportAvMatrix(const QString& path);
    QString exportCoefficients(const QString& path);
    QString exportImfs(const QString& path);
    QString exportDenoised(const QString& path, int fromLevel);
    // Any exportKinds() kind, written now on this thread; "" or the reason. fromLevel < 0: the
    // recommended level.
    QString exportNow(const QString& kind, const QString& path, QSize size = {}, int fromLevel = -1);
    QString exportReport(const QString& path, QSize size = QSize(2000, 1414));
    QString saveResults(const QString& path);          // the axis shown, as a .gyroprint.h5 results file
    // File ▸ Save results: every analysed axis of the current recording, one results file each
    // (NAME_AXIS.gyroprint.h5 next to `path`, see axisSessionPath); `path` itself when only one
    // axis is analysed. `written` gets the files written (also those before a failure).
    QString saveAllAxes(const QString& path, QStringList* written = nullptr);
    QStringList allAxesPaths(const QString& path) const;   // the files saveAllAxes would write
    QString exportKalibr(const QString& path);         // imu.yaml gyroscope fragment
    QString exportPdfReport(const QString& path);      // current dataset
    QString exportComparisonPdf(const QString& path);  // the two gyros of the compare tab
    // What the Export menu does once its dialogs are answered: the export runs in the
    // background (progress in the settings panel; Esc / Cancel gives it up at once and no file
    // is written). `kind` is one of exportKinds(); `size` is for images. False if it cannot
    // start (the reason is shown and exportFinished emitted).
    bool startExport(const QString& kind, const QString& path, QSize size = {}, int fromLevel = 0);
    bool exporting() const;
    static QStringList exportKinds();   // fingerprint adev coefficients-png imf-png share-png ...
    QImage reportPreview(int page, int width, bool comparison = false);
    QImage renderWindow();           // the window including the GL views
    // One panel alone at `size` pixels (gyroprint --view NAME --screenshot): fingerprint, adev,
    // coefficients, share, imfs, table, difference, report, report2. Null image + *error on failure.
    static QStringList panelNames();
    QImage renderPanel(const QString& name, QSize size, QString* error);
    void showPanel(const QString& name);   // bring the panel to the front (interactive --view)
    QImage composeReport(QSize size);
    static QString aboutText();      // the About box: purpose, then versionText()

    // Panels (tests drive them).
    SettingsPanel* settingsPanel() const { return settings_; }
    FingerprintPane* fingerprint() const { return fingerprint_; }
    AdevChart* adevChart() const { return adev_; }
    CoefficientCharts* coefficientCharts() const { return coeffs_; }
    ImfViewer* imfViewer() const { return imf_; }
    NoiseShareChart* noiseShare() const { return share_; }
    CoefficientTable* coefficientTable() const { return table_; }
    CoefficientNotes* coefficientNotes() const { return notes_; }
    CompareView* compareView() const { return compare_; }
    QTableView* datasetView() const { return datasetView_; }
    QString statusMessage() const { return statusText_; }   // the status line's message ("" = none)

signals:
    void idle();                                  // nothing loading, nothing analysing
    void datasetLoaded(int id);
    void loadFailed(const QString& path, const QString& message);
    void analysisFailed(int id, const QString& message);
    void levelChanged(int level);
    void exportFinished(const QString& path, const QString& error);   // "" = written, "cancelled"

protected:
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    void changeEvent(QEvent* e) override;

private:
    void buildDocks();
    void rebuildCharts();                                     // charts only (theme change)
    void withPrintStyle(const std::function<void()>& render);   // light charts while rendering
    // `fingerprint`: the 3D view already rendered at reportFingerprintSize (else it is rendered here).
    QImage composeReportPage(QSize size, const QImage* fingerprint = nullptr);
    static QSize reportFingerprintSize(QSize page);
    std::shared_ptr<ExportJob> buildExport(const QString& kind, const QString& path, QSize size, int fromLevel,
                                           QString* error);
    QString runExportNow(const QString& kind, const QString& path, QSize size, int fromLevel);
    void onExportFinished(ExportJob* job, ExportJob::Outcome outcome, const QString& error);
    void pruneExports();
    std::shared_ptr<ExportJob> export_;                      // the export in progress
    std::vector<std::shared_ptr<ExportJob>> endedExports_;   // ended; kept while a worker step ends
    QImage reportPage(int page, int width, bool comparison);
    void buildMenus();
    void defaultLayout();
    void refreshViews();
    void refreshRecent();
    void addRecent(const QString& path);
    void startNextLoad();
    void checkIdle();
    void updateStatus();
    void onAnalysisFinished(int id);
    void setDisplayUnits();
    void openDialog();
    void exportDialog(const QString& kind);
    bool askSize(QSize& size, const QString& title);
    void showError(const QString& title, const QString& message);
    void stepLevel(int delta);
    void refreshAxisTabs();
    void saveDialog();
    void openBagFolderDialog();

    Options options_;
    DatasetModel* model_;
    AnalysisRunner* runner_;
    QTabWidget* tabs_;
    FingerprintPane* fingerprint_;
    CompareView* compare_;
    SettingsPanel* settings_;
    AdevChart* adev_;
    CoefficientCharts* coeffs_;
    ImfViewer* imf_;
    NoiseShareChart* share_;
    CoefficientTable* table_;
    CoefficientNotes* notes_;
    QWidget* tablePanel_;
    QTableView* datasetView_;
    QDockWidget *dsDock_, *settingsDock_, *adevDock_, *coeffDock_, *shareDock_, *imfDock_, *tableDock_;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QLabel* fileLabel_;
    // The status line: fileLabel_ shows the current message, else the file facts. Not
    // QStatusBar::showMessage, which repaints synchronously (a whole-window composition with the
    // GL view in the window: 30-60 ms under llvmpipe, e.g. in the middle of a cancel).
    QString fileText_, statusText_;
    QTimer* statusClear_ = nullptr;
    void showStatus(const QString& text, int timeoutMs = 0);
    QLabel* runLabel_;
    QWidget* axisBar_ = nullptr;
    QTabBar* axisTabs_ = nullptr;
    QPushButton* allAxes_ = nullptr;
    bool axisUpdating_ = false;
    QByteArray singleState_;
    // Hdf5: a recording or a saved results file, told apart on the worker (the probe runs libhdf5
    // in the helper process, which can take up to its timeout on a hostile file).
    enum class LoadKind { Recording, Bag, Session, Hdf5 };
    struct PendingLoad { QString path; ReadOptions opts; LoadKind kind = LoadKind::Recording; QString topic; };
    std::deque<PendingLoad> loads_;
    void queueLoad(PendingLoad job);
    bool loading_ = false;
    // The load in flight, shared with its worker thread (which never touches the window):
    // Cancel sets the flag, a GUI timer shows the fraction the reader last reported.
    struct LoadState {
        CancelToken cancel;
        std::atomic<double> fraction{0};
        QString name, path;      // set before the worker starts, read on the GUI thread only
        bool abandoned = false;  // GUI thread only: cancelled, the late outcome is discarded
    };
    std::shared_ptr<LoadState> loadState_;
    std::vector<QFuture<void>> loadFutures_;   // the load in flight and cancelled ones still ending
    QTimer* loadPoll_ = nullptr;
    // Drops the queue and gives up the load in flight at once (its worker ends in the background);
    // `notify`: say so (status bar, loadFailed(path, "cancelled")).
    void cancelLoads(bool notify);
    int currentId_ = 0;
    int level_ = -1;
    bool selecting_ = false;
    bool wasBusy_ = false;
    bool suppressDialogs_ = false;
public:
    // Tests and --screenshot: report errors on stderr/signals instead of message boxes.
    void setSuppressDialogs(bool on) { suppressDialogs_ = on; }
};

QString findDemoDir();   // resources/demo next to the executable, installed or in the source tree

} // namespace gp::ui
