// Reliability (issue 6), GUI level: every file of the hostile-input corpus tests/data/bad/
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
// Text files go through the import dialog, which the test accepts with its defaults (OK).
#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include <cmath>
#include <map>
#include <memory>

#include "main/main_window.hpp"
#include "session/dataset.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

const QString kBad = QStringLiteral(GYROPRINT_TEST_DATA "/bad");
const QString kFog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");

enum class Want { Reject, Accept, NeedsMoreSamples };

struct FileExpectation {
    Want want = Want::Accept;
    QStringList fragments;
};

// expectations.tsv, reduced to what the GUI's default import must do with each file.
std::map<QString, FileExpectation> gui_expectations() {
    std::map<QString, FileExpectation> out;
    std::map<QString, std::pair<int, int>> counts;  // file -> (rows accepting, rows rejecting)
    QFile f(kBad + "/expectations.tsv");
    if (!f.open(QIODevice::ReadOnly)) return out;
    for (const QString& line : QString::fromUtf8(f.readAll()).split('\n')) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        const auto cells = line.split('\t');
        if (cells.size() < 3 || (cells.size() > 4 && !cells[4].trimmed().isEmpty())) continue;  // options given
        auto& c = counts[cells[0]];
        if (cells[2].toInt() == 0) {
            ++c.first;
        } else {
            ++c.second;
            if (cells[1] == "*" && cells.size() > 3) out[cells[0]].fragments = cells[3].split('|', Qt::SkipEmptyParts);
        }
    }
    for (const auto& [file, c] : counts)
        out[file].want = c.second == 0 ? Want::Accept : c.first == 0 ? Want::Reject : Want::NeedsMoreSamples;
    return out;
}

// The visible modal dialogs, handled as a user would (ui_test_support.hpp): message boxes are
// recorded and closed, the import dialog is accepted with OK.
using DialogDriver = gp::ui::test::DialogWatcher;

} // namespace

class TestBadInputGui : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> w;
    DatasetPtr demo;
    std::shared_ptr<const EmdavResult> demoResult;
    std::vector<double> demoAdev;  // level 0 deviations
    std::unique_ptr<DialogDriver> driver;

    // Waits until the drop has been handled: the queued open ran (a box, a dialog or a new
    // dataset appeared), nothing is loading or analysing and no dialog is open.
    bool settle(int boxesBefore, int datasetsBefore, int ms = 60000) {
        QElapsedTimer t;
        t.start();
        bool started = false;
        while (t.elapsed() < ms) {
            QTest::qWait(20);
            started = started || driver->boxes.size() > boxesBefore || w->datasets()->rowCount() > datasetsBefore;
            if (qEnvironmentVariableIsSet("GP_DEBUG_GUI_TEST"))
                qInfo("t=%lld started=%d busy=%d modal=%s boxes=%d", t.elapsed(), int(started), int(w->busy()),
                      QApplication::activeModalWidget() ? qPrintable(QApplication::activeModalWidget()->metaObject()->className()) : "-",
                      int(driver->boxes.size()));
            if (started && !w->busy() && !QApplication::activeModalWidget()) {
                QTest::qWait(60);  // a box raised right after the load finished
                if (!w->busy() && !QApplication::activeModalWidget()) return true;
            }
        }
        return false;
    }

    void expectDemoIntact() {
        QVERIFY(w->currentDataset() == demo);
        QVERIFY(demo->result == demoResult);
        QCOMPARE(demo->recording.samples(), std::size_t(demo->recording.channels[0].samples.size()));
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
        while ((w->busy() || w->datasets()->rowCount() == 0) && t.elapsed() < 300000) QTest::qWait(20);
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
            if (f == "expectations.tsv" || f.endsWith(".py") || f.endsWith(".c") || f.endsWith(".md")) continue;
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
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        // File > Open ends in openFiles(files, true) (after the file dialog), as does a drop.
        w->openFiles({path}, true);
        QVERIFY2(settle(boxes, rows), qPrintable(file + ": the drop was not handled within 60 s"));
        const QStringList shown = driver->boxes.mid(boxes);
        if (e.want == Want::Accept) {
            QVERIFY2(shown.isEmpty(), qPrintable(file + ": unexpected dialog: " + shown.join(" | ")));
            QCOMPARE(w->datasets()->rowCount(), rows + 1);
            const auto d = w->datasets()->all().back();
            QCOMPARE(QFileInfo(d->path).fileName(), file);
            for (const auto& c : d->recording.channels)
                for (double v : c.samples) QVERIFY(std::isfinite(v));
        } else {
            QCOMPARE(w->datasets()->rowCount(), rows);
            QVERIFY2(shown.size() == 1, qPrintable(file + QStringLiteral(": %1 dialogs: ").arg(shown.size()) + shown.join(" | ")));
            const QString msg = shown.front();
            QVERIFY2(msg.contains(file), qPrintable("the dialog does not name the file: " + msg));
            for (const QString& frag : e.fragments)
                QVERIFY2(msg.contains(frag), qPrintable("the dialog lacks \"" + frag + "\": " + msg));
            if (e.want == Want::NeedsMoreSamples) QVERIFY2(msg.contains("16 samples"), qPrintable(msg));
        }
        expectDemoIntact();
    }

    // File > Open of several files at once (bad and good mixed): one box per bad file, the good
    // ones load, in order.
    void openSeveralAtOnce() {
        const int boxes = int(driver->boxes.size()), rows = w->datasets()->rowCount();
        w->openFiles({kBad + "/h5_nan.h5", kBad + "/valid_canonical.csv", kBad + "/empty.csv", kBad + "/h5_valid.h5"}, true);
        QElapsedTimer t;
        t.start();
        while ((w->busy() || QApplication::activeModalWidget() || w->datasets()->rowCount() < rows + 2) &&
               t.elapsed() < 60000)
            QTest::qWait(20);
        QTest::qWait(100);
        const QStringList shown = driver->boxes.mid(boxes);
        QCOMPARE(w->datasets()->rowCount(), rows + 2);
        QCOMPARE(shown.size(), 2);
        QVERIFY2(shown.join('\n').contains("h5_nan.h5") && shown.join('\n').contains("empty.csv"), qPrintable(shown.join(" | ")));
        expectDemoIntact();
    }

    // Cancel during a load (the settings panel's Cancel button and Analysis > Cancel both call
    // cancelRun): the reader stops, no dataset and no error box appear, the status bar says so,
    // and the demo stays as it was. The file is large enough (~100 MB) that the load is still
    // running when Cancel is pressed.
    void cancelWhileLoading() {
        const QString big = QDir::temp().filePath(QStringLiteral("gyroprint_cancel_load_%1.txt").arg(QCoreApplication::applicationPid()));
        {
            QFile f(big);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray chunk;
            for (int i = 0; i < 100000; ++i) chunk += QByteArray::number(1e-3 * ((i * 7919) % 1000 - 500), 'e', 6) + '\n';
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

    void cleanupTestCase() {
        driver.reset();
        w.reset();
        QSettings().clear();
    }
};

int main(int argc, char** argv) {
    // ~70 files, each opened, analysed when valid and checked: more than QTest's default
    // 5 minutes per test function on a loaded machine.
    if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT")) qputenv("QTEST_FUNCTION_TIMEOUT", "3600000");
    QApplication app(argc, argv);
    TestBadInputGui t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_bad_input_gui.moc"
