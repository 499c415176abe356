// The ecosystem features of the desktop application, driven through the real window:
// save/reopen a results session (.gyroprint.h5) without recomputing, Export for Kalibr / VINS,
// PDF reports (single and comparison), three-axis recordings analysed per axis in one run,
// ROS 2 bags (.db3 folder, .mcap) through the topic dialog. Pictures of the dialogs and report
// pages go to $GYROPRINT_TEST_SHOTS (if set) to be looked at.
#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMimeData>
#include <QMouseEvent>
#include <QComboBox>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>
#include <fstream>

#include "../core/rosbag/bag_fixtures.hpp"
#include "../support/synthetic.hpp"
#include "charts/adev_chart.hpp"
#include "export/exporters.hpp"
#include "export/kalibr.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"
#include "session/session_file.hpp"
#include "widgets/bag_dialog.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/settings_panel.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

const QString kFog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");
const QString kMems = QStringLiteral(GYROPRINT_DEMO_DIR "/mems_demo.csv");

MainWindow::Options testOptions(bool autoRun = true) {
    MainWindow::Options o;
    o.persist = false;
    o.autoRun = autoRun;
    return o;
}

bool waitIdle(MainWindow& w, int ms = 240000) {
    QElapsedTimer t;
    t.start();
    while (w.busy() && t.elapsed() < ms) QTest::qWait(20);
    QTest::qWait(50);
    return !w.busy();
}

// Shows `w` (dialogs suppressed) and opens the results file `path`: the number of analyses
// that started (0 = reopened without recomputing), -1 if the window or the load hung.
int reopen(MainWindow& w, const QString& path, bool interactive) {
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return -1;
    QSignalSpy started(w.runner(), &AnalysisRunner::started);
    w.openFiles({path}, interactive);
    if (!waitIdle(w)) return -1;
    return int(started.count());
}

void shot(const QImage& img, const QString& name) {
    const QString dir = qEnvironmentVariable("GYROPRINT_TEST_SHOTS");
    if (dir.isEmpty() || img.isNull()) return;
    QDir().mkpath(dir);
    img.save(dir + QLatin1Char('/') + name);
}

// A three-axis recording (rad/s) with a different angle random walk per axis.
QString writeThreeAxis(const QString& dir, std::size_t n = 30000) {
    const QString path = dir + QStringLiteral("/three_axis.csv");
    std::ofstream f(path.toStdString());
    f << "time [s],gx [rad/s],gy [rad/s],gz [rad/s]\n";
    std::vector<std::vector<double>> ax;
    const double arw[3] = {1e-4, 3e-4, 9e-4};
    for (int a = 0; a < 3; ++a) {
        test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = arw[a];
        g.K = 2e-6;
        ax.push_back(test::synthesize_rate(g, n, 11 + a));
    }
    f.precision(12);
    for (std::size_t i = 0; i < n; ++i)
        f << i * 0.01 << ',' << ax[0][i] << ',' << ax[1][i] << ',' << ax[2][i] << '\n';
    return path;
}

// A rosbag2 folder with an Imu topic and a String topic, and the same data as an .mcap file.
std::vector<bagfx::Imu> imuMessages(std::size_t n) {
    auto v = bagfx::imu_series(n, 200);
    const auto w = test::white_noise(3 * n, 5);
    for (std::size_t i = 0; i < n; ++i) {
        v[i].wx = 1e-3 * w[3 * i];
        v[i].wy = 2e-3 * w[3 * i + 1];
        v[i].wz = 4e-3 * w[3 * i + 2];
    }
    return v;
}

QString writeDb3Bag(const QString& dir, const std::vector<bagfx::Imu>& v) {
    const QString bag = dir + QStringLiteral("/rosbag2_test");
    QDir().mkpath(bag);
    std::vector<bagfx::Message> msgs;
    for (std::size_t i = 0; i < v.size(); ++i) {
        msgs.push_back({"/imu/data", bagfx::stamp_ns(v[i]), bagfx::imu_cdr(v[i])});
        if (i % 50 == 0)
            msgs.push_back({"/chatter", bagfx::stamp_ns(v[i]), bagfx::string_cdr("hello")});
    }
    bagfx::write_db3((bag + QStringLiteral("/rosbag2_test_0.db3")).toStdString(),
                     {{"/chatter", "std_msgs/msg/String"}, {"/imu/data", "sensor_msgs/msg/Imu"}},
                     msgs);
    bagfx::write_metadata(bag.toStdString(), {"rosbag2_test_0.db3"});
    return bag;
}

QString writeMcap(const QString& dir, const std::vector<bagfx::Imu>& v) {
    bagfx::McapWriter w;
    const auto chatter = w.channel("/chatter", "std_msgs/msg/String");
    const auto imu = w.channel("/imu/raw", "sensor_msgs/msg/Imu");
    const auto imu2 = w.channel("/imu/filtered", "sensor_msgs/msg/Imu");
    w.begin_chunk(bagfx::McapWriter::Compression::Zstd);
    for (std::size_t i = 0; i < v.size(); ++i) {
        w.message(imu, std::uint64_t(bagfx::stamp_ns(v[i])), bagfx::imu_cdr(v[i]));
        auto f = v[i];
        f.wx *= 0.5;
        f.wy *= 0.5;
        f.wz *= 0.5;
        w.message(imu2, std::uint64_t(bagfx::stamp_ns(v[i])), bagfx::imu_cdr(f));
        if (i % 50 == 0)
            w.message(chatter, std::uint64_t(bagfx::stamp_ns(v[i])), bagfx::string_cdr("hi"));
    }
    w.end_chunk();
    const QString path = dir + QStringLiteral("/imu_test.mcap");
    bagfx::write_file(path.toStdString(), w.finish());
    return path;
}

// Accepts the next modal dialog of type D after `prepare` ran on it.
template <class D>
void whenDialog(std::function<void(D*)> prepare, bool* seen) {
    QTimer::singleShot(200, qApp, [prepare, seen] {
        auto* dlg = qobject_cast<D*>(QApplication::activeModalWidget());
        if (!dlg) {
            for (auto* tl : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<D*>(tl); d && d->isVisible()) dlg = d;
        }
        if (!dlg) return;
        *seen = true;
        prepare(dlg);
    });
}

std::map<QString, QString> yamlFields(const QByteArray& text) {
    std::map<QString, QString> out;
    for (const auto& raw : text.split('\n')) {
        QString line = QString::fromUtf8(raw);
        if (line.startsWith(QLatin1Char('#')) || !line.contains(QLatin1Char(':'))) continue;
        const int hash = line.indexOf(QLatin1Char('#'));
        if (hash >= 0) line = line.left(hash);
        const int colon = line.indexOf(QLatin1Char(':'));
        out[line.left(colon).trimmed()] = line.mid(colon + 1).trimmed();
    }
    return out;
}

}   // namespace

class TestEcosystem : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void saveAndReopenSession();
    void cliResultsReopenWithTheirSettings();
    void kalibrExport();
    void pdfReports();
    void threeAxisPerAxisRun();
    void rosBagsThroughTheTopicDialog();
    void dialogScreenshots();
    void compareLayoutAndDifferenceCamera();
};

void TestEcosystem::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("GyroprintTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_ecosystem"));
    QSettings().clear();
    QVERIFY2(QFile::exists(kFog), qPrintable(kFog));
}

void TestEcosystem::saveAndReopenSession() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("fog.gyroprint.h5"));
    QStringList tableA, tipsA;
    QString notesA;
    std::shared_ptr<const EmdavResult> original;
    AnalysisSettings analysedWith;
    {
        MainWindow w(testOptions());
        w.setSuppressDialogs(true);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // Nothing to save yet.
        QVERIFY(!w.saveResults(path).isEmpty());
        QVERIFY(!QFile::exists(path));
        w.openFiles({kFog}, false);
        QVERIFY(waitIdle(w));
        auto d = w.currentDataset();
        QVERIFY(d && d->result);
        original = d->result;
        analysedWith = d->analysed_with;
        QCOMPARE(w.saveResults(path), QString());
        QVERIFY(QFile::exists(path));
        QVERIFY(isResultsFile(path));
        QVERIFY(!isResultsFile(kFog));
        tableA = w.coefficientTable()->toCsv().split(QLatin1Char('\n'));
        notesA = w.coefficientNotes()->text();
        for (int c = 0; c < w.coefficientTable()->columnCount(); ++c)
            tipsA << w.coefficientTable()->item(0, c)->toolTip();
    }
    auto checkSame = [&](MainWindow& w) {
        auto d = w.currentDataset();
        QVERIFY(d && d->result);
        QVERIFY(d->from_session);
        const auto& r = *d->result;
        QCOMPARE(r.levels.size(), original->levels.size());
        QCOMPARE(r.taus.size(), original->taus.size());
        for (std::size_t l = 0; l < r.levels.size(); ++l)
            for (std::size_t t = 0; t < r.taus.size(); ++t) {
                const double a = original->avar(l, t), b = r.avar(l, t);
                QVERIFY2((std::isnan(a) && std::isnan(b)) || a == b,
                         qPrintable(QStringLiteral("AV differs at level %1 tau %2").arg(l).arg(t)));
            }
        QCOMPARE(r.recommended_level, original->recommended_level);
        QCOMPARE(w.coefficientTable()->toCsv().split(QLatin1Char('\n')), tableA);
        // What the numbers rest on comes back too: bounds, sources, tau ranges, notes (the
        // cells' tooltips) and level 0's curve minimum and sensor features (the notes).
        for (int c = 0; c < tipsA.size(); ++c)
            QCOMPARE(w.coefficientTable()->item(0, c)->toolTip(), tipsA[c]);
        QCOMPARE(w.coefficientNotes()->text(), notesA);
        QVERIFY(d->analysed_with == analysedWith);   // settings came back from the file's JSON
        QCOMPARE(w.adevChart()->curveCount(), int(r.levels.size()));
        QVERIFY(w.fingerprint()->hasSurface());
        // The original signal is rebuilt from IMFs + residue (exports and the IMF viewer work).
        QCOMPARE(d->recording.samples(), std::size_t(60000));
    };
    // Reopen through openFiles (the path of File ▸ Open and the recent list): no analysis runs.
    {
        MainWindow w(testOptions());
        QCOMPARE(reopen(w, path, true), 0);
        checkSame(w);
        QVERIFY(w.currentDataset()->status.contains(QStringLiteral("not recomputed")));
        // A reopened session can be saved again and exported.
        const QString again = dir.filePath(QStringLiteral("again.gyroprint.h5"));
        QCOMPARE(w.saveResults(again), QString());
        QCOMPARE(loadSession(again).result->levels.size(), original->levels.size());
        QCOMPARE(w.exportAvMatrix(dir.filePath(QStringLiteral("av.csv"))), QString());
    }
    // Drag & drop onto the window.
    {
        MainWindow w(testOptions());
        w.setSuppressDialogs(true);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy started(w.runner(), &AnalysisRunner::started);
        QSignalSpy loaded(&w, &MainWindow::datasetLoaded);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(path)});
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 30000);
        QVERIFY(waitIdle(w));
        QCOMPARE(started.count(), 0);
        checkSame(w);
    }
    // Command line: gyroprint FILE.gyroprint.h5 --screenshot (no analysis, exits 0).
    {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        const QString png = dir.filePath(QStringLiteral("session.png"));
        p.start(QStringLiteral(GYROPRINT_GUI),
                {path, QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
                 QStringLiteral("1400x900")});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAll().constData());
        QImage img(png);
        QVERIFY(!img.isNull());
        QVERIFY(imageVariance(img) > 10);
        shot(img, QStringLiteral("session_window.png"));
    }
    // Not a results file: a clear error from the reader.
    QVERIFY_THROWS_EXCEPTION(std::exception, loadSession(kFog));
}

// gyroprint-cli (next to the GUI in the build tree: app/gyroprint-cli, app/gui/gyroprint).
static QString cliPath() {
#ifdef GYROPRINT_CLI
    return QStringLiteral(GYROPRINT_CLI);
#else
    return QFileInfo(QStringLiteral(GYROPRINT_GUI)).absolutePath() +
           QStringLiteral("/../gyroprint-cli");
#endif
}

void TestEcosystem::cliResultsReopenWithTheirSettings() {
    QTemporaryDir dir;
    // A short single-axis recording, analysed by the CLI with settings far from the GUI's defaults.
    const QString rec = dir.filePath(QStringLiteral("rec.csv"));
    {
        test::SyntheticGyro g;
        g.N = 2e-4;
        g.K = 1e-6;
        const auto x = test::synthesize_rate(g, 6000, 21);
        std::ofstream f(rec.toStdString());
        f.precision(12);
        f << "rate [rad/s]\n";
        for (double v : x) f << v << '\n';
    }
    const QString results = dir.filePath(QStringLiteral("cli.gyroprint.h5"));
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(cliPath(), {QStringLiteral("emdav"),          rec,
                        QStringLiteral("--rate"),         QStringLiteral("100"),
                        QStringLiteral("--output"),       dir.filePath(QStringLiteral("out")),
                        QStringLiteral("--results"),      results,
                        QStringLiteral("--estimator"),    QStringLiteral("mdev"),
                        QStringLiteral("--taus"),         QStringLiteral("decade"),
                        QStringLiteral("--stop"),         QStringLiteral("sd"),
                        QStringLiteral("--sd"),           QStringLiteral("0.3"),
                        QStringLiteral("--max-imfs"),     QStringLiteral("5"),
                        QStringLiteral("--max-sifts"),    QStringLiteral("40"),
                        QStringLiteral("--spline"),       QStringLiteral("not-a-knot"),
                        QStringLiteral("--coefficients"), QStringLiteral("slope")});
    QVERIFY2(p.waitForFinished(120000), qPrintable(cliPath()));
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, p.readAll().constData());
    QVERIFY(isResultsFile(results));

    AnalysisSettings expected;
    expected.emdav.estimator = Estimator::Mdev;
    expected.emdav.taus.kind = TauGridKind::Decade;
    expected.emdav.emd.rule = StopRule::Sd;
    expected.emdav.emd.sd_threshold = 0.3;
    expected.emdav.emd.max_imfs = 5;
    expected.emdav.emd.max_sifts = 40;
    expected.emdav.emd.spline = SplineKind::NotAKnot;
    expected.emdav.noise_method = NoiseMethod::Slope;
    // The session code reads the CLI's settings...
    const LoadedSession s = loadSession(results);
    QVERIFY2(s.settingsWarning.isEmpty(), qPrintable(s.settingsWarning));
    QVERIFY(s.settings == expected);
    QVERIFY(s.settingsText.contains(QStringLiteral("\"written_by\":\"gyroprint-cli ")));
    // ...and the window shows them for the reopened dataset, without recomputing.
    {
        MainWindow w(testOptions());
        QCOMPARE(reopen(w, results, false), 0);
        auto d = w.currentDataset();
        QVERIFY(d && d->result && d->from_session);
        QVERIFY(d->analysed_with == expected);
        const QString shown = d->analysed_with.describe();
        // The core's description, the one gyroprint-cli writes into summary.json.
        QCOMPARE(shown, QString::fromStdString(describe_settings(expected.emdav)));
        for (const char* part : {"mdev", "taus decade", "SD<0.3", "cap 40 sifts", "not-a-knot",
                                 "IMF cap 5", "slope coefficients"})
            QVERIFY2(shown.contains(QLatin1String(part)), qPrintable(shown));
        // The settings panel takes the file's settings, the hidden EMD ones included: the result
        // is current (no "settings changed"), and the advanced fields show the cap and spline.
        QVERIFY(w.analysisSettings() == expected);
        auto* maxSifts = w.findChild<QSpinBox*>(QStringLiteral("maxSiftsSpin"));
        auto* spline = w.findChild<QComboBox*>(QStringLiteral("splineCombo"));
        QVERIFY(maxSifts && spline);
        QCOMPARE(maxSifts->value(), 40);
        QCOMPARE(SplineKind(spline->currentData().toInt()), SplineKind::NotAKnot);
        QVERIFY(maxSifts->isVisibleTo(&w));   // non-default advanced settings are never folded away
        // A change in an advanced field is a settings change like any other.
        maxSifts->setValue(41);
        QCOMPARE(w.analysisSettings().emdav.emd.max_sifts, 41);
        QVERIFY(!(w.analysisSettings() == d->analysed_with));
        maxSifts->setValue(40);
        // Saved again by the GUI: the same schema, the same settings.
        const QString again = dir.filePath(QStringLiteral("gui.gyroprint.h5"));
        QCOMPARE(w.saveResults(again), QString());
        const LoadedSession g = loadSession(again);
        QVERIFY(g.settings == expected);
        QVERIFY(
            g.settingsText.contains(QStringLiteral("\"schema\":\"gyroprint-analysis-settings\"")));
        const auto core = read_emdav_results(again.toStdString());
        QVERIFY(core.settings && core.settings->analysis.emd.max_sifts == 40);
    }
    // A file of the older CLI (plain-text settings) still opens, with the defaults and a warning.
    const SavedResults saved = read_emdav_results(results.toStdString());
    const QString old = dir.filePath(QStringLiteral("old.gyroprint.h5"));
    write_emdav_results(
        old.toStdString(), saved.result,
        {rec.toStdString(), "", "rate", "mdev, taus decade, SD<0.3 (ratio of sums)"});
    const LoadedSession o = loadSession(old);
    QVERIFY(o.settings == AnalysisSettings{});
    QVERIFY2(o.settingsWarning.contains(QStringLiteral("older Gyroprint")) &&
                 o.settingsWarning.contains(QStringLiteral("defaults")) &&
                 o.settingsWarning.contains(old),
             qPrintable(o.settingsWarning));
    QCOMPARE(o.result->levels.size(), saved.result.levels.size());
    // The GUI-only JSON of earlier GUI files keeps its settings, no warning.
    const QString legacy = dir.filePath(QStringLiteral("legacy.gyroprint.h5"));
    write_emdav_results(legacy.toStdString(), saved.result,
                        {rec.toStdString(), "", "rate",
                         "{\"format\":\"gyroprint-gui-settings/"
                         "1\",\"estimator_id\":2,\"tau_grid\":\"decade\",\"emd_method_id\":0,"
                         "\"stop_rule_id\":1,\"sd_threshold\":0.3,\"max_imfs\":5,\"ensemble_"
                         "trials\":50,\"coefficient_method\":\"slope\"}"});
    const LoadedSession l = loadSession(legacy);
    QVERIFY2(l.settingsWarning.isEmpty(), qPrintable(l.settingsWarning));
    QVERIFY(l.settings.emdav.estimator == Estimator::Mdev &&
            l.settings.emdav.emd.sd_threshold == 0.3 &&
            l.settings.emdav.noise_method == NoiseMethod::Slope);
}

void TestEcosystem::kalibrExport() {
    QTemporaryDir dir;
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!w.exportKalibr(dir.filePath(QStringLiteral("none.yaml"))).isEmpty());
    ReadOptions o;
    o.unit = RateUnit::RadPerSec;
    w.openFile(writeThreeAxis(dir.path()), o);
    QVERIFY(waitIdle(w));   // axis x analysed by the auto run
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    // Only x analysed: y and z are listed as not analysed.
    const QString one = dir.filePath(QStringLiteral("one.yaml"));
    QCOMPARE(w.exportKalibr(one), QString());
    QFile f1(one);
    QVERIFY(f1.open(QIODevice::ReadOnly));
    const QByteArray t1 = f1.readAll();
    QVERIFY(t1.contains("gy: not analysed"));
    w.runAllAxes();
    QVERIFY(waitIdle(w));
    QCOMPARE(d->analysedAxes(), 3);
    const QString path = dir.filePath(QStringLiteral("imu.yaml"));
    QCOMPARE(w.exportKalibr(path), QString());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    const auto fields = yamlFields(text);
    QVERIFY(fields.count(QStringLiteral("gyroscope_noise_density")));
    QVERIFY(fields.count(QStringLiteral("gyroscope_random_walk")));
    QCOMPARE(fields.at(QStringLiteral("update_rate")).toDouble(), 100.0);
    double nMax = 0, kMax = 0;
    bool anyK = false;
    for (int a = 0; a < 3; ++a) {
        const auto& c = d->axis_results[a]->levels[0].coefficients;
        QVERIFY(c.N.value);
        nMax = std::max(nMax, *c.N.value);
        if (c.K.value) {
            anyK = true;
            kMax = std::max(kMax, *c.K.value);
        }
        QVERIFY(text.contains("#   g" + QByteArray(1, "xyz"[a]) + ": noise density "));
    }
    bool ok = false;
    const double n = fields.at(QStringLiteral("gyroscope_noise_density")).toDouble(&ok);
    QVERIFY(ok);
    QVERIFY2(std::abs(n - nMax) <= 1e-6 * nMax,
             qPrintable(QStringLiteral("%1 vs %2").arg(n).arg(nMax)));
    // The largest axis (gz, ARW 9e-4 rad/sqrt(s)) is written, in rad/s/sqrt(Hz).
    QVERIFY2(n > 6e-4 && n < 1.3e-3, qPrintable(QString::number(n)));
    const QString k = fields.at(QStringLiteral("gyroscope_random_walk"));
    if (anyK)
        QVERIFY(std::abs(k.toDouble() - kMax) <= 1e-6 * kMax);
    else {
        QCOMPARE(k, QStringLiteral(".nan"));
        QVERIFY(text.contains("gyroscope_random_walk is not observable"));
    }
    // Not observable: a short white-noise-only axis gives .nan + the comment.
    Dataset white;
    white.recording.sample_rate_hz = 50;
    white.recording.channels.push_back({"wx", RateUnit::RadPerSec, {}});
    auto r = std::make_shared<EmdavResult>(*d->axis_results[0]);
    for (auto& lv : r->levels) lv.coefficients.K.value.reset();
    white.storeResult(0, r, d->analysed_with);
    const auto wf = yamlFields(kalibrYaml(white));
    QCOMPARE(wf.at(QStringLiteral("gyroscope_random_walk")), QStringLiteral(".nan"));
    QVERIFY(kalibrYaml(white).contains("gyroscope_random_walk is not observable"));
}

void TestEcosystem::pdfReports() {
    QTemporaryDir dir;
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!w.exportPdfReport(dir.filePath(QStringLiteral("none.pdf"))).isEmpty());
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("none.pdf"))));
    QVERIFY(w.openDemo());
    QVERIFY(waitIdle(w));
    w.selectLevel(3);
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    QCOMPARE(w.exportPdfReport(pdf), QString());
    auto checkPdf = [&](const QString& p) {
        QFile f(p);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(5);
        QCOMPARE(head, QByteArray("%PDF-"));
        QVERIFY2(f.size() > 50 * 1024 && f.size() < 40 * 1024 * 1024,
                 qPrintable(QString::number(f.size())));
        f.seek(0);
        const QByteArray all = f.readAll();
        const qsizetype pages = all.count("/Type /Page") - all.count("/Type /Pages");
        QCOMPARE(pages, qsizetype(2));
        QVERIFY(all.trimmed().endsWith("%%EOF"));
    };
    checkPdf(pdf);
    const QString cmp = dir.filePath(QStringLiteral("comparison.pdf"));
    QCOMPARE(w.exportComparisonPdf(cmp), QString());
    checkPdf(cmp);
    // Previews of the same pages (what the PDF draws), not blank, for looking at.
    for (int page = 0; page < 2; ++page) {
        const QImage a = w.reportPreview(page, 1240);
        QVERIFY(imageVariance(a) > 50);
        shot(a, QStringLiteral("report_page%1.png").arg(page + 1));
        const QImage b = w.reportPreview(page, 1240, true);
        QVERIFY(imageVariance(b) > 50);
        shot(b, QStringLiteral("compare_report_page%1.png").arg(page + 1));
    }
    // The real PDF rendered by poppler, when installed.
    const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
    if (pdftoppm.isEmpty()) {
        qInfo("pdftoppm not installed: the PDF is not rasterised");
    } else {
        for (const auto& [file, name] : {std::pair{pdf, QStringLiteral("pdf_page")},
                                         std::pair{cmp, QStringLiteral("pdf_compare_page")}}) {
            const QString out = dir.filePath(name);
            QProcess p;
            p.start(pdftoppm, {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("100"),
                               QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                               QStringLiteral("2"), file, out});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitCode(), 0);
            for (int page = 1; page <= 2; ++page) {
                QImage img(out + QStringLiteral("-%1.png").arg(page));
                QVERIFY2(!img.isNull(), qPrintable(out));
                QVERIFY(std::abs(double(img.height()) / img.width() - 297.0 / 210.0) < 0.02);
                QVERIFY(imageVariance(img) > 50);
                shot(img, QStringLiteral("%1%2_poppler.png").arg(name).arg(page));
            }
        }
    }
}

void TestEcosystem::threeAxisPerAxisRun() {
    QTemporaryDir dir;
    MainWindow w(testOptions(false));
    w.setSuppressDialogs(true);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    ReadOptions o;
    o.unit = RateUnit::RadPerSec;
    w.openFile(writeThreeAxis(dir.path()), o);
    QVERIFY(waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d);
    QCOMPARE(int(d->recording.channels.size()), 3);
    QTabBar* tabs = w.axisTabs();
    QVERIFY(tabs->isVisible());
    QCOMPARE(tabs->count(), 3);
    QCOMPARE(tabs->tabText(1), QStringLiteral("gy"));
    // One run analyses every axis (one started signal, progress across the axes).
    QSignalSpy started(w.runner(), &AnalysisRunner::started);
    QSignalSpy finished(w.runner(), &AnalysisRunner::finished);
    QSignalSpy progress(w.runner(), &AnalysisRunner::progress);
    auto* all = w.findChild<QPushButton*>(QStringLiteral("allAxesButton"));
    QVERIFY(all && all->isVisible());
    QTest::mouseClick(all, Qt::LeftButton);
    QVERIFY(waitIdle(w));
    QCOMPARE(started.count(), 1);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(d->analysedAxes(), 3);
    bool sawAxisStage = false;
    for (const auto& args : progress)
        sawAxisStage |= args.at(1).toString().contains(QStringLiteral("axis gz (3/3)"));
    QVERIFY(sawAxisStage);
    // Switching the axis tab switches every view to that axis' result, no recomputation.
    std::vector<double> arw;
    for (int a = 0; a < 3; ++a) {
        tabs->setCurrentIndex(a);
        QCOMPARE(d->axis, a);
        QCOMPARE(d->result, d->axis_results[a]);
        QCOMPARE(w.settingsPanel()->axis(), a);
        QVERIFY(w.fingerprint()->hasSurface());
        QVERIFY(w.coefficientTable()->rowCount() > 2);
        arw.push_back(*d->result->levels[0].coefficients.N.value);
        if (a == 2) shot(w.renderWindow(), QStringLiteral("three_axis_window.png"));
    }
    QCOMPARE(started.count(), 1);
    // ARW 1e-4, 3e-4, 9e-4 rad/sqrt(s): each axis has its own result.
    QVERIFY2(arw[0] < arw[1] && arw[1] < arw[2],
             qPrintable(QStringLiteral("%1 %2 %3").arg(arw[0]).arg(arw[1]).arg(arw[2])));
    QVERIFY(std::abs(arw[2] / 9e-4 - 1) < 0.2);
    // The settings panel's axis combo drives the tabs too.
    auto* combo = w.settingsPanel()->findChild<QComboBox*>(QStringLiteral("axisCombo"));
    QVERIFY(combo);
    combo->setCurrentIndex(1);
    QCOMPARE(tabs->currentIndex(), 1);
    QCOMPARE(d->result, d->axis_results[1]);
    // Cancel an all-axes run midway: the GUI stays responsive, finished axes are kept.
    auto* method = w.settingsPanel()->findChild<QComboBox*>(QStringLiteral("methodCombo"));
    method->setCurrentIndex(method->findData(int(EmdMethod::Eemd)));
    QSignalSpy cancelled(w.runner(), &AnalysisRunner::cancelled);
    auto before = d->axis_results;
    w.runAllAxes();
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() > 0, 30000);
    QTest::qWait(300);
    QVERIFY(w.busy());
    w.cancelRun();
    QVERIFY(waitIdle(w, 60000));
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(d->analysedAxes(), 3);
    QCOMPARE(d->result, d->axis_results[1]);
}

void TestEcosystem::rosBagsThroughTheTopicDialog() {
    QTemporaryDir dir;
    const auto v = imuMessages(4000);
    const QString bag = writeDb3Bag(dir.path(), v);
    const QString mcap = writeMcap(dir.path(), v);
    QVERIFY(looks_like_bag(bag.toStdString()));
    // The dialog lists the topics; only the Imu topic can be chosen.
    {
        BagDialog dlg(bag);
        QVERIFY(dlg.valid());
        QCOMPARE(dlg.topicList()->topLevelItemCount(), 2);
        QCOMPARE(dlg.topic(), QStringLiteral("/imu/data"));
        QVERIFY(!dlg.selectTopic(QStringLiteral("/chatter")));
        QCOMPARE(dlg.topicList()->topLevelItem(1)->text(2), QStringLiteral("4000"));
    }
    MainWindow w(testOptions(false));
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // Interactive open of the bag folder: the real dialog, accepted with a label.
    bool seen = false;
    whenDialog<BagDialog>(
        [](BagDialog* dlg) {
            dlg->findChild<QLineEdit*>(QStringLiteral("bagLabel"))
                ->setText(QStringLiteral("robot IMU"));
            shot(dlg->grab().toImage(), QStringLiteral("bag_dialog_db3.png"));
            dlg->accept();
        },
        &seen);
    QSignalSpy loaded(&w, &MainWindow::datasetLoaded);
    QSignalSpy failed(&w, &MainWindow::loadFailed);
    w.openFiles({bag}, true);
    QVERIFY(seen);
    QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 30000);
    QVERIFY(waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d);
    QCOMPARE(d->recording.samples(), std::size_t(4000));
    QCOMPARE(int(d->recording.channels.size()), 3);
    QCOMPARE(QString::fromStdString(d->recording.label), QStringLiteral("robot IMU"));
    QVERIFY(std::abs(d->recording.sample_rate_hz - 200) < 1e-6);
    QCOMPARE(d->recording.channels[1].samples[7], v[7].wy);
    QCOMPARE(w.axisTabs()->count(), 3);
    // The MCAP with two Imu topics: the user picks the second one.
    seen = false;
    whenDialog<BagDialog>(
        [](BagDialog* dlg) {
            QCOMPARE(dlg->topicList()->topLevelItemCount(), 3);
            QVERIFY(dlg->selectTopic(QStringLiteral("/imu/filtered")));
            shot(dlg->grab().toImage(), QStringLiteral("bag_dialog_mcap.png"));
            dlg->accept();
        },
        &seen);
    w.openFiles({mcap}, true);
    QVERIFY(seen);
    QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 2, 30000);
    QVERIFY(waitIdle(w));
    auto m = w.datasets()->at(1);
    QCOMPARE(m->recording.samples(), std::size_t(4000));
    QCOMPARE(m->recording.channels[0].samples[11], 0.5 * v[11].wx);
    // Without a dialog (command line, recent list) two Imu topics are an error naming them.
    w.setSuppressDialogs(true);
    w.openFiles({mcap}, false);
    QVERIFY(waitIdle(w));
    QCOMPARE(failed.count(), 1);
    // ...and a bag with a single Imu topic opens directly.
    w.openFiles({bag}, false);
    QVERIFY(waitIdle(w));
    QCOMPARE(w.datasets()->rowCount(), 3);
}

void TestEcosystem::dialogScreenshots() {
    // The import dialog of a text recording, for looking at.
    ImportDialog dlg(kFog);
    QVERIFY(dlg.valid());
    dlg.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dlg));
    QTest::qWait(100);
    const QImage img = dlg.grab().toImage();
    QVERIFY(imageVariance(img) > 10);
    shot(img, QStringLiteral("import_dialog.png"));
}

void TestEcosystem::compareLayoutAndDifferenceCamera() {
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1200, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openDemo());
    QVERIFY(waitIdle(w));
    qInfo("main layout: window %d px wide, minimum %d px", w.width(), w.minimumSizeHint().width());
    w.compare(w.datasets()->at(0)->id, w.datasets()->at(1)->id);
    QTest::qWait(300);
    w.resize(1200, 850);
    QTest::qWait(300);
    // The comparison fits a 1200 px wide window (it needed ~1295 px).
    const int minW = w.minimumSizeHint().width();
    qInfo("compare layout minimum width: %d px", minW);
    QVERIFY2(minW <= 1150, qPrintable(QString::number(minW)));
    QCOMPARE(w.width(), 1200);
    shot(w.renderWindow(), QStringLiteral("compare_1200.png"));
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    // Dragging the difference surface moves A and B too (relay over the one-partner link).
    CompareView* c = w.compareView();
    QWidget* gl = c->paneDiff()->glWidget();
    QVERIFY(gl && gl->isVisible());
    const QSize sz(320, 240);
    const QImage a0 = c->paneA()->renderImage(sz), b0 = c->paneB()->renderImage(sz);
    const QPoint p0(gl->width() / 2, gl->height() / 2);
    QMouseEvent press(QEvent::MouseButtonPress, p0, gl->mapToGlobal(p0), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(gl, &press);
    for (int i = 1; i <= 10; ++i) {
        const QPoint p = p0 + QPoint(12 * i, 3 * i);
        QMouseEvent move(QEvent::MouseMove, p, gl->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(gl, &move);
        QTest::qWait(10);
    }
    const QPoint p1 = p0 + QPoint(120, 30);
    QMouseEvent release(QEvent::MouseButtonRelease, p1, gl->mapToGlobal(p1), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(gl, &release);
    QTest::qWait(100);
    const QImage a1 = c->paneA()->renderImage(sz), b1 = c->paneB()->renderImage(sz);
    QVERIFY2(a0 != a1, "A did not follow the difference surface");
    QVERIFY2(b0 != b1, "B did not follow the difference surface");
    shot(w.renderWindow(), QStringLiteral("compare_after_drag.png"));
#endif
}

QTEST_MAIN(TestEcosystem)
#include "tst_ecosystem.moc"
