// Fault injection: inputs and options that would need far more memory or time than a machine
// has (a line of 16 M cells, 1e9 EEMD trials, CEEMDAN's trials x N noise). Each is refused early, or fails under an address-space limit, with a message naming the
// file or the option instead of a bare "out of memory" (or days of silent work).
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultMemoryLimits : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void initTestCase() { QVERIFY(tmp.isValid()); }

    // 16 M cells on one line (a file without line ends) would become 16 M channels: 12 GB.
    void oneHugeLine() {
        QByteArray line;
        line.reserve(32 << 20);
        for (int i = 0; i < (16 << 20); ++i) line += i ? ",7" : "7";
        const QString f = write_file(tmp.filePath("one_line.csv"), line);
        const Run r = cli_with_memory_limit(qint64(2) << 30, {"allan", f, "--rate", "100"});
        QVERIFY(r.finished);
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ":1: the line has 16777216 cells"),
                 r.err.constData());
        QVERIFY2(r.ms < 10000, qPrintable(QString::number(r.ms)));
    }

    void tooManyTrials() {
        const QString f = write_file(tmp.filePath("rec.csv"), recording_text(500, 2));
        Fault quick;
        quick.timeout_ms = 10000;
        const Run r = cli({"emd", f, "--method", "eemd", "--trials", "1000000000", "--output",
                           tmp.filePath("e.csv")},
                          quick);
        QVERIFY(r.finished);
        QCOMPARE(r.status, 2);
        QVERIFY2(r.err.contains("--trials") && r.err.contains("100000"), r.err.constData());
    }

    // CEEMDAN keeps trials x N doubles: 1e5 x 1e6 (800 GB) is refused before it is allocated.
    void ceemdanEstimate() {
        const QString f = write_file(tmp.filePath("million.csv"), recording_text(1000000, 5));
        Fault quick;
        quick.timeout_ms = 30000;
        const Run r = cli({"emd", f, "--method", "ceemdan", "--trials", "100000", "--output",
                           tmp.filePath("m.csv")},
                          quick);
        QVERIFY(r.finished);
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.contains("100000 trials x 1000000 samples need 800000 MB"),
                 r.err.constData());
        QVERIFY2(r.ms < 20000, qPrintable(QString::number(r.ms)));
    }

    // Out of memory in the analysis names the recording.
    void outOfMemoryNamesTheFile() {
#ifdef GYROPRINT_SANITIZE
        QSKIP("needs an address-space limit, which sanitizer builds cannot run under");
#endif
        const QString f = write_file(tmp.filePath("long.csv"), recording_text(4000, 3));
        const Run r =
            cli_with_memory_limit(400 << 20, {"emd", f, "--method", "ceemdan", "--trials", "20000",
                                              "--output", tmp.filePath("c.csv")});
        QVERIFY(r.finished);
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ": out of memory"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(FaultMemoryLimits)
#include "tst_fault_memory_limits.moc"
