// Fault injection: absurd values of numeric options. A rate or interval that is not a finite
// decimal number (nan, inf, hex, a denormal) or lies outside the plausible range is a usage
// error (exit 2) naming the option in a short message, before any output is written; nothing
// reaches a results file as "inf".
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultOptionValues : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString rec;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        rec = write_file(tmp.filePath("rec.csv"), recording_text(4000, 5));
    }

    void refused_data() {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<QString>("option");
        QTest::newRow("rate 1e200") << QStringList{"--rate", "1e200"} << "--rate";
        QTest::newRow("rate nan") << QStringList{"--rate", "nan"} << "--rate";
        QTest::newRow("rate inf") << QStringList{"--rate", "inf"} << "--rate";
        QTest::newRow("rate hex") << QStringList{"--rate", "0x10"} << "--rate";
        QTest::newRow("rate denormal") << QStringList{"--rate", "4.9e-324"} << "--rate";
        QTest::newRow("rate 1e400") << QStringList{"--rate", "1e400"} << "--rate";
        QTest::newRow("tau0 1e300") << QStringList{"--tau0", "1e300"} << "--tau0";
        QTest::newRow("tau0 denormal") << QStringList{"--tau0", "1e-310"} << "--tau0";
        QTest::newRow("tau0 nan") << QStringList{"--tau0", "NaN"} << "--tau0";
        QTest::newRow("sd negative") << QStringList{"--sd", "-1"} << "--sd";
        QTest::newRow("noise hex") << QStringList{"--noise", "0x1p-2"} << "--noise";
    }

    void refused() {
        QFETCH(QStringList, options);
        QFETCH(QString, option);
        const QString out = tmp.filePath("set");
        for (const QStringList& cmd :
             {QStringList{"allan", rec}, QStringList{"emdav", rec, "--output", out}}) {
            if (cmd.front() == "allan" && (option == "--sd" || option == "--noise")) continue;
            const Run r = cli(cmd + options);
            QCOMPARE(r.status, 2);
            QVERIFY2(r.err.contains(option.toUtf8()), r.err.constData());
            // Readable: no DBL_MAX spelled out in 310 digits, no "inf" of a computed value.
            QVERIFY2(r.err.size() < 400, r.err.constData());
            QVERIFY2(!r.err.contains("179769313486231570"), r.err.constData());
            QVERIFY(r.out.isEmpty());
            QVERIFY(!QFileInfo::exists(out));
        }
    }

    void plainNumbersAccepted() {
        for (const QString rate : {"100", "+100", "1e2", "100.0"}) {
            const Run r = cli({"allan", rec, "--rate", rate});
            QVERIFY2(r.status == 0, r.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(FaultOptionValues)
#include "tst_fault_option_values.moc"
