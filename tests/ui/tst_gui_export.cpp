// The headless export contract of `gyroprint FILE --export KIND=PATH ...`: the window's own
// load, analysis and export path, run without a person. For the same file and settings the
// tables are gyroprint-cli emdav's, byte for byte; the saved settings (and only they) apply.
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <unistd.h>

#include "export/exporters.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gzip_file.hpp"
#include "session/analysis_settings.hpp"

using namespace gp;
using namespace gp::ui;

class TestGuiExport : public QObject {
    Q_OBJECT
    struct Run {
        int code;
        QString out, err;
    };
    QTemporaryDir profile_;   // XDG_CONFIG_HOME of the GUI runs: never the user's profile

    Run run(const QString& program, const QStringList& args) {
        QProcess p;
        auto env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_XCB_GL_INTEGRATION"), QStringLiteral("xcb_glx"));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), profile_.path());
        p.setProcessEnvironment(env);
        p.start(program, args);
        if (!p.waitForFinished(600000)) {
            p.kill();
            p.waitForFinished();
            return {-1, {}, QStringLiteral("timeout")};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
                QString::fromUtf8(p.readAllStandardOutput()),
                QString::fromUtf8(p.readAllStandardError())};
    }
    static QByteArray bytes(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
    QString profileFile() const {
        return profile_.filePath(QStringLiteral("Gyroprint/gyroprint.conf"));
    }
    // GUI --export coefficients/av next to gyroprint-cli emdav with `cliArgs`, compared byte for byte.
    void expectSameTables(const QString& input, const QStringList& cliArgs) {
        QTemporaryDir dir;
        const QString c = dir.filePath(QStringLiteral("gui-coefficients.csv")),
                      av = dir.filePath(QStringLiteral("gui-av.csv"));
        const auto g = run(QStringLiteral(GYROPRINT_GUI),
                           {input, QStringLiteral("--export"), QStringLiteral("coefficients=") + c,
                            QStringLiteral("--export"), QStringLiteral("av=") + av});
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QVERIFY2(g.out.contains(QStringLiteral("wrote ") + c), qPrintable(g.out));
        const QString out = dir.filePath(QStringLiteral("cli"));
        const auto k =
            run(QStringLiteral(GYROPRINT_CLI),
                QStringList{QStringLiteral("emdav"), input, QStringLiteral("-o"), out} + cliArgs);
        QVERIFY2(k.code == 0, qPrintable(k.err));
        const QByteArray cliC = bytes(out + QStringLiteral("/coefficients.csv")),
                         cliAv = bytes(out + QStringLiteral("/av.csv"));
        QVERIFY(cliC.count('\n') > 3 && cliAv.count('\n') > 20);
        QCOMPARE(bytes(c), cliC);
        QCOMPARE(bytes(av), cliAv);
    }

private slots:
    void init() { QFile::remove(profileFile()); }

    // A fresh profile: the GUI analyses with the CLI's defaults.
    void defaultsMatchTheCli_data() {
        QTest::addColumn<QString>("input");
        QTest::newRow("FOG demo") << QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");
        QTest::newRow("MEMS demo") << QStringLiteral(GYROPRINT_DEMO_DIR "/mems_demo.csv");
    }
    void defaultsMatchTheCli() {
        QFETCH(QString, input);
        expectSameTables(input, {});
    }
    void realSensorMatchesTheCli() {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("adis16405_unit3.csv"));
        QVERIFY(gyroprint::test::gunzip_file(GYROPRINT_TEST_DATA "/real/adis16405_unit3.csv.gz",
                                             csv.toStdString()));
        expectSameTables(csv, {});
    }
    // Settings saved by the window are the ones --export analyses with.
    void savedSettingsApply() {
        AnalysisSettings s;
        s.emdav.estimator = Estimator::Mdev;
        s.emdav.taus = parse_tau_grid("per-decade:10");
        s.emdav.noise_method = NoiseMethod::Slope;
        s.emdav.emd.rule = StopRule::FixedSifts;
        s.emdav.emd.fixed_sifts = 8;
        {
            QSettings qs(profileFile(), QSettings::IniFormat);
            s.save(qs);
        }
        expectSameTables(
            QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"),
            {QStringLiteral("--estimator"), QStringLiteral("mdev"), QStringLiteral("--taus"),
             QStringLiteral("per-decade:10"), QStringLiteral("--coefficients"),
             QStringLiteral("slope"), QStringLiteral("--stop"), QStringLiteral("fixed"),
             QStringLiteral("--max-sifts"), QStringLiteral("8")});
    }
    // Every kind writes a file that is what it says.
    void everyKind() {
        QTemporaryDir dir;
        const QString in = QStringLiteral(GYROPRINT_DEMO_DIR "/mems_demo.csv");
        QStringList args{in};
        const QStringList kinds{QStringLiteral("coefficients"),
                                QStringLiteral("av"),
                                QStringLiteral("imfs"),
                                QStringLiteral("denoised"),
                                QStringLiteral("fingerprint-png"),
                                QStringLiteral("report-pdf")};
        const QStringList names{QStringLiteral("c.csv"),    QStringLiteral("av.csv"),
                                QStringLiteral("imfs.csv"), QStringLiteral("d.csv"),
                                QStringLiteral("fp.png"),   QStringLiteral("r.pdf")};
        for (int i = 0; i < kinds.size(); ++i)
            args << QStringLiteral("--export")
                 << kinds[i] + QLatin1Char('=') + dir.filePath(names[i]);
        const auto r = run(QStringLiteral(GYROPRINT_GUI), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(bytes(dir.filePath(QStringLiteral("imfs.csv"))).startsWith("imf1,"));
        QVERIFY(bytes(dir.filePath(QStringLiteral("d.csv")))
                    .startsWith("time [s],denoised from level "));
        const QImage png(dir.filePath(QStringLiteral("fp.png")));
        QVERIFY(!png.isNull());
        QVERIFY(imageVariance(png) > 100);
        QVERIFY(bytes(dir.filePath(QStringLiteral("r.pdf"))).startsWith("%PDF-"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(),
                 names.size());   // no temporary left
    }
    void failures_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("needle");
        const QString fog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");
        QTest::newRow("unknown kind")
            << QStringList{fog, QStringLiteral("--export"), QStringLiteral("spreadsheet=OUT")} << 2
            << "KIND one of";
        QTest::newRow("no path") << QStringList{fog, QStringLiteral("--export"),
                                                QStringLiteral("av")}
                                 << 2 << "KIND=PATH";
        QTest::newRow("no file") << QStringList{QStringLiteral("--export"),
                                                QStringLiteral("av=OUT")}
                                 << 2 << "exactly one";
        QTest::newRow("missing file")
            << QStringList{QStringLiteral("/nonexistent/x.csv"), QStringLiteral("--export"),
                           QStringLiteral("av=OUT")}
            << 1 << "no such file";
        QTest::newRow("output is the input")
            << QStringList{QStringLiteral("IN"), QStringLiteral("--export"),
                           QStringLiteral("av=IN")}
            << 2 << "is the input";
        QTest::newRow("output is a hard link of the input")
            << QStringList{QStringLiteral("IN"), QStringLiteral("--export"),
                           QStringLiteral("av=HLNK")}
            << 2 << "is the input";
        QTest::newRow("two kinds, one path")
            << QStringList{fog, QStringLiteral("--export"), QStringLiteral("av=OUT"),
                           QStringLiteral("--export"), QStringLiteral("imfs=OUT")}
            << 2 << "already the output";
        QTest::newRow("unwritable") << QStringList{fog, QStringLiteral("--export"),
                                                   QStringLiteral("av=/nonexistent/dir/av.csv")}
                                    << 1 << "--export av=";
        QTest::newRow("bad recording")
            << QStringList{QStringLiteral("BAD"), QStringLiteral("--export"),
                           QStringLiteral("av=OUT")}
            << 1 << "BAD";
    }
    void failures() {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, needle);
        QTemporaryDir dir;
        const QString in = dir.filePath(QStringLiteral("in.csv")),
                      bad = dir.filePath(QStringLiteral("bad.csv"));
        QVERIFY(QFile::copy(QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"), in));
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("time,gyro\n0,abc\n");
        }
        QVERIFY(::link(QFile::encodeName(in).constData(),
                       QFile::encodeName(dir.filePath(QStringLiteral("link.csv"))).constData()) ==
                0);
        const QByteArray before = bytes(in);
        for (auto& a : args) {
            a.replace(QStringLiteral("OUT"), dir.filePath(QStringLiteral("out.csv")));
            a.replace(QStringLiteral("IN"), in);
            a.replace(QStringLiteral("BAD"), bad);
            a.replace(QStringLiteral("HLNK"), dir.filePath(QStringLiteral("link.csv")));
        }
        needle.replace(QStringLiteral("BAD"), QStringLiteral("bad.csv"));
        const auto r = run(QStringLiteral(GYROPRINT_GUI), args);
        QVERIFY2(r.code == code, qPrintable(QStringLiteral("exit %1: %2").arg(r.code).arg(r.err)));
        QVERIFY2(r.err.contains(needle), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out.csv"))));
        QCOMPARE(bytes(in), before);   // the recording is never touched
    }
};

QTEST_GUILESS_MAIN(TestGuiExport)
#include "tst_gui_export.moc"
