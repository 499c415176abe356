// Fault injection: inputs and names that used to give misleading messages or none. Each is
// either read correctly or refused with a message that says what is wrong, where (file, line),
// and what was expected.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <charconv>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultMessages : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QByteArray text;
    QString rec;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        text = recording_text(3000, 13);
        rec = write_file(tmp.filePath("rec.csv"), text);
    }

    // Upper-case extensions, as cameras, Windows tools and FAT volumes write them.
    void upperCaseExtensions() {
        for (const QString out : {"IMFS.CSV", "IMFS.H5"}) {
            const Run r = cli({"emd", rec, "--output", tmp.filePath(out)});
            QVERIFY2(r.status == 0, r.err.constData());
            QVERIFY(QFileInfo(tmp.filePath(out)).size() > 0);
        }
    }

    // Layouts that read as the plain file: CR-only line ends, a delimiter ending every line, a
    // Latin-1 degree sign in the header.
    void sameAsPlain_data() {
        QTest::addColumn<QByteArray>("bytes");
        QByteArray cr = text, trailing, latin1 = text;
        cr.replace('\n', '\r');
        for (const QByteArray& line : text.split('\n'))
            if (!line.isEmpty()) trailing += line + ",\n";
        latin1.replace("[deg/s]", "[\xb0/s]");
        QTest::newRow("CR only") << cr;
        QTest::newRow("CR LF") << QByteArray(text).replace("\n", "\r\n");
        QTest::newRow("trailing delimiter") << trailing;
        QTest::newRow("trailing delimiter, CR only") << QByteArray(trailing).replace('\n', '\r');
        QTest::newRow("Latin-1 degree sign") << latin1;
    }

    void sameAsPlain() {
        QFETCH(QByteArray, bytes);
        const QString f = write_file(tmp.filePath("layout.csv"), bytes);
        for (const QString cmd : {"allan", "noise"}) {
            const Run plain = cli({cmd, rec});
            const Run r = cli({cmd, f});
            QVERIFY2(r.status == 0, r.err.constData());
            QCOMPARE(r.out, plain.out);
        }
    }

    void lastLineCut() {
        const QString f = write_file(tmp.filePath("cut.csv"), text + "30.00,1.2e");
        const Run r = cli({"allan", f});
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ":3002: ") && r.err.contains("\"1.2e\""),
                 r.err.constData());
    }

    void timeColumnChosen() {
        for (const QString c : {"time", "1", "time [s]"}) {
            const Run r = cli({"noise", rec, "--column", c, "--units", "deg/s"});
            QCOMPARE(r.status, 1);
            QVERIFY2(r.err.contains("is the time column") && !r.err.contains("internal error"),
                     r.err.constData());
        }
    }

    // Header names from the file reach messages escaped and cut.
    void headerNamesEscaped() {
        const QByteArray hostile = "gyro\x1b[2J" + QByteArray(100000, 'y');
        QByteArray t = text;
        t.replace("gyro_x [deg/s]", hostile);
        const QString f = write_file(tmp.filePath("hostile.csv"), t);
        const Run r = cli({"allan", f, "--column", "nope"});
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.contains("gyro\\x1b[2J") && !r.err.contains('\x1b'),
                 r.err.left(300).constData());
        QVERIFY2(r.err.size() < 1000, r.err.left(300).constData());
    }

    // noise --format csv prints the shortest form that reads back to the same double.
    void noiseCsvShortest() {
        const Run r = cli({"noise", rec, "--format", "csv"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QList<QByteArray> cells = r.out.split('\n').value(1).split(',');
        QVERIFY(cells.size() > 2);
        int numbers = 0;
        for (const QByteArray& c : cells.mid(1, 5)) {
            if (c.isEmpty()) continue;
            const double v = c.toDouble();
            char buf[32];
            const auto res = std::to_chars(buf, buf + sizeof buf, v);
            QCOMPARE(c, QByteArray(buf, int(res.ptr - buf)));
            ++numbers;
        }
        QVERIFY(numbers > 0);
    }

    // Names near NAME_MAX (255 bytes): the temporary name and batch's results names must not
    // push past it.
    void longNames() {
        const QString name = QString(240, QLatin1Char('n'));
        const Run a = cli({"allan", rec, "--output", tmp.filePath(name + ".csv")});
        QVERIFY2(a.status == 0, a.err.constData());
        QDir(tmp.path()).mkpath("long");
        QVERIFY(QFile::copy(rec, tmp.filePath("long/" + name + ".csv")));
        QVERIFY(QFile::copy(rec, tmp.filePath("long/" + name + ".tsv.csv")));
        const QString out = tmp.filePath("long_out");
        const Run b = cli({"batch", tmp.filePath("long"), "--output", out});
        QVERIFY2(b.status == 0, b.err.constData());
        const QStringList results = QDir(out).entryList({"*.gyroprint.h5"}, QDir::Files);
        QCOMPARE(results.size(), 2);
        QVERIFY(!read_all(out + "/summary.csv").contains(",error,"));
    }
};

QTEST_GUILESS_MAIN(FaultMessages)
#include "tst_fault_messages.moc"
