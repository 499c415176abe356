// Reliability, GUI level: every file of the hostile-input corpus tests/data/bad/
// opened in the real main window through openFiles(paths, true), where File > Open (after its
// file dialog) and a drop on the window end: import dialog for text files, load on a worker
// thread, error dialog. (A QDropEvent alone sent with QCoreApplication::sendEvent reaches no
// widget: QApplication delivers a drop only to the widget that accepted the drag enter/move
// before it. tst_main_window::dropOnTheWindow sends the whole sequence; the drop handler only
// queues openFiles(paths, true).)
// For each file, as listed in tests/data/bad/expectations.tsv (rows without extra arguments):
//  - a file every command rejects: exactly one QMessageBox whose text names the file and holds
//    every expected fragment (line ":N:", dataset, what was expected); no dataset added;
//  - a file every command accepts: no message box, one dataset more, finite samples;
//  - a file only some commands accept (2 and 4 samples): the GUI needs 16 samples, so a box
//    naming the file;
//  - always: the application does not crash, and the demo dataset loaded first stays the
//    current one with its EMDAV result untouched (same object, same numbers).
// Text files go through the import dialog, which the test accepts with its defaults (OK). A file
// the reader refuses for want of a setting the file does not give (no time column and no rate
// in its comments, a time column without a unit that fits several) keeps the dialog's OK
// disabled with a hint naming that setting: the drop ends with the dialog cancelled, no box and
// no dataset; the same file opened without the dialog (command line, recent files) gets one box
// with the reader's message, as above.
// The corrupt results files of tests/data/bad/results/ (see expectations.tsv and generate.py
// there) go the same way: the load worker probes each HDF5 file (/gyroprint@kind, in the helper
// process) and opens a results file as a session, anything else as a recording; each must give
// one box naming the file with the message of the path it took (read_emdav_results' for a
// session, the CLI's for a recording), or load without a box. The file on which libhdf5 loops
// (results_libhdf5_hang_fuzz.h5) must not freeze the window: the event loop keeps ticking while
// it loads, the window shows it is busy, the Cancel button makes it idle and the helper process
// gyroprint-hdf5-reader ends; left alone, the load fails by itself after the helper's timeout.
#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include <unistd.h>

#include "main/main_window.hpp"
#include "session/dataset.hpp"
#include "session/session_file.hpp"
#include "widgets/settings_panel.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

const QString kBad = QStringLiteral(GYROPRINT_TEST_DATA "/bad");
const QString kFog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");

enum class Want { Reject, Accept, NeedsMoreSamples };

// The files whose import dialog must keep OK disabled, and the words of its hint.
const std::map<QString, QString> kNeedsSetting{
    {QStringLiteral("constant_no_time.txt"), QStringLiteral("enter the sample rate")},
    {QStringLiteral("short_for_emd.txt"), QStringLiteral("enter the sample rate")},
    {QStringLiteral("rates_conflict.txt"), QStringLiteral("different sample rates")},
    {QStringLiteral("time_ms_unitless.csv"), QStringLiteral("choose the time unit")}};

struct FileExpectation {
    Want want = Want::Accept;
    QStringList fragments;
};

// expectations.tsv, reduced to what the GUI's default import must do with each file.
std::map<QString, FileExpectation> gui_expectations() {
    std::map<QString, FileExpectation> out;
    std::map<QString, std::pair<int, int>> counts;   // file -> (rows accepting, rows rejecting)
    QFile f(kBad + "/expectations.tsv");
    if (!f.open(QIODevice::ReadOnly)) return out;
    for (const QString& line : QString::fromUtf8(f.readAll()).split('\n')) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        const auto cells = line.split('\t');
        if (cells.size() < 3 || (cells.size() > 4 && !cells[4].trimmed().isEmpty()))
            continue;   // options given
        auto& c = counts[cells[0]];
        if (cells[2].toInt() == 0) {
            ++c.first;
        } else {
            ++c.second;
            if (cells[1] == "*" && cells.size() > 3)
                out[cells[0]].fragments = cells[3].split('|', Qt::SkipEmptyParts);
        }
    }
    for (const auto& [file, c] : counts)
        out[file].want = c.second == 0  ? Want::Accept
                         : c.first == 0 ? Want::Reject
                                        : Want::NeedsMoreSamples;
    return out;
}

// tests/data/bad/results/expectations.tsv, per file: read_emdav_results' message (the last
// column of the file's first row; "!" = helper only; "|" separates alternatives; empty = the
// file reads back) and what gyroprint-cli allan without options gives (its status and the
// "|"-separated fragments of its message), i.e. what reading the file as a recording gives.
struct ResultsExpectation {
    QStringList session;   // alternatives; empty = reads back
    int cliStatus = 0;
    QStringList recording;   // all of them
};

const QString kResultsDir = kBad + "/results";
const QString kHangFile = QStringLiteral("results_libhdf5_hang_fuzz.h5");
// The longest the GUI event loop may stall while that file loads. A GUI thread waiting on
// libhdf5 or its helper would stall for the whole hang (30 s, the helper's timeout); a loaded
// 2-core machine (two CPU hogs plus the looping helper) showed up to ~200 ms (window repaints
// under llvmpipe), unloaded up to ~80 ms.
constexpr qint64 kMaxGapMs = 300;

std::map<QString, ResultsExpectation> results_expectations() {
    std::map<QString, ResultsExpectation> out;
    QFile f(kResultsDir + "/expectations.tsv");
    if (!f.open(QIODevice::ReadOnly)) return out;
    for (const QString& line : QString::fromUtf8(f.readAll()).split('\n')) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        const auto cells = line.split('\t');
        if (cells.size() < 3) continue;
        const bool first = !out.count(cells[0]);
        auto& e = out[cells[0]];
        if (first && cells.size() > 5) {
            QString api = cells[5].trimmed();
            if (api.startsWith('!')) api.remove(0, 1);
            e.session = api.split('|', Qt::SkipEmptyParts);
        }
        if (cells.size() > 4 && !cells[4].trimmed().isEmpty()) continue;   // options given
        e.cliStatus = cells[2].toInt();
        if (cells.size() > 3) e.recording = cells[3].split('|', Qt::SkipEmptyParts);
    }
    return out;
}

// The helper processes (gyroprint-hdf5-reader) this process has started and not yet reaped,
// zombies included: "pid state" each.
QStringList helper_children() {
    QStringList out;
    const QString self = QString::number(::getpid());
    for (const QString& pid :
         QDir(QStringLiteral("/proc")).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        if (pid.isEmpty() || !pid.front().isDigit()) continue;
        QFile st(QStringLiteral("/proc/%1/stat").arg(pid));
        if (!st.open(QIODevice::ReadOnly)) continue;
        const QString s = QString::fromLatin1(st.readAll());
        const int open = s.indexOf('('), close = s.lastIndexOf(')');
        if (open < 0 || close < open) continue;
        const QString comm = s.mid(open + 1, close - open - 1);   // at most 15 characters
        const QStringList rest = s.mid(close + 2).split(' ');
        if (rest.size() < 2 || rest[1] != self ||
            !QStringLiteral("gyroprint-hdf5-reader").startsWith(comm))
            continue;
        out << pid + ' ' + rest[0];
    }
    return out;
}

// The GUI event loop's heartbeat: a 20 ms timer; the longest gap between two ticks.
class Heartbeat {
public:
    Heartbeat() {
        timer_.setTimerType(Qt::PreciseTimer);
        timer_.setInterval(20);
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            const qint64 now = clock_.elapsed();
            if (now - last_ > maxGap) {
                maxGap = now - last_;
                maxGapAt = last_;
            }
            last_ = now;
            ++ticks;
        });
    }
    void start() {
        maxGap = 0;
        maxGapAt = 0;
        ticks = 0;
        clock_.start();
        last_ = 0;
        timer_.start();
    }
    void stop() {
        if (clock_.elapsed() - last_ > maxGap) {
            maxGap = clock_.elapsed() - last_;
            maxGapAt = last_;
        }
        timer_.stop();
    }
    qint64 elapsed() const { return clock_.elapsed(); }
    qint64 maxGap = 0;     // ms
    qint64 maxGapAt = 0;   // ms after start() that gap began
    int ticks = 0;

private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = 0;
};

// The visible modal dialogs, handled as a user would (ui_test_support.hpp): message boxes are
// recorded and closed, the import dialog is accepted with OK.
using DialogDriver = gp::ui::test::DialogWatcher;

}   // namespace

class TestBadInputGui : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> w;
    DatasetPtr demo;
    std::shared_ptr<const EmdavResult> demoResult;
    std::vector<double> demoAdev;   // level 0 deviations
    std::unique_ptr<DialogDriver> driver;

    // Waits until the drop has been handled: the queued open ran (a box, a dialog or a new
    // dataset appeared), nothing is loading or analysing and no dialog is open.
    // `blockedBefore`: the import dialogs cancelled for a disabled OK before the open (the open
    // runs the dialog before it returns, so that count is taken by the caller).
    bool settle(int boxesBefore, int datasetsBefore,
                int blockedBefore = std::numeric_limits<int>::max(), int ms = 60000) {
        QElapsedTimer t;
        t.start();
        bool started = false;
        while (t.elapsed() < ms) {
            QTest::qWait(20);
            started = started || driver->boxes.size() > boxesBefore ||
                      w->datasets()->rowCount() > datasetsBefore ||
                      driver->blockedImports.size() > blockedBefore;
            if (qEnvironmentVariableIsSet("GP_DEBUG_GUI_TEST"))
                qInfo("t=%lld started=%d busy=%d modal=%s boxes=%d", t.elapsed(), int(started),
                      int(w->busy()),
                      QApplication::activeModalWidget()
                          ? qPrintable(QApplication::activeModalWidget()->metaObject()->className())
                          : "-",
                      int(driver->boxes.size()));
            if (started && !w->busy() && !QApplication::activeModalWidget()) {
                QTest::qWait(60);   // a box raised right after the load finished
                if (!w->busy() && !QApplication::activeModalWidget()) return true;
            }
        }
        return false;
    }

    // Lets the window finish what earlier steps queued before the heartbeat is measured: run
    // right after initTestCase, the first paint of the demo's views stalls the GUI thread for
    // 0.6-0.9 s (llvmpipe), which is not the load under test. Prints that figure.
    static void warmUp(Heartbeat& hb) {
        hb.start();
        QTest::qWait(1000);
        hb.stop();
        qInfo("before the open: longest GUI gap %lld ms (from +%lld ms) in 1 s", hb.maxGap,
              hb.maxGapAt);
    }

    void expectDemoIntact() {
        QVERIFY(w->currentDataset() == demo);
        QVERIFY(demo->result == demoResult);
        QCOMPARE(demo->recording.samples(),
                 std::size_t(demo->recording.channels[0].samples.size()));
        const auto& curve = demo->result->levels.at(0).curve;
        QCOMPARE(curve.size(), demoAdev.size());
        for (std::size_t i = 0; i < curve.size(); ++i) QCOMPARE(curve[i].dev, demoAdev[i]);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        MainWindow::Options o;
        o.persist = false;
        w = std::make_unique<MainWindow>(o);
        w->resize(1200, 850);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        w->openFile(kFog, {});
        QElapsedTimer t;
        t.start();
        while ((w->busy() || w->datasets()->rowCount() == 0) && t.elapsed() < 300000)
            QTest::qWait(20);
        QCOMPARE(w->datasets()->rowCount(), 1);
        demo = w->currentDataset();
        QVERIFY(demo && demo->result);
        demoResult = demo->result;
        for (const auto& p : demo->result->levels.at(0).curve) demoAdev.push_back(p.dev);
        driver = std::make_unique<DialogDriver>();
    }

    void everyCorpusFileIsCovered() {
        const auto exp = gui_expectations();
        const auto files = QDir(kBad).entryList(QDir::Files, QDir::Name);
        for (const QString& f : files) {
            if (f == "expectations.tsv" || f.endsWith(".py") || f.endsWith(".c") ||
                f.endsWith(".md"))
                continue;
            QVERIFY2(exp.count(f), qPrintable(f + ": no row without options in expectations.tsv"));
        }
    }

    void dropFile_data() {
        QTest::addColumn<QString>("file");
        for (const auto& [file, e] : gui_expectations()) QTest::newRow(qPrintable(file)) << file;
    }
    void dropFile() {
        QFETCH(QString, file);
        const FileExpectation e = gui_expectations().at(file);
        const QString path = kBad + "/" + file;
        const int boxes = int(driver->boxes.size());
        const int rows = w->datasets()->rowCount(), blocked = int(driver->blockedImports.size());
        // File > Open ends in openFiles(files, true) (after the file dialog), as does a drop.
        w->openFiles({path}, true);
        QVERIFY2(settle(boxes, rows, blocked),
                 qPrintable(file + ": the drop was not handled within 60 s"));
        const QStringList hints = driver->blockedImports.mid(blocked);
        if (const auto need = kNeedsSetting.find(file); need != kNeedsSetting.end()) {
            // The dialog said what to enter and did not let the file through: no box after it.
            QVERIFY2(driver->boxes.size() == boxes,
                     qPrintable(file + ": a box after the import dialog: " +
                                driver->boxes.mid(boxes).join(" | ")));
            QVERIFY2(
                hints.size() == 1,
                qPrintable(file + QStringLiteral(": %1 blocked import dialogs").arg(hints.size())));
            QVERIFY2(
                hints.front().contains(need->second),
                qPrintable(file + ": the hint lacks \"" + need->second + "\": " + hints.front()));
            QCOMPARE(w->datasets()->rowCount(), rows);
            // Without the dialog (command line, recent files): the reader's message in a box.
            w->openFiles({path}, false);
            QVERIFY2(settle(boxes, rows),
                     qPrintable(file + ": the open was not handled within 60 s"));
        } else {
            QVERIFY2(
                hints.isEmpty(),
                qPrintable(file + ": the import dialog kept OK disabled: " + hints.join(" | ")));
        }
        const QStringList shown = driver->boxes.mid(boxes);
        if (e.want == Want::Accept) {
            QVERIFY2(shown.isEmpty(),
                     qPrintable(file + ": unexpected dialog: " + shown.join(" | ")));
            QCOMPARE(w->datasets()->rowCount(), rows + 1);
            const auto d = w->datasets()->all().back();
            QCOMPARE(QFileInfo(d->path).fileName(), file);
            for (const auto& c : d->recording.channels)
                for (double v : c.samples) QVERIFY(std::isfinite(v));
        } else {
            QCOMPARE(w->datasets()->rowCount(), rows);
            QVERIFY2(shown.size() == 1,
                     qPrintable(file + QStringLiteral(": %1 dialogs: ").arg(shown.size()) +
                                shown.join(" | ")));
            const QString msg = shown.front();
            QVERIFY2(msg.contains(file), qPrintable("the dialog does not name the file: " + msg));
            for (const QString& frag : e.fragments)
                QVERIFY2(msg.contains(frag),
                         qPrintable("the dialog lacks \"" + frag + "\": " + msg));
            if (e.want == Want::NeedsMoreSamples)
                QVERIFY2(msg.contains("16 samples"), qPrintable(msg));
        }
        expectDemoIntact();
    }

    // File > Open of several files at once (bad and good mixed): one box per bad file, the good
    // ones load, in order.
    void openSeveralAtOnce() {
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        w->openFiles({kBad + "/h5_nan.h5", kBad + "/valid_canonical.csv", kBad + "/empty.csv",
                      kBad + "/h5_valid.h5"},
                     true);
        QElapsedTimer t;
        t.start();
        while ((w->busy() || QApplication::activeModalWidget() ||
                w->datasets()->rowCount() < rows + 2) &&
               t.elapsed() < 60000)
            QTest::qWait(20);
        QTest::qWait(100);
        const QStringList shown = driver->boxes.mid(boxes);
        QCOMPARE(w->datasets()->rowCount(), rows + 2);
        QCOMPARE(shown.size(), 2);
        QVERIFY2(shown.join('\n').contains("h5_nan.h5") && shown.join('\n').contains("empty.csv"),
                 qPrintable(shown.join(" | ")));
        expectDemoIntact();
    }

    // Cancel during a load (the settings panel's Cancel button and Analysis > Cancel both call
    // cancelRun): the reader stops, no dataset and no error box appear, the status bar says so,
    // and the demo stays as it was. The file is large enough (~100 MB) that the load is still
    // running when Cancel is pressed.
    void cancelWhileLoading() {
        const QString big = QDir::temp().filePath(
            QStringLiteral("gyroprint_cancel_load_%1.txt").arg(QCoreApplication::applicationPid()));
        {
            QFile f(big);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray chunk;
            for (int i = 0; i < 100000; ++i)
                chunk += QByteArray::number(1e-3 * ((i * 7919) % 1000 - 500), 'e', 6) + '\n';
            for (int k = 0; k < 80; ++k) QVERIFY(f.write(chunk) == chunk.size());
        }
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        QSignalSpy failed(w.get(), &MainWindow::loadFailed);
        ReadOptions opts;
        opts.rate_hz = 100.0;
        // Cancel right away: the reader is on its worker thread (the GUI thread can be busy
        // for longer than the whole read, so a wait here would make the test racy); it checks
        // the flag while parsing and once more after, so the load cannot complete.
        w->openFile(big, opts);
        QVERIFY(w->busy());
        QElapsedTimer t;
        t.start();
        w->cancelRun();
        qint64 signalled = -1;
        while (w->busy() && t.elapsed() < 10000) {
            QTest::qWait(5);
            if (signalled < 0 && !failed.isEmpty()) signalled = t.elapsed();
        }
        const qint64 latency = t.elapsed();
        qInfo("load cancelled: reported after %lld ms, idle after %lld ms", signalled, latency);
        QFile::remove(big);
        QVERIFY(!w->busy());
        QCOMPARE(failed.count(), 1);
        QCOMPARE(failed.at(0).at(1).toString(), QStringLiteral("cancelled"));
        QCOMPARE(w->datasets()->rowCount(), rows);
        QTest::qWait(100);
        QCOMPARE(int(driver->boxes.size()), boxes);
        expectDemoIntact();
    }

    // ---- the corrupt results files (tests/data/bad/results/)

    void resultsCorpusIsCovered() {
        const auto exp = results_expectations();
        const auto files = QDir(kResultsDir).entryList({"*.h5"}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 10);
        for (const QString& f : files)
            QVERIFY2(exp.count(f), qPrintable(f + ": not in results/expectations.tsv"));
        QVERIFY(files.contains(kHangFile));
    }

    // File > Open (or a drop) of each results file. The hang file is opened by the two tests
    // after this one.
    void openResultsFile_data() {
        QTest::addColumn<QString>("file");
        for (const auto& [file, e] : results_expectations())
            if (file != kHangFile) QTest::newRow(qPrintable(file)) << file;
    }
    void openResultsFile() {
        QFETCH(QString, file);
        const ResultsExpectation e = results_expectations().at(file);
        const QString path = kResultsDir + "/" + file;
        // The path the load worker takes: a session when the probe finds /gyroprint@kind =
        // "results" (every file corrupted past that probe), else a recording. The probe fails
        // where read_emdav_results fails at its own first look (truncated files, libhdf5 crashes).
        const bool session = isResultsFile(path);
        bool failsAtProbe = false;
        for (const QString& alt : e.session)
            for (const char* early :
                 {"cannot open as HDF5", "not a Gyroprint results file", "crashed"})
                failsAtProbe = failsAtProbe || alt.contains(QLatin1String(early));
        QVERIFY2(session == !failsAtProbe,
                 qPrintable(file + (session ? ": probed as a results file"
                                            : ": not probed as a results file")));
        const AnalysisSettings settingsBefore = w->settingsPanel()->settings();
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        QElapsedTimer t;
        t.start();
        w->openFiles({path}, true);
        QVERIFY2(settle(boxes, rows), qPrintable(file + ": the open was not handled within 60 s"));
        const QStringList shown = driver->boxes.mid(boxes);
        qInfo("%s: opened as %s, handled in %lld ms: %s", qPrintable(file),
              session ? "a session" : "a recording", t.elapsed(),
              shown.isEmpty() ? "no dialog"
                              : qPrintable(QString(shown.join(" | ")).replace('\n', ' ')));
        QVERIFY(!w->busy());
        QVERIFY(!w->settingsPanel()->cancelButton()->isEnabled());
        if (session && e.session.isEmpty()) {
            QVERIFY2(shown.isEmpty(),
                     qPrintable(file + ": unexpected dialog: " + shown.join(" | ")));
            QCOMPARE(w->datasets()->rowCount(), rows + 1);
            const auto d = w->datasets()->all().back();
            QCOMPARE(QFileInfo(d->path).fileName(), file);
            QVERIFY(d->from_session);
            QVERIFY(d->result);
            QCOMPARE(d->result->levels.size(), std::size_t(6));
            QVERIFY(w->currentDataset() == d);
            // Back to the demo as the user would (select it); the panel had taken the file's settings.
            w->setCurrentDataset(demo->id);
            w->settingsPanel()->setSettings(settingsBefore);
        } else {
            QCOMPARE(w->datasets()->rowCount(), rows);
            QVERIFY2(shown.size() == 1,
                     qPrintable(file + QStringLiteral(": %1 dialogs: ").arg(shown.size()) +
                                shown.join(" | ")));
            const QString msg = shown.front();
            QVERIFY2(msg.contains(file), qPrintable("the dialog does not name the file: " + msg));
            if (session) {
                bool any = false;
                for (const QString& alt : e.session) any = any || msg.contains(alt);
                QVERIFY2(any, qPrintable("the dialog lacks \"" + e.session.join("\" or \"") +
                                         "\": " + msg));
            } else {
                QVERIFY2(
                    e.cliStatus != 0,
                    qPrintable(file +
                               ": read as a recording, which gyroprint-cli accepts, yet: " + msg));
                for (const QString& frag : e.recording)
                    QVERIFY2(msg.contains(frag),
                             qPrintable("the dialog lacks \"" + frag + "\": " + msg));
            }
        }
        QTRY_VERIFY2_WITH_TIMEOUT(helper_children().isEmpty(),
                                  qPrintable(helper_children().join(", ")), 5000);
        expectDemoIntact();
    }

    // results_libhdf5_hang_fuzz.h5: libhdf5 loops in the helper on the first attribute read, the
    // probe of /gyroprint@kind. While it loops the window stays responsive and shows it is busy;
    // the Cancel button (a real click) makes it idle at once and the helper process is killed.
    void hangFileCancelled() {
        const QString path = kResultsDir + "/" + kHangFile;
        auto* cancel = w->settingsPanel()->cancelButton();
        QVERIFY(!cancel->isEnabled());
        QVERIFY(helper_children().isEmpty());
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        QSignalSpy failed(w.get(), &MainWindow::loadFailed);
        Heartbeat hb;
        warmUp(hb);
        hb.start();
        w->openFiles({path}, true);
        // The helper runs, and is still at it 2 s later (a sound results file takes ~50 ms).
        qint64 helperSeen = -1;
        QString helper;
        while (hb.elapsed() < 2000 || helperSeen < 0) {
            QVERIFY2(w->busy(),
                     qPrintable(QStringLiteral("the load ended by itself after %1 ms; dialogs: %2")
                                    .arg(hb.elapsed())
                                    .arg(driver->boxes.mid(boxes).join(" | "))));
            const QStringList h = helper_children();
            if (helperSeen < 0 && !h.isEmpty()) {
                helperSeen = hb.elapsed();
                helper = h.front();
            }
            QVERIFY2(hb.elapsed() < 10000,
                     "no gyroprint-hdf5-reader process within 10 s of the open");
            QTest::qWait(20);
        }
        // The window says it is busy: Cancel enabled, the stage names the file.
        QVERIFY(w->busy());
        QVERIFY(cancel->isEnabled());
        const QString stage = w->settingsPanel()->stageLabel()->text();
        QVERIFY2(stage.contains(QStringLiteral("loading")) && stage.contains(kHangFile),
                 qPrintable(stage));
        const QStringList running = helper_children();
        QVERIFY2(running.size() == 1 && !running.front().endsWith(QStringLiteral(" Z")),
                 qPrintable(running.join(", ")));
        QFile st(QStringLiteral("/proc/%1/stat").arg(running.front().section(' ', 0, 0)));
        QString cpu = QStringLiteral("?");
        if (st.open(QIODevice::ReadOnly)) {
            const QStringList f =
                QString::fromLatin1(st.readAll()).section(')', -1).split(' ', Qt::SkipEmptyParts);
            if (f.size() > 12)
                cpu = QString::number((f[11].toLongLong() + f[12].toLongLong()) * 1000 /
                                      ::sysconf(_SC_CLK_TCK));
        }
        const qint64 loadingGap = hb.maxGap, loadingGapAt = hb.maxGapAt;
        const int loadingTicks = hb.ticks;
        const qint64 loadingMs = hb.elapsed();

        QElapsedTimer c;
        c.start();
        QTest::mouseClick(cancel, Qt::LeftButton);
        qint64 idle = -1, workerEnded = -1, helperGone = -1;
        while (c.elapsed() < 10000 && (idle < 0 || workerEnded < 0 || helperGone < 0)) {
            if (idle < 0 && !w->busy()) idle = c.elapsed();
            if (workerEnded < 0 && w->backgroundWorkers() == 0) workerEnded = c.elapsed();
            if (helperGone < 0 && helper_children().isEmpty()) helperGone = c.elapsed();
            QTest::qWait(2);
        }
        QTest::qWait(300);   // a late outcome, if any, arrives (and must be discarded)
        hb.stop();
        qInfo(
            "hang file, cancelled: helper %s seen %lld ms after the open; loading %lld ms (helper "
            "CPU %s ms), %d ticks, "
            "longest GUI gap %lld ms (from +%lld ms); click->idle %lld ms, click->worker ended "
            "%lld ms, click->helper gone "
            "%lld ms; longest GUI gap overall %lld ms (from +%lld ms)",
            qPrintable(helper), helperSeen, loadingMs, qPrintable(cpu), loadingTicks, loadingGap,
            loadingGapAt, idle, workerEnded, helperGone, hb.maxGap, hb.maxGapAt);
        QVERIFY2(
            loadingGap <= kMaxGapMs,
            qPrintable(
                QStringLiteral("the GUI event loop stalled %1 ms while loading").arg(loadingGap)));
        QVERIFY2(hb.maxGap <= kMaxGapMs,
                 qPrintable(QStringLiteral("the GUI event loop stalled %1 ms around the cancel")
                                .arg(hb.maxGap)));
        QVERIFY2(idle >= 0 && idle <= 1000,
                 qPrintable(QStringLiteral("click->idle %1 ms").arg(idle)));
        QVERIFY2(workerEnded >= 0 && workerEnded <= 3000,
                 qPrintable(QStringLiteral("click->worker ended %1 ms").arg(workerEnded)));
        QVERIFY2(helperGone >= 0 && helperGone <= 3000,
                 qPrintable(QStringLiteral("click->helper gone %1 ms: %2")
                                .arg(helperGone)
                                .arg(helper_children().join(", "))));
        QVERIFY(!cancel->isEnabled());
        QCOMPARE(failed.count(), 1);
        QCOMPARE(failed.at(0).at(1).toString(), QStringLiteral("cancelled"));
        QVERIFY2(w->statusMessage().contains(QStringLiteral("cancelled")),
                 qPrintable(w->statusMessage()));
        QCOMPARE(w->datasets()->rowCount(), rows);
        QVERIFY2(int(driver->boxes.size()) == boxes,
                 qPrintable(driver->boxes.mid(boxes).join(" | ")));
        expectDemoIntact();
    }

    // The same file left alone: the helper's timeout (GYROPRINT_HDF5_TIMEOUT_S, 30 s) ends the
    // probe and the load fails with that reason (HangError: the file is not read a second time
    // as a recording, which could hang as long again): one box naming the file and saying that
    // libhdf5 stopped answering. The window stays responsive all along.
    void hangFileTimesOut() {
        const ResultsExpectation e = results_expectations().at(kHangFile);
        const QString path = kResultsDir + "/" + kHangFile;
        double timeout = 30;
        if (qEnvironmentVariableIsSet("GYROPRINT_HDF5_TIMEOUT_S") &&
            qEnvironmentVariable("GYROPRINT_HDF5_TIMEOUT_S").toDouble() > 0)
            timeout = qEnvironmentVariable("GYROPRINT_HDF5_TIMEOUT_S").toDouble();
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        Heartbeat hb;
        warmUp(hb);
        hb.start();
        w->openFiles({path}, true);
        qint64 busyUntil = -1;
        while (hb.elapsed() < qint64(timeout * 1000) + 30000) {
            if (!w->busy() || int(driver->boxes.size()) > boxes) {
                busyUntil = hb.elapsed();
                break;
            }
            QVERIFY(w->settingsPanel()->cancelButton()->isEnabled());
            QTest::qWait(20);
        }
        QVERIFY2(busyUntil >= 0, "the load did not end by itself");
        QVERIFY(settle(boxes, rows));
        const qint64 handled = hb.elapsed();
        hb.stop();
        const QStringList shown = driver->boxes.mid(boxes);
        qInfo(
            "hang file, left alone: busy for %lld ms (helper timeout %g s), handled after %lld ms, "
            "%d ticks, "
            "longest GUI gap %lld ms (from +%lld ms): %s",
            busyUntil, timeout, handled, hb.ticks, hb.maxGap, hb.maxGapAt,
            qPrintable(QString(shown.join(" | ")).replace('\n', ' ')));
        QVERIFY2(hb.maxGap <= kMaxGapMs,
                 qPrintable(QStringLiteral("the GUI event loop stalled %1 ms").arg(hb.maxGap)));
        QVERIFY2(
            busyUntil >= qint64(timeout * 900),
            qPrintable(QStringLiteral("ended after %1 ms, before the timeout").arg(busyUntil)));
        QCOMPARE(w->datasets()->rowCount(), rows);
        QVERIFY2(shown.size() == 1,
                 qPrintable(QStringLiteral("%1 dialogs: ").arg(shown.size()) + shown.join(" | ")));
        const QString msg = shown.front();
        QVERIFY2(msg.contains(kHangFile), qPrintable("the dialog does not name the file: " + msg));
        QVERIFY(e.cliStatus != 0);
        QVERIFY2(msg.contains(QStringLiteral("the HDF5 library did not respond for")),
                 qPrintable("the dialog hides the timeout: " + msg));
        QVERIFY(!w->busy());
        QVERIFY(!w->settingsPanel()->cancelButton()->isEnabled());
        QTRY_VERIFY2_WITH_TIMEOUT(helper_children().isEmpty(),
                                  qPrintable(helper_children().join(", ")), 5000);
        expectDemoIntact();
    }

    void cleanupTestCase() {
        driver.reset();
        w.reset();
        QSettings().clear();
    }
};

int main(int argc, char** argv) {
    // ~70 files, each opened, analysed when valid and checked: more than QTest's default
    // 5 minutes per test function on a loaded machine.
    if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT"))
        qputenv("QTEST_FUNCTION_TIMEOUT", "3600000");
    QApplication app(argc, argv);
    TestBadInputGui t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_bad_input_gui.moc"
