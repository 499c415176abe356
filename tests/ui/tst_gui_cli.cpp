// The exact command-line contract of `gyroprint` (automated checks rely on it):
// --screenshot with --demo or files writes a PNG of the given size and exits 0; failures
// exit non-zero with the reason on stderr.
#include <QImage>
#include <QProcess>
#include <algorithm>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "export/exporters.hpp"
#include "gyroprint/common/build_info.hpp"

class TestGuiCli : public QObject {
    Q_OBJECT
private:
    struct Run {
        int code;
        QString out, err;
    };
    Run run(const QStringList& args, int timeoutMs = 300000) {
        QProcess p;
        auto env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_XCB_GL_INTEGRATION"), QStringLiteral("xcb_glx"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(GYROPRINT_GUI), args);
        if (!p.waitForFinished(timeoutMs)) {
            p.kill();
            p.waitForFinished();
            return {-1, {}, QStringLiteral("timeout")};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
                QString::fromUtf8(p.readAllStandardOutput()),
                QString::fromUtf8(p.readAllStandardError())};
    }
private slots:
    // --help and --version answer on a machine without a display (ssh, CI, packaging checks).
    void helpAndVersionWithoutDisplay() {
        for (const char* arg : {"--help", "--version"}) {
            QProcess p;
            auto env = QProcessEnvironment::systemEnvironment();
            env.remove(QStringLiteral("DISPLAY"));
            env.remove(QStringLiteral("WAYLAND_DISPLAY"));
            env.remove(QStringLiteral("QT_QPA_PLATFORM"));
            p.setProcessEnvironment(env);
            p.start(QStringLiteral(GYROPRINT_GUI), {QLatin1String(arg)});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            const QString out = QString::fromUtf8(p.readAllStandardOutput());
            QVERIFY2(out.contains(QLatin1String(arg) == QLatin1String("--help")
                                      ? QStringLiteral("--export")
                                      : QStringLiteral("Gyroprint ")),
                     qPrintable(out));
        }
    }
    void demoScreenshot() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("demo.png"));
        auto r = run({QStringLiteral("--demo"), QStringLiteral("--screenshot"), out,
                      QStringLiteral("--size"), QStringLiteral("1280x800")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QImage img(out);
        QCOMPARE(img.size(), QSize(1280, 800));
        QVERIFY(gp::ui::imageVariance(img) > 100);
    }
    void fileScreenshotDefaultSize() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("fog.png"));
        auto r = run({QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"),
                      QStringLiteral("--screenshot"), out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QImage img(out);
        QCOMPARE(img.size(), QSize(1600, 1000));
        QVERIFY(gp::ui::imageVariance(img) > 100);
    }
    void failures_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("needle");
        QTest::newRow("missing file")
            << QStringList{QStringLiteral("/nonexistent/x.csv"), QStringLiteral("--screenshot"),
                           QStringLiteral("OUT")}
            << "no such file";
        QTest::newRow("bad size") << QStringList{QStringLiteral("--demo"),
                                                 QStringLiteral("--screenshot"),
                                                 QStringLiteral("OUT"), QStringLiteral("--size"),
                                                 QStringLiteral("huge")}
                                  << "--size";
        QTest::newRow("unknown view")
            << QStringList{QStringLiteral("--demo"), QStringLiteral("--view"),
                           QStringLiteral("sideways"), QStringLiteral("--screenshot"),
                           QStringLiteral("OUT")}
            << "--view must be";
        QTest::newRow("nothing to show")
            << QStringList{QStringLiteral("--screenshot"), QStringLiteral("OUT")}
            << "FILES or --demo";
        QTest::newRow("unwritable output")
            << QStringList{QStringLiteral("--demo"), QStringLiteral("--screenshot"),
                           QStringLiteral("/nonexistent/dir/out.png")}
            << "/nonexistent/dir/out.png: cannot create file";
    }
    void failures() {
        QFETCH(QStringList, args);
        QFETCH(QString, needle);
        QTemporaryDir dir;
        for (auto& a : args)
            if (a == QLatin1String("OUT")) a = dir.filePath(QStringLiteral("out.png"));
        auto r = run(args);
        QVERIFY2(r.code != 0, qPrintable(r.out));
        QVERIFY2(r.err.contains(needle), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out.png"))));
    }
    // --version: program version and commit, then the runtime Qt and VTK versions.
    void versionText() {
        auto r = run({QStringLiteral("--version")}, 60000);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
        QVERIFY2(lines.size() >= 2, qPrintable(r.out));
        QVERIFY2(QRegularExpression(
                     QStringLiteral(
                         "^Gyroprint \\d+\\.\\d+\\.\\d+ \\(commit ([0-9a-f]{7,}|unknown)\\)$"))
                     .match(lines[0])
                     .hasMatch(),
                 qPrintable(lines[0]));
        QVERIFY2(lines.contains(QStringLiteral("Qt %1").arg(QString::fromLatin1(qVersion()))),
                 qPrintable(r.out));
        // Then one "NAME VERSION" line per core library, in gp::core_library_versions() order and
        // with the same (run-time) versions as this test process sees.
        const auto libs = gp::core_library_versions();
        QVERIFY(libs.size() >= 8);
        int at = 0;
        for (const auto& lib : libs) {
            const QString line = QStringLiteral("%1 %2").arg(QString::fromStdString(lib.name),
                                                             QString::fromStdString(lib.version));
            const int i = int(lines.indexOf(line));
            QVERIFY2(i > at,
                     qPrintable(line + QStringLiteral(" missing or out of order in:\n") + r.out));
            at = i;
        }
        for (const char* name : {"HDF5", "oneTBB", "SQLite", "zstd", "lz4"}) {
            const QString prefix = QString::fromLatin1(name) + QLatin1Char(' ');
            auto it = std::find_if(lines.begin(), lines.end(),
                                   [&](const QString& l) { return l.startsWith(prefix); });
            QVERIFY2(
                it != lines.end() &&
                    QRegularExpression(QStringLiteral("^\\S+ \\d+\\.\\d+")).match(*it).hasMatch(),
                name);
        }
        QCOMPARE(lines[0].section(QLatin1Char(' '), 1, 1),
                 QString::fromStdString(std::string(gp::version())));
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
        QVERIFY2(QRegularExpression(QStringLiteral("^VTK 9\\.\\d+\\.\\d+"),
                                    QRegularExpression::MultilineOption)
                     .match(r.out)
                     .hasMatch(),
                 qPrintable(r.out));
#endif
    }
    // --view PANEL --screenshot: that panel alone at exactly the given size, not blank.
    void panelScreenshots_data() {
        QTest::addColumn<QString>("panel");
        for (const char* p : {"fingerprint", "adev", "coefficients", "share", "imfs", "table",
                              "difference", "report", "report2"})
            QTest::newRow(p) << QString::fromLatin1(p);
    }
    void panelScreenshots() {
        QFETCH(QString, panel);
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("panel.png"));
        auto r = run({QStringLiteral("--demo"), QStringLiteral("--view"), panel,
                      QStringLiteral("--screenshot"), out, QStringLiteral("--size"),
                      QStringLiteral("900x560")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QImage img(out);
        QCOMPARE(img.size(), QSize(900, 560));
        QVERIFY(gp::ui::imageVariance(img) > 100);
        // A panel is rendered at the size itself, never a scaled window grab.
        QVERIFY2(!r.err.contains(QStringLiteral("scaled")), qPrintable(r.err));
    }
    void panelNeedsTwoForDifference() {
        QTemporaryDir dir;
        auto r = run({QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"), QStringLiteral("--view"),
                      QStringLiteral("difference"), QStringLiteral("--screenshot"),
                      dir.filePath(QStringLiteral("d.png"))});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains(QStringLiteral("two analysed datasets")), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("d.png"))));
    }
    void badRecordingFails() {
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("time [s],gyro_x [deg/s]\n0,1\n0.01,oops\n");
        f.close();
        auto r =
            run({bad, QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("out.png"))});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains(QStringLiteral("bad.csv")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestGuiCli)
#include "tst_gui_cli.moc"
