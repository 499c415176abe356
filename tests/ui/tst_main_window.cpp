// Drives the real Gyroprint main window: open, run, cancel, level selection across views,
// every export (files checked: PNG not blank, CSV parses back to the model), comparison.
#include <QComboBox>
#include <QSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/fingerprint_view.hpp"
#include "fingerprint/vtk_surface_format.hpp"
#endif
#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/exporters.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"
#include "session/display_units.hpp"
#include "session/session_file.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/settings_panel.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;
using namespace gp::ui::test;

namespace {

std::vector<std::vector<QString>> readCsv(const QString& path) {
    QFile f(path);
    std::vector<std::vector<QString>> rows;
    if (!f.open(QIODevice::ReadOnly)) return rows;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty()) continue;
        std::vector<QString> cells;
        for (const auto& c : line.split(QLatin1Char(','))) cells.push_back(c);
        rows.push_back(std::move(cells));
    }
    return rows;
}

bool close(double a, double b, double rel = 1e-9) {
    return std::abs(a - b) <= rel * std::max({std::abs(a), std::abs(b), 1e-300});
}

}   // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void openAndRun();
    void cancelMidway();
    void levelSelectionHighlightsEverywhere();
    void exportsEachKind();
    void compareTwoDatasets();
    void importDialogRemembersLayout();
    void settingsPersist();
    void loadErrorIsReported();
    void dropOnTheWindow();
    void saveEveryAnalysedAxis();
};

void TestMainWindow::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("GyroprintTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_main_window"));
    QSettings().clear();
    QVERIFY2(QFile::exists(kFog), qPrintable(kFog));
}

void TestMainWindow::openAndRun() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy loaded(&w, &MainWindow::datasetLoaded);
    w.openFiles({kFog}, false);
    QVERIFY(waitIdle(w));
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(w.datasets()->rowCount(), 1);
    auto d = w.currentDataset();
    QVERIFY(d);
    QVERIFY(d->result);
    const int levels = int(d->result->levels.size());
    QVERIFY(levels >= 5);
    QCOMPARE(d->recording.samples(), std::size_t(60000));
    // The dataset list shows rate, duration and samples.
    const auto* m = w.datasets();
    QCOMPARE(m->data(m->index(0, DatasetModel::Rate), Qt::DisplayRole).toString(),
             QStringLiteral("100 Hz"));
    QCOMPARE(m->data(m->index(0, DatasetModel::Samples), Qt::DisplayRole).toString(),
             QStringLiteral("60000"));
    QVERIFY(m->data(m->index(0, DatasetModel::Duration), Qt::DisplayRole)
                .toString()
                .startsWith(QStringLiteral("10.0 min")));
    // Every panel shows the result.
    QCOMPARE(w.adevChart()->curveCount(), levels);
    QCOMPARE(w.coefficientTable()->rowCount(), levels);
    QCOMPARE(int(w.noiseShare()->shares().size()), levels);
    QVERIFY(w.fingerprint()->hasSurface());
    QCOMPARE(w.fingerprint()->surface().levels, levels);
    auto* runLabel = w.findChild<QLabel*>(QStringLiteral("statusRun"));
    QVERIFY(runLabel && runLabel->text().contains(QStringLiteral("last run")));
    // Noise shares are fractions summing to one where the level has a model.
    for (const auto& sh : w.noiseShare()->shares()) {
        double s = 0;
        for (double v : sh) {
            QVERIFY(v >= 0 && v <= 1 + 1e-12);
            s += v;
        }
        QVERIFY(s == 0 || std::abs(s - 1) < 1e-9);
    }
    // Run again through the Run button (F5 path): progress is reported and the result replaced.
    auto first = d->result;
    QSignalSpy progress(w.runner(), &AnalysisRunner::progress);
    QTest::mouseClick(w.settingsPanel()->runButton(), Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QVERIFY(d->result);
    QVERIFY(d->result != first);
    QVERIFY(progress.count() > 0);
}

void TestMainWindow::cancelMidway() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFiles({kFog}, false);
    QVERIFY(waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    auto before = d->result;
    // A slow setting: EEMD with many trials.
    auto* method = w.settingsPanel()->findChild<QComboBox*>(QStringLiteral("methodCombo"));
    QVERIFY(method);
    method->setCurrentIndex(method->findData(int(EmdMethod::Eemd)));
    QCOMPARE(w.settingsPanel()->settings().emdav.method, EmdMethod::Eemd);
    // 1000 trials: tens of seconds even with the vectorised sift, so the run is surely still
    // going when Cancel is clicked (50 trials now finish within the 400 ms waited below).
    auto* trials = w.settingsPanel()->findChild<QSpinBox*>(QStringLiteral("trialsSpin"));
    QVERIFY(trials);
    trials->setValue(1000);
    QCOMPARE(w.settingsPanel()->settings().emdav.ensemble.trials, 1000);
    QSignalSpy progress(w.runner(), &AnalysisRunner::progress);
    QSignalSpy cancelled(w.runner(), &AnalysisRunner::cancelled);
    QSignalSpy started(w.runner(), &AnalysisRunner::started);
    w.activateWindow();
    if (QTest::qWaitForWindowActive(&w)) QTest::keyClick(&w, Qt::Key_F5);   // the F5 shortcut
    if (started.isEmpty()) QTest::mouseClick(w.settingsPanel()->runButton(), Qt::LeftButton);
    QCOMPARE(started.count(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() > 0, 30000);
    QTest::qWait(300);
    QVERIFY(w.busy());
    QVERIFY(w.settingsPanel()->cancelButton()->isEnabled());
    // The GUI thread stays responsive while the engine works.
    QElapsedTimer t;
    t.start();
    QTest::qWait(100);
    QVERIFY(t.elapsed() < 1000);
    QTest::mouseClick(w.settingsPanel()->cancelButton(), Qt::LeftButton);
    QVERIFY(waitIdle(w, 60000));
    QCOMPARE(cancelled.count(), 1);
    // The previous result stays; no partial result replaced it.
    QVERIFY(d->result == before);
    QCOMPARE(d->analysed_with.emdav.method, EmdMethod::Emd);
    QVERIFY(d->status.contains(QStringLiteral("cancelled")));
    QVERIFY(!w.settingsPanel()->cancelButton()->isEnabled());
}

void TestMainWindow::levelSelectionHighlightsEverywhere() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFiles({kFog}, false);
    QVERIFY(waitIdle(w));
    auto check = [&](int level) {
        QCOMPARE(w.selectedLevel(), level);
        QCOMPARE(w.fingerprint()->highlightedLevel(), level);
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
        QCOMPARE(w.fingerprint()->vtkView()->highlightedLevel(), level);
#endif
        QCOMPARE(w.adevChart()->highlightedLevel(), level);
        QVERIFY(w.adevChart()->levelPenWidth(level) >
                w.adevChart()->levelPenWidth(level == 1 ? 2 : 1));
        QCOMPARE(w.coefficientCharts()->highlightedLevel(), level);
        QCOMPARE(w.imfViewer()->shownLevel(), level);
        QCOMPARE(w.noiseShare()->highlightedLevel(), level);
        QCOMPARE(w.coefficientTable()->highlightedLevel(), level);
    };
    // From the table (a click on a row).
    auto* table = w.coefficientTable();
    const QRect cell = table->visualItemRect(table->item(3, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    check(3);
    // From the ADEV chart, the IMF viewer and the fingerprint (their signals).
    emit w.adevChart()->levelSelected(5);
    check(5);
    auto* combo = w.imfViewer()->findChild<QComboBox*>(QStringLiteral("imfLevelCombo"));
    QVERIFY(combo);
    emit combo->activated(combo->findData(2));
    check(2);
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    emit w.fingerprint()->vtkView()->levelPicked(4);
    check(4);
#endif
    // Keyboard: ] and [ step through the levels (needs the window active for shortcuts).
    w.activateWindow();
    if (QTest::qWaitForWindowActive(&w)) {
        const int before = w.selectedLevel();
        QTest::keyClick(&w, Qt::Key_BracketRight);
        QCOMPARE(w.selectedLevel(), before + 1);
        QTest::keyClick(&w, Qt::Key_BracketLeft);
        QCOMPARE(w.selectedLevel(), before);
    }
}

void TestMainWindow::exportsEachKind() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Nothing to export before a result: an error, no file.
    QVERIFY(!w.exportAvMatrix(dir.filePath(QStringLiteral("none.csv"))).isEmpty());
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("none.csv"))));
    w.openFiles({kFog}, false);
    QVERIFY(waitIdle(w));
    QTest::qWait(300);
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    const auto& r = *d->result;

    struct Png {
        QString name;
        std::function<QString(const QString&)> fn;
        QSize size;
    };
    const std::vector<Png> pngs{
        {"fingerprint.png",
         [&](const QString& p) { return w.exportFingerprintPng(p, QSize(1200, 800)); },
         QSize(1200, 800)},
        {"adev.png",
         [&](const QString& p) {
             return w.exportChartPng(MainWindow::Chart::Adev, p, QSize(1000, 700));
         },
         QSize(1000, 700)},
        {"coeffs.png",
         [&](const QString& p) {
             return w.exportChartPng(MainWindow::Chart::Coefficients, p, QSize(1000, 800));
         },
         QSize(1000, 800)},
        {"imf.png",
         [&](const QString& p) {
             return w.exportChartPng(MainWindow::Chart::Imf, p, QSize(900, 400));
         },
         QSize(900, 400)},
        {"share.png",
         [&](const QString& p) {
             return w.exportChartPng(MainWindow::Chart::NoiseShare, p, QSize(900, 600));
         },
         QSize(900, 600)},
        {"report.png", [&](const QString& p) { return w.exportReport(p, QSize(2000, 1414)); },
         QSize(2000, 1414)},
    };
    for (const auto& png : pngs) {
        const QString path = dir.filePath(png.name);
        const QString err = png.fn(path);
        QVERIFY2(err.isEmpty(), qPrintable(png.name + QStringLiteral(": ") + err));
        QImage img(path);
        QVERIFY2(!img.isNull(), qPrintable(png.name));
        QCOMPARE(img.size(), png.size);
        QVERIFY2(imageVariance(img) > 50,
                 qPrintable(png.name + QStringLiteral(" variance %1").arg(imageVariance(img))));
    }
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    {   // The 3D export shows the surface: many distinct colours, not just background + text.
        QImage img(dir.filePath(QStringLiteral("fingerprint.png")));
        QSet<QRgb> colours;
        for (int y = 0; y < img.height(); y += 4)
            for (int x = 0; x < img.width(); x += 4) colours.insert(img.pixel(x, y) & 0xF0F0F0);
        QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
    }
#endif
    // The AV matrix and coefficients CSVs are gyroprint-cli emdav's tables, byte for byte, and
    // parse back to the model.
    auto fileBytes = [](const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    {
        const QString path = dir.filePath(QStringLiteral("av.csv"));
        QVERIFY(w.exportAvMatrix(path).isEmpty());
        QCOMPARE(fileBytes(path), QByteArray::fromStdString(av_matrix_csv(r)));
        auto rows = readCsv(path);
        QCOMPARE(QStringList(rows[0].begin(), rows[0].end()).join(QLatin1Char(',')),
                 QStringLiteral("level,tau_s,m,n,avar,adev"));
        std::size_t points = 0;
        for (const auto& l : r.levels) points += l.curve.size();
        QCOMPARE(rows.size(), points + 1);
        const auto& p0 = r.levels[0].curve[0];
        QCOMPARE(rows[1][0].toInt(), 0);
        QCOMPARE(rows[1][1].toDouble(), p0.tau);   // %.17g round-trips exactly
        QCOMPARE(rows[1][5].toDouble(), p0.dev);
    }
    {
        const QString path = dir.filePath(QStringLiteral("coeffs.csv"));
        QVERIFY(w.exportCoefficients(path).isEmpty());
        QCOMPARE(fileBytes(path), QByteArray::fromStdString(level_coefficients_csv(r)));
        auto rows = readCsv(path);
        QCOMPARE(int(rows.size()), int(r.levels.size()) + 1);
        QCOMPARE(rows[0][2], QStringLiteral("Q_arcsec"));
        const auto& n0 = r.levels[0].coefficients.N;
        if (n0.value) QVERIFY(close(rows[1][3].toDouble(), IeeeUnits::N_deg_per_sqrt_h(*n0.value)));
    }
    // IMFs CSV: imf1..imfK,residue, one row per sample, adding back to the original.
    {
        const QString path = dir.filePath(QStringLiteral("imfs.csv"));
        QVERIFY(w.exportImfs(path).isEmpty());
        auto rows = readCsv(path);
        QCOMPARE(rows.size(), d->recording.samples() + 1);
        const std::size_t k = r.decomposition.imfs.size();
        QCOMPARE(rows[0].size(), k + 1);
        QCOMPARE(rows[0].front(), QStringLiteral("imf1"));
        QCOMPARE(rows[0].back(), QStringLiteral("residue"));
        for (std::size_t i : {std::size_t(0), std::size_t(1234), d->recording.samples() - 1}) {
            const auto& row = rows[i + 1];
            double sum = 0;
            for (std::size_t j = 0; j <= k; ++j) sum += row[j].toDouble();
            QCOMPARE(row[0].toDouble(), r.decomposition.imfs[0][i]);
            const double x = d->recording.channels[0].samples[i];
            QVERIFY2(std::abs(sum - x) < 1e-9 * (1 + std::abs(x)), "IMFs + residue != signal");
        }
    }
    // Denoised signal: CSV and HDF5 match denoised_signal() from the recommended level.
    {
        const int from = r.recommended_level;
        const auto expect = denoised_signal(r, from);
        const QString csv = dir.filePath(QStringLiteral("denoised.csv"));
        QVERIFY(w.exportDenoised(csv, from).isEmpty());
        auto rows = readCsv(csv);
        QCOMPARE(rows.size(), expect.size() + 1);
        for (std::size_t i = 0; i < expect.size(); i += 997)
            QVERIFY(close(rows[i + 1][1].toDouble(), expect[i]));
        const QString h5 = dir.filePath(QStringLiteral("denoised.h5"));
        const QString err = w.exportDenoised(h5, from);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        auto rec = read_recording(h5.toStdString());
        QCOMPARE(rec.samples(), expect.size());
        for (std::size_t i = 0; i < expect.size(); i += 997)
            QVERIFY(close(rec.channels[0].samples[i], expect[i], 1e-12));
    }
    // Atomic: a failing export leaves no file behind.
    QVERIFY(!w.exportAvMatrix(dir.filePath(QStringLiteral("no/such/dir/av.csv"))).isEmpty());
    // A blank image is refused.
    QImage blank(100, 100, QImage::Format_ARGB32);
    blank.fill(Qt::white);
    QVERIFY(!writePng(blank, dir.filePath(QStringLiteral("blank.png"))).isEmpty());
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("blank.png"))));
    // The composed window (what --screenshot writes) is not blank either.
    QVERIFY(imageVariance(w.renderWindow()) > 50);
}

void TestMainWindow::compareTwoDatasets() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFiles({kFog, kMems}, false);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.datasets()->rowCount(), 2);
    auto a = w.datasets()->at(0), b = w.datasets()->at(1);
    QVERIFY(a->result && b->result);
    QVERIFY(a->name.contains(QStringLiteral("fog")));
    w.compare(a->id, b->id);
    QVERIFY(w.compareShown());
    auto* cv = w.compareView();
    QVERIFY(cv->ready());
    QVERIFY(cv->paneA()->hasSurface());
    QVERIFY(cv->paneB()->hasSurface());
    QVERIFY(cv->paneDiff()->hasSurface());
    QVERIFY(cv->paneDiff()->surface().diverging);
    // Difference = log10(AV_A / AV_B) at level 0, first tau (same grid for both demos).
    const auto& ga = cv->paneA()->surface();
    const auto& gb = cv->paneB()->surface();
    const auto& gd = cv->paneDiff()->surface();
    QCOMPARE(gd.levels, std::min(ga.levels, gb.levels));
    QVERIFY(close(gd.at(0, 0), ga.at(0, 0) - gb.at(0, 0), 1e-9));
    // The FOG is far quieter than the MEMS: the level-0 difference is negative.
    QVERIFY(gd.at(0, 0) < -1);
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    // Shared colour scale.
    const auto ra = cv->paneA()->vtkView()->colorRange(), rb = cv->paneB()->vtkView()->colorRange();
    QCOMPARE(ra.first, rb.first);
    QCOMPARE(ra.second, rb.second);
#endif
    // Overlaid ADEV curves of both datasets.
    QCOMPARE(cv->adev()->curveCount(), int(a->result->levels.size() + b->result->levels.size()));
    // Coefficient table: both columns and their ratio.
    auto* t = cv->table();
    QVERIFY(t->rowCount() >= kTermCount);
    QCOMPARE(t->columnCount(), 5);
    bool checked = false;
    for (int row = 0; row < t->rowCount(); ++row) {
        bool okA = false, okB = false, okR = false;
        const double va = t->item(row, 2)->text().toDouble(&okA);
        const double vb = t->item(row, 3)->text().toDouble(&okB);
        const double ratio = t->item(row, 4)->text().toDouble(&okR);
        if (okA && okB && okR) {
            QVERIFY(std::abs(ratio - va / vb) <= 0.01 * std::abs(ratio));
            checked = true;
        }
    }
    QVERIFY(checked);
    // Selecting a level highlights it in the comparison and adds its rows to the table.
    const int rowsBefore = t->rowCount();
    w.selectLevel(2);
    QCOMPARE(cv->paneA()->highlightedLevel(), 2);
    QCOMPARE(cv->paneDiff()->highlightedLevel(), 2);
    QCOMPARE(cv->adev()->highlightedLevel(), 2);
    QCOMPARE(t->rowCount(), rowsBefore + kTermCount);
    QTest::qWait(300);
    QVERIFY(imageVariance(w.renderWindow()) > 50);
    const QString path = QDir::temp().filePath(QStringLiteral("gyroprint_compare_adev_test.png"));
    QVERIFY(w.exportChartPng(MainWindow::Chart::CompareAdev, path, QSize(800, 500)).isEmpty());
    QVERIFY(imageVariance(QImage(path)) > 50);
    QFile::remove(path);
    w.showCompare(false);
    QVERIFY(!w.compareShown());
}

void TestMainWindow::importDialogRemembersLayout() {
    QSettings().clear();
    QVERIFY(!ImportDialog::remembered(kFog));
    ImportDialog dlg(kFog);
    QVERIFY2(dlg.valid(), qPrintable(dlg.error()));
    auto* time = dlg.findChild<QComboBox*>(QStringLiteral("timeColumnCombo"));
    QVERIFY(time);
    QCOMPARE(time->currentData().toString(), QStringLiteral("1"));   // "time [s]" detected
    auto opts = dlg.options();
    QCOMPARE(int(opts.columns.size()), 1);
    QCOMPARE(QString::fromStdString(opts.columns[0]), QStringLiteral("2"));
    dlg.remember();
    auto again = ImportDialog::remembered(kMems);   // same layout (header, delimiter, columns)
    QVERIFY(again);
    QCOMPARE(QString::fromStdString(again->columns.at(0)), QStringLiteral("2"));
    // The remembered options read the file.
    auto rec = read_recording(kMems.toStdString(), *again);
    QCOMPARE(rec.samples(), std::size_t(60000));
    QSettings().clear();
}

void TestMainWindow::settingsPersist() {
    QSettings().clear();
    AnalysisSettings s;
    s.emdav.estimator = Estimator::Mdev;
    s.emdav.taus = parse_tau_grid("per-decade:10");
    s.emdav.method = EmdMethod::Ceemdan;
    s.emdav.emd.rule = StopRule::SNumber;
    s.emdav.emd.sd_threshold = 0.3;
    s.emdav.emd.max_imfs = 9;
    s.emdav.tau_min_s = 0.05;
    s.emdav.tau_max_s = 120;
    s.display = DisplayUnits::Si;
    {
        QSettings qs;
        qs.setValue(QStringLiteral("analysis/rule"), 1);   // a flat key of an older profile
        s.save(qs);
        QVERIFY(!qs.contains(QStringLiteral("analysis/rule")));
        // Stored as the core's settings JSON, the schema results files and the CLI use.
        QVERIFY(qs.value(QStringLiteral("analysis/settings"))
                    .toString()
                    .contains(QStringLiteral("\"per-decade:10\"")));
    }
    QSettings qs;
    AnalysisSettings back;
    back.load(qs);
    QVERIFY(back == s);
    QCOMPARE(back.emdav.taus.per_decade, 10);
    QCOMPARE(back.emdav.tau_min_s, 0.05);
    QCOMPARE(back.emdav.tau_max_s, 120.0);
    // A fresh profile analyses with the core's defaults, gyroprint-cli's.
    QSettings().clear();
    AnalysisSettings fresh;
    fresh.load(QSettings());
    QVERIFY(fresh.emdav == EmdavSettings{});
    // The panel round-trips them too.
    SettingsPanel panel;
    panel.setSettings(s);
    QVERIFY(panel.settings() == s);
    QSettings().clear();
}

void TestMainWindow::loadErrorIsReported() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("time [s],gyro_x [deg/s]\n0,abc\n0.01,def\n");
    f.close();
    QSignalSpy failed(&w, &MainWindow::loadFailed);
    w.openFile(bad, ReadOptions{});
    QVERIFY(waitIdle(w));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(w.datasets()->rowCount(), 0);
}

namespace {

// Delivers a drag (enter, move) and a drop at `pos` (window coordinates) as QWidgetWindow does:
// to the widget under the cursor, or its nearest parent that accepts drops; QApplication passes an
// ignored enter/move on to the parents and sends the drop to the widget that accepted them.
// Returns the widget that got the events first (nullptr: nothing under `pos` accepts drops).
QWidget* dragAndDrop(QWidget& window, QMimeData* mime, QPoint pos, bool* accepted) {
    QWidget* t = window.childAt(pos);
    if (!t) t = &window;
    while (!t->isWindow() && !t->acceptDrops()) t = t->parentWidget();
    *accepted = false;
    if (!t->acceptDrops()) return nullptr;
    const QPoint local = t->mapFrom(&window, pos);
    QDragEnterEvent enter(local, Qt::CopyAction | Qt::MoveAction, mime, Qt::LeftButton,
                          Qt::NoModifier);
    QCoreApplication::sendEvent(t, &enter);
    if (!enter.isAccepted()) return t;
    QDragMoveEvent move(local, Qt::CopyAction | Qt::MoveAction, mime, Qt::LeftButton,
                        Qt::NoModifier);
    move.setAccepted(true);   // as QWidgetWindow does after an accepted enter
    QCoreApplication::sendEvent(t, &move);
    QDropEvent drop(QPointF(local), Qt::CopyAction | Qt::MoveAction, mime, Qt::LeftButton,
                    Qt::NoModifier);
    QCoreApplication::sendEvent(t, &drop);
    *accepted = drop.isAccepted();
    return t;
}

QPoint centreIn(QWidget& window, QWidget* child) {
    return child->mapTo(&window, child->rect().center());
}

}   // namespace

// Real drag-and-drop events on the widgets under the cursor (the 3D view, a chart, the dataset
// list): the file loads through the import dialog (accepted with OK); text, a web link and a file
// that is no recording give a message box saying what can be opened.
void TestMainWindow::dropOnTheWindow() {
    MainWindow w(testOptions());
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DialogWatcher dialogs;
    QSignalSpy loaded(&w, &MainWindow::datasetLoaded);
    QSignalSpy failed(&w, &MainWindow::loadFailed);
    struct Target {
        const char* name;
        QWidget* widget;
    };
    const std::vector<Target> targets{
        {"3D view", w.fingerprint()->glWidget() ? w.fingerprint()->glWidget() : w.fingerprint()},
        {"ADEV chart", w.adevChart()},
        {"dataset list", w.datasetView()->viewport()}};
    int expected = 0;
    for (const auto& t : targets) {
        auto* mime = new QMimeData;
        mime->setUrls({QUrl::fromLocalFile(expected % 2 ? kMems : kFog)});
        bool accepted = false;
        QWidget* got = dragAndDrop(w, mime, centreIn(w, t.widget), &accepted);
        QVERIFY2(got, t.name);
        QVERIFY2(accepted, qPrintable(QStringLiteral("%1: drop not accepted by %2")
                                          .arg(t.name, got->metaObject()->className())));
        ++expected;
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), expected, 30000);
        QVERIFY(waitIdle(w));
        QCOMPARE(dialogs.importDialogs,
                 expected);   // a drop opens the import dialog for text files
        QVERIFY2(dialogs.boxes.isEmpty(), qPrintable(dialogs.boxes.join(QStringLiteral(" | "))));
        delete mime;
    }
    QCOMPARE(w.datasets()->rowCount(), expected);
    QVERIFY(w.currentDataset() && w.currentDataset()->result);
    // Not a file: text, a web link. Not a recording: a PNG image.
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("picture.png"));
    {
        QImage img(64, 64, QImage::Format_RGB32);
        img.fill(Qt::red);
        QVERIFY(img.save(png));
    }
    struct Bad {
        const char* name;
        std::function<void(QMimeData*)> fill;
        QString mention;
    };
    const std::vector<Bad> bad{
        {"text", [](QMimeData* m) { m->setText(QStringLiteral("some words")); },
         QStringLiteral("not a file")},
        {"web link",
         [](QMimeData* m) { m->setUrls({QUrl(QStringLiteral("https://example.org/rec.csv"))}); },
         QStringLiteral("https://example.org/rec.csv")},
        {"PNG image", [&](QMimeData* m) { m->setUrls({QUrl::fromLocalFile(png)}); },
         QStringLiteral("picture.png")},
    };
    for (const auto& b : bad) {
        const int boxes = int(dialogs.boxes.size());
        const int failures = int(failed.count());
        auto mime = std::make_unique<QMimeData>();
        b.fill(mime.get());
        bool accepted = false;
        QVERIFY(dragAndDrop(w, mime.get(), centreIn(w, w.fingerprint()), &accepted));
        QVERIFY2(accepted, b.name);
        QTRY_VERIFY_WITH_TIMEOUT(int(dialogs.boxes.size()) > boxes, 10000);
        QVERIFY(waitIdle(w));
        const QString msg = dialogs.boxes.mid(boxes).join(QStringLiteral(" | "));
        QCOMPARE(int(dialogs.boxes.size()), boxes + 1);
        QVERIFY2(msg.contains(b.mention), qPrintable(msg));
        QVERIFY2(msg.contains(QStringLiteral("Gyroprint opens recordings")), qPrintable(msg));
        QCOMPARE(int(failed.count()), failures + 1);
        QCOMPARE(w.datasets()->rowCount(), expected);
    }
}

// File > Save results of a three-axis recording writes every analysed axis (one results file
// each), and each file reopens with its own axis' result.
void TestMainWindow::saveEveryAnalysedAxis() {
    QTemporaryDir dir;
    Recording rec;
    rec.label = "imu";
    rec.sample_rate_hz = 100;
    for (int a = 0; a < 3; ++a) {
        Channel c;
        c.name = std::string("g") + char('x' + a);
        c.unit = RateUnit::RadPerSec;
        c.samples.resize(20000);
        std::uint64_t x = 12345 + a;
        for (auto& v : c.samples) {
            x = x * 6364136223846793005ULL + 1442695040888963407ULL;
            v = (1 + 2 * a) * 1e-3 * (double(x >> 11) / double(1ULL << 53) - 0.5);
        }
        rec.channels.push_back(std::move(c));
    }
    const QString h5 = dir.filePath(QStringLiteral("imu.h5"));
    write_hdf5_recording(h5.toStdString(), rec);
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFile(h5, {});
    QVERIFY(waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    QCOMPARE(d->analysedAxes(), 1);
    // One axis analysed: one file, the name asked for.
    const QString one = dir.filePath(QStringLiteral("one.gyroprint.h5"));
    QStringList written;
    QCOMPARE(w.saveAllAxes(one, &written), QString());
    QCOMPARE(written, QStringList{one});
    w.runAllAxes();
    QVERIFY(waitIdle(w));
    QCOMPARE(d->analysedAxes(), 3);
    written.clear();
    const QString base = dir.filePath(QStringLiteral("imu.gyroprint.h5"));
    QCOMPARE(w.saveAllAxes(base, &written), QString());
    QCOMPARE(written, (QStringList{dir.filePath(QStringLiteral("imu_gx.gyroprint.h5")),
                                   dir.filePath(QStringLiteral("imu_gy.gyroprint.h5")),
                                   dir.filePath(QStringLiteral("imu_gz.gyroprint.h5"))}));
    for (int a = 0; a < 3; ++a) {
        const LoadedSession s = loadSession(written[a]);
        QCOMPARE(s.recording.channels.at(0).name, d->recording.channels[a].name);
        const auto& want = *d->axis_results[a];
        QCOMPARE(s.result->levels.size(), want.levels.size());
        for (std::size_t i = 0; i < want.levels[0].curve.size(); ++i)
            QCOMPARE(s.result->levels[0].curve[i].dev, want.levels[0].curve[i].dev);
    }
    QVERIFY(!QFile::exists(base));
}

int main(int argc, char** argv) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    installDefaultSurfaceFormat();
#endif
    QApplication app(argc, argv);
    TestMainWindow t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_main_window.moc"
