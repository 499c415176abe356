// Fault injection: a text recording that shrinks while it is read (a logger restarting and
// truncating its file, a network share dropping) is an InputError naming the file, never a
// SIGBUS that ends the process. The file is truncated from the reader's own progress
// callback, so the shrinking happens mid-read every time.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <unistd.h>

#include "fault_support.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/recording_reader.hpp"

using namespace gp::fault;

class FaultShrinkingInput : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void truncatedWhileRead_data() {
        QTest::addColumn<qint64>("keep");
        QTest::newRow("to nothing") << qint64(0);
        QTest::newRow("to 100 bytes") << qint64(100);
        QTest::newRow("to 1 MB") << qint64(1'000'000);
    }

    void truncatedWhileRead() {
        QFETCH(qint64, keep);
        QVERIFY(tmp.isValid());
        const QString path = write_file(tmp.filePath("logger.csv"), recording_text(400000, 21));
        QVERIFY(QFileInfo(path).size() > 4'000'000);
        bool truncated = false;
        gp::Progress progress;
        progress.report = [&](std::string_view, double fraction) {
            if (truncated || fraction <= 0 || fraction >= 0.5) return;
            truncated = ::truncate(path.toLocal8Bit().constData(), keep) == 0;
        };
        QString message;
        try {
            gp::read_recording(path.toStdString(), {}, &progress);
        } catch (const gp::InputError& e) { message = e.what(); }
        QVERIFY(truncated);
        QVERIFY2(message.startsWith(path + ": ") && message.contains("shrank"),
                 qPrintable(message));
    }

    // The CLI says the same and exits 1 (the file shrinks between a first read and the next).
    void nothingLeftAfterwards() {
        const QString path = write_file(tmp.filePath("gone.csv"), recording_text(1000, 22));
        QVERIFY(::truncate(path.toLocal8Bit().constData(), 0) == 0);
        const Run r = cli({"allan", path});
        QCOMPARE(r.status, 1);
        QVERIFY(r.err.contains(path.toUtf8()));
    }
};

QTEST_GUILESS_MAIN(FaultShrinkingInput)
#include "tst_fault_shrinking_input.moc"
