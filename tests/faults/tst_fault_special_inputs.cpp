// Fault injection: a FIFO or a character device given as a recording is refused at once,
// naming it, without opening it (a FIFO without a writer blocks open() forever, /dev/zero
// never ends): by the CLI and by the core readers the GUI uses.
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

#include "fault_support.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/ros_bag.hpp"

using namespace gp::fault;

namespace {
QString error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const gp::InputError& e) { return e.what(); }
    return {};
}
}   // namespace

class FaultSpecialInputs : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString fifo;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        fifo = tmp.filePath("imu.pipe");
        QVERIFY(::mkfifo(fifo.toLocal8Bit().constData(), 0600) == 0);
    }

    void cli_data() {
        QTest::addColumn<QString>("input");
        QTest::addColumn<QString>("says");
        QTest::newRow("fifo") << fifo << "named pipe";
        QTest::newRow("/dev/zero") << "/dev/zero"
                                   << "character device";
        QTest::newRow("/dev/urandom") << "/dev/urandom"
                                      << "character device";
    }

    void cli() {
        QFETCH(QString, input);
        QFETCH(QString, says);
        for (const QString cmd : {"allan", "noise", "emd", "emdav"}) {
            Fault quick;
            quick.timeout_ms = 10000;
            QStringList args{cmd, input};
            if (cmd == "emd") args << "--output" << tmp.filePath("d.csv");
            if (cmd == "emdav") args << "--output" << tmp.filePath("set");
            const Run r = gp::fault::cli(args, quick);
            QVERIFY2(r.finished, qPrintable(args.join(' ') + " did not finish"));
            QCOMPARE(r.status, 1);
            QVERIFY2(r.err.startsWith("error: " + input.toUtf8() + ": ") &&
                         r.err.contains(says.toUtf8()),
                     r.err.constData());
        }
    }

    // A pipe named as /dev/stdin: refused, pointing to "-".
    void devStdinPipe() {
        Fault piped;
        piped.feed_stdin = true;
        piped.stdin_data = recording_text(1000, 1);
        piped.timeout_ms = 10000;
        const Run r = gp::fault::cli({"allan", "/dev/stdin"}, piped);
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.contains("give -"), r.err.constData());
    }

    void coreReaders() {
        for (const QString& input : {fifo, QString("/dev/zero")}) {
            const std::string p = input.toStdString();
            for (const QString& e : {error_of([&] { gp::read_recording(p); }),
                                     error_of([&] { gp::read_text_recording(p); }),
                                     error_of([&] { gp::read_hdf5_recording(p); }),
                                     error_of([&] { gp::preview_text(p); }),
                                     error_of([&] { gp::list_bag_topics(p); })})
                QVERIFY2(e.startsWith(input + ": "), qPrintable(input + " -> '" + e + "'"));
        }
    }
};

QTEST_GUILESS_MAIN(FaultSpecialInputs)
#include "tst_fault_special_inputs.moc"
