#pragma once
// The Gyroprint main window: dataset list, analysis settings, the fingerprint in the centre,
// Qt Charts side panels, the comparison tab, exports. The window wires the pieces together:
// the panels in their docks (DockLayout), the menus (MainActions), what is shown
// (SelectionModel), the files being read (LoadQueue, LoadIntake), the analyses
// (AnalysisControl), the exports (ExportController), all three as BackgroundTasks with one
// cancel, and the off-screen rendering (PanelRenderer).
#include <QMainWindow>
#include <QString>
#include <memory>

#include "export/export_registry.hpp"
#include "gyroprint/io/read_options.hpp"
#include "main/load_queue.hpp"
#include "main/panels.hpp"
#include "main/window_feedback.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QTabBar;
class QTabWidget;
class QTableView;
QT_END_NAMESPACE

namespace gp::ui {

class AnalysisControl;
class AnalysisRunner;
class AdevChart;
class AxisBar;
class BackgroundTasks;
class DockLayout;
class ExportController;
class FileOpener;
class LoadIntake;
class MainActions;
class PanelRenderer;
class RecentFiles;
class StatusLine;
class CoefficientCharts;
class CoefficientNotes;
class CoefficientTable;
class CompareView;
class FingerprintPane;
class ImfViewer;
class NoiseShareChart;
class SelectionModel;
class SettingsPanel;

struct MainWindowOptions {
    bool persist = true;         // read/write QSettings (window state, settings, recent files)
    bool autoRun = true;         // analyse each recording as soon as it is loaded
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
    bool openDemo();   // false if not found
    bool busy() const;
    // Worker threads still running: loads and analyses, including cancelled ones that have not
    // noticed yet (the window is idle as soon as Cancel is clicked; these end in the background).
    int backgroundWorkers() const;

    DatasetModel* datasets() const { return model_; }
    AnalysisRunner* runner() const;
    DatasetPtr currentDataset() const;
    void setCurrentDataset(int id);
    AnalysisSettings analysisSettings() const;

    void runCurrent();
    void runAll();
    void runAllAxes();        // every axis of the current dataset, in one cancellable run
    void setAxis(int axis);   // the axis shown (its stored result, or none yet)
    QTabBar* axisTabs() const;
    void cancelRun();

    void selectLevel(int level);
    int selectedLevel() const;
    SelectionModel* selection() const { return selection_; }   // dataset, axis and level shown

    void showCompare(bool on);
    bool compareShown() const;
    void compare(int idA, int idB);

    enum class Chart { Adev, Coefficients, Imf, NoiseShare, CompareAdev };
    // Any exportKinds() kind, written now on this thread; "" or the reason. fromLevel < 0: the
    // recommended level.
    QString exportNow(const QString& kind, const QString& path, QSize size = {},
                      int fromLevel = -1);
    // Exports without dialogs; each returns "" or the reason it failed.
    QString exportFingerprintPng(const QString& path, QSize size) {
        return exportNow(QStringLiteral("fingerprint"), path, size);
    }
    QString exportChartPng(Chart which, const QString& path, QSize size);
    QString exportAvMatrix(const QString& path) { return exportNow(QStringLiteral("av"), path); }
    QString exportCoefficients(const QString& path) {
        return exportNow(QStringLiteral("coefficients"), path);
    }
    QString exportImfs(const QString& path) { return exportNow(QStringLiteral("imfs"), path); }
    QString exportDenoised(const QString& path, int fromLevel) {
        return exportNow(QStringLiteral("denoised"), path, {}, fromLevel);
    }
    QString exportReport(const QString& path, QSize size = QSize(2000, 1414)) {
        return exportNow(QStringLiteral("report"), path, size);
    }
    QString saveResults(const QString& path);   // the axis shown, as a .gyroprint.h5 results file
    // File ▸ Save results: every analysed axis of the current recording, one results file each
    // (NAME_AXIS.gyroprint.h5 next to `path`, see axisSessionPath); `path` itself when only one
    // axis is analysed. `written` gets the files written (also those before a failure).
    QString saveAllAxes(const QString& path, QStringList* written = nullptr);
    QStringList allAxesPaths(const QString& path) const;   // the files saveAllAxes would write
    // imu.yaml gyroscope fragment; PDF report of the current dataset; of the compare tab's pair
    QString exportKalibr(const QString& path) { return exportNow(QStringLiteral("kalibr"), path); }
    QString exportPdfReport(const QString& path) { return exportNow(QStringLiteral("pdf"), path); }
    QString exportComparisonPdf(const QString& path) {
        return exportNow(QStringLiteral("compare-pdf"), path);
    }
    // What the Export menu does once its dialogs are answered: the export runs in the
    // background (progress in the settings panel; Esc / Cancel gives it up at once and no file
    // is written). `kind` is one of exportKinds(); `size` is for images. False if it cannot
    // start (the reason is shown and exportFinished emitted).
    bool startExport(const QString& kind, const QString& path, QSize size = {}, int fromLevel = 0);
    bool exporting() const;
    static QStringList exportKinds() { return gp::ui::exportKinds(); }   // fingerprint adev ...
    QImage reportPreview(int page, int width, bool comparison = false);
    QImage renderWindow();   // the window including the GL views
    // One panel alone at `size` pixels (gyroprint --view NAME --screenshot): fingerprint, adev,
    // coefficients, share, imfs, table, difference, report, report2. Null image + *error on failure.
    static QStringList panelNames();
    QImage renderPanel(const QString& name, QSize size, QString* error);
    void showPanel(const QString& name);   // bring the panel to the front (interactive --view)
    QImage composeReport(QSize size);
    static QString aboutText();   // the About box: purpose, then versionText()

    // Panels (tests drive them).
    SettingsPanel* settingsPanel() const { return panels_.settings; }
    FingerprintPane* fingerprint() const { return panels_.fingerprint; }
    AdevChart* adevChart() const { return panels_.adev; }
    CoefficientCharts* coefficientCharts() const { return panels_.coeffs; }
    ImfViewer* imfViewer() const { return panels_.imf; }
    NoiseShareChart* noiseShare() const { return panels_.share; }
    CoefficientTable* coefficientTable() const { return panels_.table; }
    CoefficientNotes* coefficientNotes() const { return panels_.notes; }
    CompareView* compareView() const { return panels_.compare; }
    QTableView* datasetView() const { return panels_.datasetView; }
    QString statusMessage() const;   // the status line's message ("" = none)

signals:
    void idle();   // nothing loading, nothing analysing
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
    WindowFeedback feedback();
    void connectTasks();
    void connectViews();
    void connectActions();
    void refreshViews();
    void updateStatus();
    void showStatus(const QString& text, int timeoutMs = 0);
    void onLevelChanged(int level);   // status line, levelChanged
    void setDisplayUnits();
    void saveSettings() const;
    void closeCurrent();
    void showError(const QString& title, const QString& message);
    void stepLevel(int delta);

    Options options_;
    DatasetModel* model_;
    SelectionModel* selection_;
    BackgroundTasks* tasks_;
    LoadQueue* loads_;
    FileOpener* opener_;
    AnalysisControl* analysis_ = nullptr;
    LoadIntake* intake_ = nullptr;
    ExportController* exports_ = nullptr;
    QTabWidget* tabs_;
    AxisBar* axisBar_;
    Panels panels_;
    DockLayout* docks_ = nullptr;
    MainActions* actions_ = nullptr;
    RecentFiles* recent_ = nullptr;
    PanelRenderer* renderer_ = nullptr;
    StatusLine* status_ = nullptr;
    bool suppressDialogs_ = false;

public:
    // Tests and --screenshot: report errors on stderr/signals instead of message boxes.
    void setSuppressDialogs(bool on);
};

}   // namespace gp::ui
