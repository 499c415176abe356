// Fault injection: a recording piped to standard input ("-") is read once into memory and
// probed and parsed from that one buffer, so the result is byte-identical to reading the file,
// wherever the pipe's reads happen to cut it. What cannot come from a stream is said.
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultStdin : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void sameAsTheFile_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("file");
        // The corpus file has a line start where a buffered probe of the stream would stop.
        const QString cut = QStringLiteral(GYROPRINT_TEST_DATA "/bad/stdin_probe_cut.csv");
        QVERIFY(tmp.isValid());
        const QString big = write_file(tmp.filePath("rec.csv"), recording_text(50000, 41));
        for (const QString& f : {cut, big}) {
            const QString n = QFileInfo(f).fileName();
            QTest::newRow(qPrintable("allan " + n)) << QStringList{"allan"} << f;
            QTest::newRow(qPrintable("noise csv " + n))
                << QStringList{"noise", "--format", "csv"} << f;
            QTest::newRow(qPrintable("psd " + n)) << QStringList{"psd", "--segment", "256"} << f;
        }
    }

    void sameAsTheFile() {
        QFETCH(QStringList, args);
        QFETCH(QString, file);
        const QByteArray text = read_all(file);
        QStringList from_file = args, from_stdin = args;
        from_file.insert(1, file);
        from_stdin.insert(1, "-");
        const Run a = cli(from_file);
        QVERIFY2(a.status == 0, a.err.constData());
        Fault piped;
        piped.feed_stdin = true;
        piped.stdin_data = text;
        const Run b = cli(from_stdin, piped);
        QVERIFY2(b.status == 0, b.err.constData());
        QCOMPARE(b.out, a.out);
    }

    void refusedStreams_data() {
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<QString>("says");
        QTest::newRow("empty") << QByteArray() << "empty";
        QTest::newRow("hdf5") << QByteArray("\x89HDF\r\n\x1a\n", 8) + QByteArray(100, '\0')
                              << "save it to a file";
        QTest::newRow("mcap") << QByteArray("\x89MCAP0\r\n", 8) + QByteArray(100, '\0')
                              << "save it to a file";
    }

    void refusedStreams() {
        QFETCH(QByteArray, data);
        QFETCH(QString, says);
        Fault piped;
        piped.feed_stdin = true;
        piped.stdin_data = data;
        const Run r = cli({"allan", "-"}, piped);
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: standard input") && r.err.contains(says.toUtf8()),
                 r.err.constData());
    }
};

QTEST_GUILESS_MAIN(FaultStdin)
#include "tst_fault_stdin.moc"
