// The exact command-line contract of `gyroprint` (automated checks rely on it):
// --screenshot with --demo or files writes a PNG of the given size and exits 0; failures
// exit non-zero with the reason on stderr.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "export/exporters.hpp"

class TestGuiCli : public QObject {
    Q_OBJECT
private:
    struct Run { int code; QString out, err; };
    Run run(const QStringList& args, int timeoutMs = 300000) {
        QProcess p;
        auto env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_XCB_GL_INTEGRATION"), QStringLiteral("xcb_glx"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(GYROPRINT_GUI), args);
        if (!p.waitForFinished(timeoutMs)) { p.kill(); p.waitForFinished(); return {-1, {}, QStringLiteral("timeout")}; }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
                QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
    }
private slots:
    void demoScreenshot() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("demo.png"));
        auto r = run({QStringLiteral("--demo"), QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("1280x800")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QImage img(out);
        QCOMPARE(img.size(), QSize(1280, 800));
        QVERIFY(gp::ui::imageVariance(img) > 100);
    }
    void fileScreenshotDefaultSize() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("fog.png"));
        auto r = run({QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"), QStringLiteral("--screenshot"), out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QImage img(out);
        QCOMPARE(img.size(), QSize(1600, 1000));
        QVERIFY(gp::ui::imageVariance(img) > 100);
    }
    void failures_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("needle");
        QTest::newRow("missing file") << QStringList{QStringLiteral("/nonexistent/x.csv"), QStringLiteral("--screenshot"), QStringLiteral("OUT")} << "no such file";
        QTest::newRow("bad size") << QStringList{QStringLiteral("--demo"), QStringLiteral("--screenshot"), QStringLiteral("OUT"), QStringLiteral("--size"), QStringLiteral("huge")} << "--size";
        QTest::newRow("nothing to show") << QStringList{QStringLiteral("--screenshot"), QStringLiteral("OUT")} << "FILES or --demo";
        QTest::newRow("unwritable output") << QStringList{QStringLiteral("--demo"), QStringLiteral("--screenshot"), QStringLiteral("/nonexistent/dir/out.png")} << "cannot write";
    }
    void failures() {
        QFETCH(QStringList, args);
        QFETCH(QString, needle);
        QTemporaryDir dir;
        for (auto& a : args) if (a == QLatin1String("OUT")) a = dir.filePath(QStringLiteral("out.png"));
        auto r = run(args);
        QVERIFY2(r.code != 0, qPrintable(r.out));
        QVERIFY2(r.err.contains(needle), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out.png"))));
    }
    void badRecordingFails() {
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("time [s],gyro_x [deg/s]\n0,1\n0.01,oops\n");
        f.close();
        auto r = run({bad, QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("out.png"))});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains(QStringLiteral("bad.csv")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestGuiCli)
#include "tst_gui_cli.moc"
