// Cancelling each stage (text load, HDF5 load through the helper process,
// EMD, EEMD, Allan variance) in the real main window, with a real click on the Cancel button.
// Checked (correctness only, no timing assertions): afterwards nothing is busy, the Cancel
// button is off, the previous results are the same objects with the same numbers, no dataset
// was added, no dialog appeared; the late worker ends and leaves nothing behind.
// Measured and printed (qInfo), per stage:
//   idle     click -> MainWindow::busy() is false
//   painted  click -> the repaint that shows the settings panel idle again has been flushed
//   worker   click -> the cancelled worker thread (and helper process) has ended
//   slowest  the GUI-thread event deliveries over 10 ms in that time (receiver, event type)
// The instrumentation lives here (a QApplication whose notify() times every top-level event
// delivery), not in the product.
// Also: closing the window mid-run, and opening a file while a run is going (queued, visibly).
// Exports: one started from the menu runs in the background (same file as run at once, printed:
// its longest GUI-thread block) and Cancel gives it up with no file written.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QThread>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <malloc.h>
#include <random>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/vtk_surface_format.hpp"
#endif
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "main/fingerprint_pane.hpp"
#include "export/export_job.hpp"
#include "export/exporters.hpp"
#include "main/main_window.hpp"
#include "process_memory.hpp"
#include "session/analysis_runner.hpp"
#include "ui_test_support.hpp"
#include "widgets/settings_panel.hpp"

using namespace gp;
using namespace gp::ui;
using namespace gp::ui::test;

namespace {

// Times every top-level event delivery on the GUI thread while `recording` is set.
class TimingApp : public QApplication {
public:
    using QApplication::QApplication;
    struct Slow {
        qint64 at_ms, took_ms;
        QString what;
    };
    bool recording = false;
    QElapsedTimer clock;
    std::vector<Slow> slow;
    QWidget* watched = nullptr;   // its Paint event marks "painted"
    bool sawWatchedPaint = false;
    qint64 paintedAt = -1;   // end of the top-level delivery that painted `watched`
    bool armPaint = false;

    bool notify(QObject* r, QEvent* e) override {
        if (!recording || QThread::currentThread() != thread()) return QApplication::notify(r, e);
        if (armPaint && r == watched && e->type() == QEvent::Paint) sawWatchedPaint = true;
        const bool top = depth_++ == 0;
        const qint64 t0 = clock.nsecsElapsed();
        const bool res = QApplication::notify(r, e);
        --depth_;
        if (top) {
            const qint64 t1 = clock.nsecsElapsed();
            if (t1 - t0 > 10'000'000)
                slow.push_back(
                    {t0 / 1'000'000, (t1 - t0) / 1'000'000,
                     QStringLiteral("%1 '%2' event %3")
                         .arg(QString::fromLatin1(r->metaObject()->className()), r->objectName())
                         .arg(int(e->type()))});
            if (sawWatchedPaint && paintedAt < 0) paintedAt = t1 / 1'000'000;
        }
        return res;
    }

private:
    int depth_ = 0;
};

TimingApp* app() { return static_cast<TimingApp*>(QCoreApplication::instance()); }

// Resident set size in KiB after glibc gave back what it can: the worker threads' malloc
// arenas otherwise keep freed images resident, noise of tens of MB.
long rssKib() {
    malloc_trim(0);
    return gp::test::resident_kib();
}

// A random walk plus white noise: an EMD of 1e6 samples takes seconds, the default analysis
// finds several IMFs.
Recording synthetic(std::size_t n, std::uint32_t seed) {
    Recording r;
    r.label = "synthetic";
    r.sample_rate_hz = 100;
    Channel c;
    c.name = "gyro";
    c.unit = RateUnit::DegPerSec;
    c.samples.resize(n);
    std::mt19937_64 g(seed);
    std::normal_distribution<double> white(0, 1e-3), walk(0, 1e-5);
    double rw = 0;
    for (auto& v : c.samples) {
        rw += walk(g);
        v = white(g) + rw;
    }
    r.channels.push_back(std::move(c));
    return r;
}

struct Figures {
    qint64 idle = -1, painted = -1, worker = -1;
    QStringList slowest;
};

}   // namespace

class TestMainWindowCancel : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString bigCsv_, bigH5_, mediumH5_;
    std::unique_ptr<MainWindow> w_;
    std::unique_ptr<DialogWatcher> dialogs_;
    DatasetPtr fog_, medium_;
    std::shared_ptr<const EmdavResult> fogResult_, mediumResult_;
    std::vector<double> fogAdev_, mediumAdev_;

    static std::vector<double> level0(const EmdavResult& r) {
        std::vector<double> v;
        for (const auto& p : r.levels.at(0).curve) v.push_back(p.dev);
        return v;
    }

    void expectPreviousIntact() {
        QCOMPARE(w_->datasets()->rowCount(), 2);
        QVERIFY(fog_->result == fogResult_);
        QVERIFY(medium_->result == mediumResult_);
        QVERIFY(level0(*fog_->result) == fogAdev_);
        QVERIFY(level0(*medium_->result) == mediumAdev_);
        QVERIFY(!w_->busy());
        QVERIFY(!w_->settingsPanel()->cancelButton()->isEnabled());
        QVERIFY2(dialogs_->boxes.isEmpty() && dialogs_->others.isEmpty(),
                 qPrintable((dialogs_->boxes + dialogs_->others).join(QStringLiteral(" | "))));
        // The views still show the current dataset's result.
        QVERIFY(w_->fingerprint()->hasSurface());
        QCOMPARE(w_->fingerprint()->surface().levels,
                 int(w_->currentDataset()->result->levels.size()));
    }

    // Clicks Cancel and measures until the worker has ended.
    Figures clickCancelAndMeasure() {
        auto* a = app();
        a->slow.clear();
        a->watched = w_->settingsPanel()->stageLabel();
        a->sawWatchedPaint = false;
        a->paintedAt = -1;
        a->armPaint = false;
        a->clock.start();
        a->recording = true;
        Figures f;
        QTest::mouseClick(w_->settingsPanel()->cancelButton(), Qt::LeftButton);
        a->armPaint = true;   // the paint after the click
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 60000) {
            if (f.idle < 0 && !w_->busy()) f.idle = a->clock.elapsed();
            if (f.worker < 0 && !w_->busy() && w_->backgroundWorkers() == 0)
                f.worker = a->clock.elapsed();
            if (f.idle >= 0 && f.worker >= 0 && a->paintedAt >= 0) break;
            QTest::qWait(1);
        }
        QTest::qWait(200);   // the late results, if any, arrive (and must be discarded)
        a->recording = false;
        f.painted = a->paintedAt;
        std::sort(a->slow.begin(), a->slow.end(),
                  [](const auto& x, const auto& y) { return x.took_ms > y.took_ms; });
        for (std::size_t i = 0; i < a->slow.size() && i < 4; ++i)
            f.slowest << QStringLiteral("%1 ms at +%2: %3")
                             .arg(a->slow[i].took_ms)
                             .arg(a->slow[i].at_ms)
                             .arg(a->slow[i].what);
        return f;
    }

    // Closes a busy window and destroys it (the destructor waits for its workers), printing both times.
    static void closeAndMeasure(std::unique_ptr<MainWindow>& w, const char* when) {
        QVERIFY(w->busy());
        QElapsedTimer t;
        t.start();
        QVERIFY(w->close());
        const qint64 closed = t.elapsed();
        w.reset();
        qInfo("CLOSE %s: close() %lld ms, close() + destructor %lld ms", when, closed, t.elapsed());
    }

    static void print(const char* stage, const Figures& f) {
        qInfo(
            "CANCEL %-10s click->idle %4lld ms, click->painted %4lld ms, click->worker ended %5lld "
            "ms",
            stage, f.idle, f.painted, f.worker);
        for (const auto& s : f.slowest) qInfo("    slow: %s", qPrintable(s));
    }

    void setSettings(const std::function<void(AnalysisSettings&)>& change) {
        AnalysisSettings s;
        change(s);
        w_->settingsPanel()->setSettings(s);
    }

    // Runs the current dataset with the Run button; returns once `stage` shows in the panel.
    bool runUntilStage(const QString& stage) {
        QSignalSpy started(w_->runner(), &AnalysisRunner::started);
        QTest::mouseClick(w_->settingsPanel()->runButton(), Qt::LeftButton);
        if (started.count() != 1) {
            qInfo("run did not start (busy %d)", int(w_->busy()));
            return false;
        }
        QElapsedTimer t;
        t.start();
        QStringList seen;
        while (t.elapsed() < 30000) {
            const QString txt = w_->settingsPanel()->stageLabel()->text();
            if (seen.isEmpty() || seen.back() != txt)
                seen << QStringLiteral("%1@%2").arg(txt).arg(t.elapsed());
            if (txt.contains(stage)) return true;
            QTest::qWait(5);
        }
        while (seen.size() > 8) seen.removeFirst();
        qInfo("stage '%s' never shown; last labels: %s", qPrintable(stage),
              qPrintable(seen.join(QStringLiteral(" | "))));
        return false;
    }

    // Opens `path`, waits until `ready`, clicks Cancel.
    void cancelLoad(const char* name, const QString& path, const ReadOptions& o,
                    const std::function<bool()>& ready) {
        w_->setCurrentDataset(fog_->id);
        QSignalSpy failed(w_.get(), &MainWindow::loadFailed);
        w_->openFile(path, o);
        QTRY_VERIFY_WITH_TIMEOUT(ready(), 20000);
        QVERIFY(w_->busy());
        const Figures f = clickCancelAndMeasure();
        print(name, f);
        QCOMPARE(failed.count(), 1);
        QCOMPARE(failed.at(0).at(1).toString(), QStringLiteral("cancelled"));
        expectPreviousIntact();
    }

    // Runs `id` with `change` applied to the default settings, clicks Cancel once `stage` shows.
    void cancelStage(const char* name, const DatasetPtr& d,
                     const std::function<void(AnalysisSettings&)>& change, const QString& stage,
                     int waitMs) {
        w_->setCurrentDataset(d->id);
        setSettings(change);
        QVERIFY(runUntilStage(stage));
        QTest::qWait(waitMs);
        const Figures f = clickCancelAndMeasure();
        print(name, f);
        expectPreviousIntact();
        QVERIFY(d->status.contains(QStringLiteral("cancelled")));
        setSettings([](AnalysisSettings&) {});
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(dir_.isValid());
        // ~170 MB of text (below the core's 256 MiB MAP_POPULATE limit), 1.6e7 HDF5 doubles.
        bigCsv_ = dir_.filePath(QStringLiteral("big.txt"));
        {
            QFile f(bigCsv_);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray chunk;
            for (int i = 0; i < 100000; ++i)
                chunk += QByteArray::number(1e-3 * ((i * 7919) % 1000 - 500), 'e', 6) + '\n';
            for (int k = 0; k < 125; ++k) QVERIFY(f.write(chunk) == chunk.size());
        }
        bigH5_ = dir_.filePath(QStringLiteral("big.h5"));
        write_hdf5_recording(bigH5_.toStdString(), synthetic(16'000'000, 7));
        mediumH5_ = dir_.filePath(QStringLiteral("medium.h5"));
        write_hdf5_recording(mediumH5_.toStdString(), synthetic(1'000'000, 3));

        w_ = std::make_unique<MainWindow>(testOptions());
        w_->resize(1400, 900);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        dialogs_ = std::make_unique<DialogWatcher>();
        w_->openFiles({kFog}, false);
        w_->openFile(mediumH5_, {});
        QVERIFY(waitIdle(*w_, 300000));
        QCOMPARE(w_->datasets()->rowCount(), 2);
        fog_ = w_->datasets()->at(0);
        medium_ = w_->datasets()->at(1);
        QVERIFY(fog_->result && medium_->result);
        fogResult_ = fog_->result;
        mediumResult_ = medium_->result;
        fogAdev_ = level0(*fogResult_);
        mediumAdev_ = level0(*mediumResult_);
        QVERIFY(dialogs_->boxes.isEmpty());
    }

    // Parsing is under way: the bar shows the reader's fraction.
    void cancelTextLoad() {
        ReadOptions o;
        o.rate_hz = 100;
        cancelLoad("text load", bigCsv_, o,
                   [this] { return w_->settingsPanel()->progressBar()->value() > 0; });
    }

    // The helper process is reading (150 ms after the open).
    void cancelHdf5Load() {
        QElapsedTimer t;
        t.start();
        cancelLoad("HDF5 load", bigH5_, {}, [t] { return t.elapsed() > 150; });
    }

    void cancelEmd() {
        cancelStage(
            "EMD", medium_, [](AnalysisSettings&) {}, QStringLiteral(": EMD"), 300);
    }

    void cancelEemd() {
        cancelStage(
            "EEMD", fog_,
            [](AnalysisSettings& s) {
                s.emdav.method = EmdMethod::Eemd;
                s.emdav.ensemble.trials = 1000;
            },
            QStringLiteral(": EEMD"), 300);
    }

    // TOTDEV on a dense grid: the level-0 Allan variance of 1e6 samples takes about a second.
    void cancelAllanVariance() {
        // Every tau of a TOTDEV of 1e6 samples: minutes of level-0 work, so the stage is on screen
        // however slow the GUI thread is (with 20/decade it lasted ~200 ms and a loaded machine
        // could miss it); the cancel token is checked per tau.
        cancelStage(
            "AV", medium_,
            [](AnalysisSettings& s) {
                s.emdav.estimator = Estimator::Totdev;
                s.emdav.taus.kind = TauGridKind::All;
            },
            QStringLiteral("Allan variance of the original signal"), 100);
    }

    // An export started as the Export menu does (in the background) writes what the same export
    // run at once writes, and never blocks the GUI thread for long: its widget-rendering steps
    // are short, the 3D view, PDF painting, encoding and writing run on a worker.
    void exportInBackground_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("medium");
        QTest::newRow("fingerprint 1920x1200")
            << QStringLiteral("fingerprint") << QSize(1920, 1200) << false;
        QTest::newRow("report PNG") << QStringLiteral("report") << QSize(2000, 1414) << false;
        QTest::newRow("PDF report") << QStringLiteral("pdf") << QSize() << false;
        QTest::newRow("IMF chart PNG") << QStringLiteral("imf-png") << QSize(1600, 1000) << false;
        QTest::newRow("AV matrix CSV") << QStringLiteral("av") << QSize() << false;
        QTest::newRow("IMFs CSV, 1e6 samples") << QStringLiteral("imfs") << QSize() << true;
        QTest::newRow("save results, 1e6 samples") << QStringLiteral("results") << QSize() << true;
    }
    void exportInBackground() {
        QFETCH(QString, kind);
        QFETCH(QSize, size);
        QFETCH(bool, medium);
        w_->setCurrentDataset(medium ? medium_->id : fog_->id);
        QTemporaryDir out;
        const QString ext = kind == QLatin1String("pdf")       ? QStringLiteral(".pdf")
                            : kind == QLatin1String("results") ? QStringLiteral(".gyroprint.h5")
                            : kind == QLatin1String("av") || kind == QLatin1String("imfs")
                                ? QStringLiteral(".csv")
                                : QStringLiteral(".png");
        const QString bg = out.filePath(QStringLiteral("background") + ext),
                      now = out.filePath(QStringLiteral("now") + ext);
        // An existing file is replaced and keeps its permissions (the staging file is renamed over it).
        const auto ownerOnly = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
        const bool replaces = kind != QLatin1String("results");
        if (replaces) {
            QFile old(bg);
            QVERIFY(old.open(QIODevice::WriteOnly) && old.write("old") == 3);
            old.close();
            QVERIFY(QFile::setPermissions(bg, ownerOnly));
        }
        QSignalSpy done(w_.get(), &MainWindow::exportFinished);
        auto* a = app();
        a->slow.clear();
        a->clock.start();
        a->recording = true;
        QElapsedTimer t;
        t.start();
        QVERIFY(w_->startExport(kind, bg, size));
        QVERIFY(w_->busy() && w_->exporting());
        QVERIFY(w_->settingsPanel()->cancelButton()->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 120000);
        const qint64 total = t.elapsed();
        a->recording = false;
        QCOMPARE(done.at(0).at(0).toString(), bg);
        QVERIFY2(done.at(0).at(1).toString().isEmpty(), qPrintable(done.at(0).at(1).toString()));
        QVERIFY(!w_->busy());
        if (replaces) {   // still 0600, not the umask's 0644 of a new file
            const auto p = QFile::permissions(bg);
            QVERIFY((p & ownerOnly) == ownerOnly);
            QVERIFY(!(p & (QFileDevice::ReadGroup | QFileDevice::ReadOther |
                           QFileDevice::WriteGroup | QFileDevice::WriteOther)));
        }
        QCOMPARE(QDir(out.path()).entryList(QDir::Files | QDir::Hidden),
                 QStringList{QFileInfo(bg).fileName()});
        qint64 longest = 0;
        QString what;
        for (const auto& e : a->slow)
            if (e.took_ms > longest) {
                longest = e.took_ms;
                what = e.what;
            }
        qInfo("EXPORT %-24s %5lld ms in the background, longest GUI-thread block %4lld ms (%s)",
              QTest::currentDataTag(), total, longest, qPrintable(what));
        // The same export run at once gives the same file (images: same size and pixels).
        const QString err = [&] {
            if (kind == QLatin1String("fingerprint")) return w_->exportFingerprintPng(now, size);
            if (kind == QLatin1String("report")) return w_->exportReport(now, size);
            if (kind == QLatin1String("pdf")) return w_->exportPdfReport(now);
            if (kind == QLatin1String("imf-png"))
                return w_->exportChartPng(MainWindow::Chart::Imf, now, size);
            if (kind == QLatin1String("av")) return w_->exportAvMatrix(now);
            if (kind == QLatin1String("results")) return w_->saveResults(now);
            return w_->exportImfs(now);
        }();
        QVERIFY2(err.isEmpty(), qPrintable(err));
        if (kind == QLatin1String("results")) {   // HDF5 stores object times: compare the content
            const auto x = read_emdav_results(bg.toStdString()),
                       y = read_emdav_results(now.toStdString());
            QVERIFY(x.result.decomposition.imfs == y.result.decomposition.imfs);
            QVERIFY(x.result.decomposition.imfs == medium_->result->decomposition.imfs);
            QVERIFY(x.result.taus == y.result.taus);
            QCOMPARE(x.provenance.settings_json, y.provenance.settings_json);
        } else if (ext == QLatin1String(".png")) {
            const QImage x(bg), y(now);
            QCOMPARE(x.size(), size);
            QVERIFY(x.convertToFormat(QImage::Format_RGB32) ==
                    y.convertToFormat(QImage::Format_RGB32));
        } else {
            QFile x(bg), y(now);
            QVERIFY(x.open(QIODevice::ReadOnly) && y.open(QIODevice::ReadOnly));
            const QByteArray bx = x.readAll(), by = y.readAll();
            if (ext == QLatin1String(".pdf")) {
                QVERIFY(bx.startsWith("%PDF") && bx.size() > 50000);
                QVERIFY(std::abs(double(bx.size()) - double(by.size())) <
                        0.01 * double(by.size()));   // dates differ
            } else {
                QVERIFY(bx.size() > 100);
                QVERIFY(bx == by);
            }
        }
        expectPreviousIntact();
    }

    // Cancel while an export runs: the window is idle at the click, no file appears (an existing
    // one is left as it was), no temporary file is left behind once the worker has ended.
    void cancelExport_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("medium");
        QTest::addColumn<QString>("step");
        QTest::addColumn<bool>("replace");
        QTest::newRow("fingerprint 1920x1200")
            << QStringLiteral("fingerprint") << QSize(1920, 1200) << false
            << QStringLiteral("rendering the 3D view") << false;
        QTest::newRow("report PNG, replacing a file")
            << QStringLiteral("report") << QSize(2000, 1414) << false
            << QStringLiteral("rendering the 3D view") << true;
        QTest::newRow("PDF report")
            << QStringLiteral("pdf") << QSize() << false << QStringLiteral("rendering") << false;
        QTest::newRow("IMFs CSV, 1e6 samples")
            << QStringLiteral("imfs") << QSize() << true << QStringLiteral("writing CSV") << false;
        QTest::newRow("denoised CSV, 1e6 samples")
            << QStringLiteral("denoised") << QSize() << true << QStringLiteral("writing") << true;
        QTest::newRow("save results, 1e6 samples")
            << QStringLiteral("results") << QSize() << true << QStringLiteral("saving") << false;
    }
    void cancelExport() {
        QFETCH(QString, kind);
        QFETCH(QSize, size);
        QFETCH(bool, medium);
        QFETCH(QString, step);
        QFETCH(bool, replace);
        w_->setCurrentDataset(medium ? medium_->id : fog_->id);
        QTemporaryDir out;
        const QString path = out.filePath(QStringLiteral("export.out"));
        if (replace) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write("previous export\n") == 16);
        }
        QSignalSpy done(w_.get(), &MainWindow::exportFinished);
        QVERIFY(w_->startExport(kind, path, size, 1));
        QElapsedTimer t;
        t.start();
        QStringList seen;
        while (t.elapsed() < 30000 && done.isEmpty()) {
            const QString txt = w_->settingsPanel()->stageLabel()->text();
            if (seen.isEmpty() || seen.back() != txt) seen << txt;
            if (txt.contains(QStringLiteral("exporting")) && txt.contains(step)) break;
            QTest::qWait(2);
        }
        QVERIFY2(done.isEmpty() && w_->exporting(),
                 qPrintable(QStringLiteral("the export ended before its '%1' step: %2")
                                .arg(step, seen.join(QStringLiteral(" | ")))));
        const Figures f = clickCancelAndMeasure();
        print(QTest::currentDataTag(), f);
        QCOMPARE(done.count(), 1);
        QCOMPARE(done.at(0).at(1).toString(), QStringLiteral("cancelled"));
        QVERIFY(f.idle >= 0 && f.worker >= 0);
        QVERIFY(w_->statusMessage().contains(QStringLiteral("cancelled")));
        QTRY_COMPARE_WITH_TIMEOUT(w_->backgroundWorkers(), 0, 30000);
        QTest::qWait(50);
        const QStringList left = QDir(out.path()).entryList(QDir::Files | QDir::Hidden);
        if (replace) {
            QCOMPARE(left, QStringList{QStringLiteral("export.out")});
            QFile kept(path);
            QVERIFY(kept.open(QIODevice::ReadOnly));
            QCOMPARE(kept.readAll(), QByteArray("previous export\n"));
        } else {
            QVERIFY2(left.isEmpty(), qPrintable(left.join(QLatin1Char(' '))));
        }
        expectPreviousIntact();
    }

    // Opening a file while a run is going: it loads, and its analysis waits visibly ("queued"
    // in the dataset list) until the run ends or is cancelled.
    void openWhileRunning() {
        w_->setCurrentDataset(fog_->id);
        setSettings([](AnalysisSettings& s) {
            s.emdav.method = EmdMethod::Eemd;
            s.emdav.ensemble.trials = 1000;
        });
        QVERIFY(runUntilStage(QStringLiteral(": EEMD")));
        QSignalSpy loaded(w_.get(), &MainWindow::datasetLoaded);
        w_->openFiles({kMems}, false);
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 30000);
        auto mems = w_->datasets()->byId(loaded.at(0).at(0).toInt());
        QVERIFY(mems);
        QCOMPARE(mems->status, QStringLiteral("queued"));
        const auto* m = w_->datasets();
        QCOMPARE(
            m->data(m->index(m->rowOf(mems->id), DatasetModel::Status), Qt::DisplayRole).toString(),
            QStringLiteral("queued"));
        QVERIFY(fog_->status == QStringLiteral("running"));
        const Figures f = clickCancelAndMeasure();
        print("EEMD+queue", f);
        QVERIFY(!mems->result);
        QCOMPARE(mems->status, QStringLiteral("not analysed"));
        w_->datasets()->remove(w_->datasets()->rowOf(mems->id));
        expectPreviousIntact();
        setSettings([](AnalysisSettings&) {});
    }

    // Closing the window mid-run (analysis and a load in flight): the window goes, the workers
    // stop, nothing crashes; the time from close() to the destructor's return is printed.
    void closeMidRun() {
        auto w = std::make_unique<MainWindow>(testOptions());
        QVERIFY(showWithFog(*w, QSize(1200, 800)));
        AnalysisSettings s;
        s.emdav.method = EmdMethod::Eemd;
        s.emdav.ensemble.trials = 1000;
        w->settingsPanel()->setSettings(s);
        w->runCurrent();
        QTRY_VERIFY_WITH_TIMEOUT(
            w->settingsPanel()->stageLabel()->text().contains(QStringLiteral("EEMD")), 30000);
        ReadOptions o;
        o.rate_hz = 100;
        w->openFile(bigCsv_, o);
        QTest::qWait(100);
        closeAndMeasure(w, "mid-run");
    }

    // 30 exports cancelled at different moments (3D render, chart steps, writing): every job is
    // freed once its worker has ended, no file descriptor (X connection of an offscreen window) is
    // kept, an export reported cancelled left no file (one that ended before the cancel did), and
    // the resident memory does not grow with the count (one leaked 1600x1000 image per cycle
    // would add ~190 MB). By hand, GYROPRINT_LEAK_CYCLES=120: RSS -40 MB, fds 13 -> 13.
    void cancelledExportsLeakNothing() {
        w_->setCurrentDataset(fog_->id);
        QTemporaryDir warm, out;
        const QString kinds[] = {QStringLiteral("fingerprint"), QStringLiteral("report"),
                                 QStringLiteral("pdf"), QStringLiteral("imfs"),
                                 QStringLiteral("adev")};
        auto cycle = [&](int i) {
            const QString kind = kinds[i % 5];
            const QString path = (i < 5 ? warm : out).filePath(QStringLiteral("x%1").arg(i));
            QVERIFY(w_->startExport(kind, path, QSize(1600, 1000)));
            QTest::qWait((i * 37) % 400);
            w_->cancelRun();
            QVERIFY(!w_->busy());
            QTRY_COMPARE_WITH_TIMEOUT(w_->backgroundWorkers(), 0, 30000);
        };
        for (int i = 0; i < 5; ++i) cycle(i);   // warm-up: caches, GL contexts, font glyphs
        QTest::qWait(100);
        const long before = rssKib();
        const auto fdsBefore =
            QDir(QStringLiteral("/proc/self/fd"))
                .entryList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot)
                .size();
        QSignalSpy done(w_.get(), &MainWindow::exportFinished);
        // GYROPRINT_LEAK_CYCLES=N runs N instead of 30 (by hand: is any growth linear in N?).
        const int cycles = qEnvironmentVariableIntValue("GYROPRINT_LEAK_CYCLES") > 0
                               ? qEnvironmentVariableIntValue("GYROPRINT_LEAK_CYCLES")
                               : 30;
        for (int i = 5; i < 5 + cycles; ++i) cycle(i);
        QTest::qWait(100);
        const long after = rssKib();
        int written = 0;
        for (const auto& args : done) written += args.at(1).toString().isEmpty() ? 1 : 0;
        const int files = int(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).size());
        const auto fdsAfter = QDir(QStringLiteral("/proc/self/fd"))
                                  .entryList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot)
                                  .size();
        qInfo("LEAK open fds %lld -> %lld", qint64(fdsBefore), qint64(fdsAfter));
        QVERIFY(fdsAfter <= fdsBefore + 2);
        qInfo(
            "LEAK %d exports cancelled at 0-400 ms: RSS %ld -> %ld KiB (%+ld KiB), %d export jobs "
            "alive, "
            "%d ended before the cancel",
            cycles, before, after, after - before, ExportJob::alive(), written);
        QCOMPARE(ExportJob::alive(), 0);
        QCOMPARE(done.count(), cycles);
        QVERIFY2(
            files == written,
            qPrintable(QStringLiteral("%1 files for %2 finished exports").arg(files).arg(written)));
        QVERIFY2(after - before < 48 * 1024,
                 qPrintable(QStringLiteral("RSS grew by %1 KiB").arg(after - before)));
        expectPreviousIntact();
    }

    // Using the window while an export renders the 3D view on a worker: dragging the camera and
    // changing the level repaint the on-screen view (it keeps its last frame while the worker
    // holds the VTK lock), and the export still writes the view as it was at the start.
    void useTheWindowDuringAnExport() {
        w_->setCurrentDataset(fog_->id);
        w_->showCompare(false);
        QWidget* gl = w_->fingerprint()->glWidget();
        if (!gl) QSKIP("built without the VTK view");
        QTemporaryDir out;
        const QString path = out.filePath(QStringLiteral("fingerprint.png"));
        QSignalSpy done(w_.get(), &MainWindow::exportFinished);
        const int level = w_->selectedLevel();
        QVERIFY(w_->startExport(QStringLiteral("fingerprint"), path, QSize(2400, 1500)));
        int moves = 0;
        for (int i = 0; done.isEmpty() && i < 400; ++i) {
            const QPoint c = gl->rect().center();
            QTest::mousePress(gl, Qt::LeftButton, {}, c);
            for (int k = 1; k <= 5; ++k) {
                QMouseEvent mv(QEvent::MouseMove, QPointF(c + QPoint(6 * k, 3 * k)),
                               gl->mapToGlobal(QPointF(c + QPoint(6 * k, 3 * k))), Qt::NoButton,
                               Qt::LeftButton, Qt::NoModifier);
                QApplication::sendEvent(gl, &mv);
                ++moves;
            }
            QTest::mouseRelease(gl, Qt::LeftButton, {}, c + QPoint(30, 15));
            w_->selectLevel(i % 3);
            QTest::qWait(10);
        }
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        QVERIFY2(done.at(0).at(1).toString().isEmpty(), qPrintable(done.at(0).at(1).toString()));
        qInfo("%d camera drags during the export", moves / 5);
        const QImage img(path);
        QCOMPARE(img.size(), QSize(2400, 1500));
        QVERIFY(imageVariance(img) > 10);
        w_->selectLevel(level);
        w_->fingerprint()->resetCamera();
        QTest::qWait(100);
        // The on-screen view renders again (not stuck on a kept frame).
        auto* view = qobject_cast<QOpenGLWidget*>(gl);
        QVERIFY(view);
        QVERIFY(imageVariance(view->grabFramebuffer()) > 10);
        expectPreviousIntact();
    }

    // Closing the window while an export renders on its worker: close() returns at once, the
    // destructor waits for the worker, nothing is written.
    void closeMidExport() {
        auto w = std::make_unique<MainWindow>(testOptions());
        QVERIFY(showWithFog(*w, QSize(1200, 800)));
        QTemporaryDir out;
        const QString path = out.filePath(QStringLiteral("report.pdf"));
        QVERIFY(w->startExport(QStringLiteral("pdf"), path));
        QTRY_VERIFY_WITH_TIMEOUT(
            w->settingsPanel()->stageLabel()->text().contains(QStringLiteral("rendering")), 30000);
        closeAndMeasure(w, "mid-export");
        QVERIFY(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }

    void cleanupTestCase() {
        dialogs_.reset();
        w_.reset();
    }
};

int main(int argc, char** argv) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    installDefaultSurfaceFormat();
#endif
    TimingApp app(argc, argv);
    TestMainWindowCancel t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_main_window_cancel.moc"
