// Drives the real Gyroprint main window: open, run, cancel, level selection across views,
// every export (files checked: PNG not blank, CSV parses back to the model), comparison.
#include <QComboBox>
#include <QSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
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
#include "gyroprint/io/recording_reader.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"
#include "session/display_units.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/settings_panel.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

const QString kFog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");
const QString kMems = QStringLiteral(GYROPRINT_DEMO_DIR "/mems_demo.csv");

MainWindow::Options testOptions() {
    MainWindow::Options o;
    o.persist = false;
    return o;
}

bool waitIdle(MainWindow& w, int ms = 180000) {
    QElapsedTimer t;
    t.start();
    // busy() covers queued loads, the running analysis and queued analyses.
    while (w.busy() && t.elapsed() < ms) QTest::qWait(20);
    QTest::qWait(50);
    return !w.busy();
}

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

} // namespace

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
    QCOMPARE(m->data(m->index(0, DatasetModel::Rate), Qt::DisplayRole).toString(), QStringLiteral("100 Hz"));
    QCOMPARE(m->data(m->index(0, DatasetModel::Samples), Qt::DisplayRole).toString(), QStringLiteral("60000"));
    QVERIFY(m->data(m->index(0, DatasetModel::Duration), Qt::DisplayRole).toString().startsWith(QStringLiteral("10.0 min")));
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
        for (double v : sh) { QVERIFY(v >= 0 && v <= 1 + 1e-12); s += v; }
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
    QCOMPARE(w.settingsPanel()->settings().method, EmdMethod::Eemd);
    // 1000 trials: tens of seconds even with the vectorised sift, so the run is surely still
    // going when Cancel is clicked (50 trials now finish within the 400 ms waited below).
    auto* trials = w.settingsPanel()->findChild<QSpinBox*>(QStringLiteral("trialsSpin"));
    QVERIFY(trials);
    trials->setValue(1000);
    QCOMPARE(w.settingsPanel()->settings().ensemble_trials, 1000);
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
    QCOMPARE(d->analysed_with.method, EmdMethod::Emd);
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
        QVERIFY(w.adevChart()->levelPenWidth(level) > w.adevChart()->levelPenWidth(level == 1 ? 2 : 1));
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

    struct Png { QString name; std::function<QString(const QString&)> fn; QSize size; };
    const std::vector<Png> pngs{
        {"fingerprint.png", [&](const QString& p) { return w.exportFingerprintPng(p, QSize(1200, 800)); }, QSize(1200, 800)},
        {"adev.png", [&](const QString& p) { return w.exportChartPng(MainWindow::Chart::Adev, p, QSize(1000, 700)); }, QSize(1000, 700)},
        {"coeffs.png", [&](const QString& p) { return w.exportChartPng(MainWindow::Chart::Coefficients, p, QSize(1000, 800)); }, QSize(1000, 800)},
        {"imf.png", [&](const QString& p) { return w.exportChartPng(MainWindow::Chart::Imf, p, QSize(900, 400)); }, QSize(900, 400)},
        {"share.png", [&](const QString& p) { return w.exportChartPng(MainWindow::Chart::NoiseShare, p, QSize(900, 600)); }, QSize(900, 600)},
        {"report.png", [&](const QString& p) { return w.exportReport(p, QSize(2000, 1414)); }, QSize(2000, 1414)},
    };
    for (const auto& png : pngs) {
        const QString path = dir.filePath(png.name);
        const QString err = png.fn(path);
        QVERIFY2(err.isEmpty(), qPrintable(png.name + QStringLiteral(": ") + err));
        QImage img(path);
        QVERIFY2(!img.isNull(), qPrintable(png.name));
        QCOMPARE(img.size(), png.size);
        QVERIFY2(imageVariance(img) > 50, qPrintable(png.name + QStringLiteral(" variance %1").arg(imageVariance(img))));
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
    // AV matrix CSV parses back to the model.
    {
        const QString path = dir.filePath(QStringLiteral("av.csv"));
        QVERIFY(w.exportAvMatrix(path).isEmpty());
        auto rows = readCsv(path);
        QCOMPARE(int(rows.size()), int(r.taus.size()) + 1);
        QCOMPARE(int(rows[0].size()), int(r.levels.size()) + 1);
        QVERIFY(rows[0][0].startsWith(QStringLiteral("tau")));
        for (std::size_t t = 0; t < r.taus.size(); ++t) {
            QVERIFY(close(rows[t + 1][0].toDouble(), r.taus[t]));
            for (std::size_t l = 0; l < r.levels.size(); ++l) {
                const double v = r.avar(l, t);
                const QString cell = rows[t + 1][l + 1];
                if (!std::isfinite(v)) QVERIFY(cell.isEmpty());
                else QVERIFY2(close(cell.toDouble(), v), qPrintable(cell));
            }
        }
    }
    // Coefficients CSV: IEEE and SI columns match the model.
    {
        const QString path = dir.filePath(QStringLiteral("coeffs.csv"));
        QVERIFY(w.exportCoefficients(path).isEmpty());
        auto rows = readCsv(path);
        QCOMPARE(int(rows.size()), int(r.levels.size()) + 1);
        const int nCol = 2 + 4 * kTermCount + 1;
        QCOMPARE(int(rows[0].size()), nCol);
        for (std::size_t l = 0; l < r.levels.size(); ++l) {
            const auto& row = rows[l + 1];
            QCOMPARE(row[0].toInt(), int(l));
            QVERIFY(close(row[1].toDouble(), r.levels[l].mean_freq_hz));
            for (int t = 0; t < kTermCount; ++t) {
                const auto& k = coefficient(r.levels[l].coefficients, Term(t));
                const QString ieee = row[2 + 2 * t], si = row[2 + 2 * kTermCount + 2 * t];
                if (!k.value) { QVERIFY(ieee.isEmpty()); continue; }
                QVERIFY(close(ieee.toDouble(), toDisplay(Term(t), *k.value, DisplayUnits::Ieee)));
                QVERIFY(close(si.toDouble(), *k.value));
            }
            QCOMPARE(row.back() == QStringLiteral("yes"), int(l) == r.recommended_level);
        }
    }
    // IMFs CSV: one row per sample; original + IMFs + residue add back to the original.
    {
        const QString path = dir.filePath(QStringLiteral("imfs.csv"));
        QVERIFY(w.exportImfs(path).isEmpty());
        auto rows = readCsv(path);
        QCOMPARE(rows.size(), d->recording.samples() + 1);
        const std::size_t k = r.decomposition.imfs.size();
        QCOMPARE(rows[0].size(), k + 3);
        for (std::size_t i : {std::size_t(0), std::size_t(1234), d->recording.samples() - 1}) {
            const auto& row = rows[i + 1];
            QVERIFY(close(row[1].toDouble(), d->recording.channels[0].samples[i]));
            double sum = 0;
            for (std::size_t j = 0; j < k; ++j) {
                QVERIFY(close(row[2 + j].toDouble(), r.decomposition.imfs[j][i]));
                sum += row[2 + j].toDouble();
            }
            sum += row[2 + k].toDouble();
            QVERIFY2(std::abs(sum - row[1].toDouble()) < 1e-6 * (1 + std::abs(row[1].toDouble())), "IMFs + residue != signal");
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
        for (std::size_t i = 0; i < expect.size(); i += 997) QVERIFY(close(rows[i + 1][1].toDouble(), expect[i]));
        const QString h5 = dir.filePath(QStringLiteral("denoised.h5"));
        const QString err = w.exportDenoised(h5, from);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        auto rec = read_recording(h5.toStdString());
        QCOMPARE(rec.samples(), expect.size());
        for (std::size_t i = 0; i < expect.size(); i += 997) QVERIFY(close(rec.channels[0].samples[i], expect[i], 1e-12));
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
    s.estimator = Estimator::Mdev;
    s.tau_grid = QStringLiteral("10/decade");
    s.method = EmdMethod::Ceemdan;
    s.rule = StopRule::SNumber;
    s.sd_threshold = 0.3;
    s.max_imfs = 9;
    s.display = DisplayUnits::Si;
    {
        QSettings qs;
        s.save(qs);
    }
    QSettings qs;
    AnalysisSettings back;
    back.load(qs);
    QVERIFY(back == s);
    QCOMPARE(back.toEmdav().taus.per_decade, 10);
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

int main(int argc, char** argv) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    installDefaultSurfaceFormat();
#endif
    QApplication app(argc, argv);
    TestMainWindow t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_main_window.moc"
