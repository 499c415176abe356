// Fault injection: SIGTERM or SIGINT while an output is written leaves no temporary file and
// the previous output as it was; temporary files that a killed run left (our own naming, a
// process that no longer exists) are removed by the next write into that folder, and nothing
// else is.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <unistd.h>

#include "fault_support.hpp"
#include "gyroprint/io/temp_files.hpp"

using namespace gp::fault;

namespace {
// The id of a process that has ended (and so is very unlikely to exist again this soon).
qint64 ended_pid() {
    QProcess p;
    p.start("true", {});
    if (!p.waitForStarted()) return 999999;
    const qint64 pid = p.processId();
    p.waitForFinished();
    return pid;
}
}   // namespace

class FaultSignals : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString big;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        big = write_file(tmp.filePath("big.csv"), recording_text(400000, 7));
    }

    void signalWhileWriting_data() {
        QTest::addColumn<int>("sig");
        QTest::newRow("SIGTERM") << int(SIGTERM);
        QTest::newRow("SIGINT") << int(SIGINT);
    }

    // emd writes a ~130 MB CSV; the signal arrives as soon as its temporary file appears.
    void signalWhileWriting() {
        QFETCH(int, sig);
        const QString dir = tmp.filePath(QString("out-%1").arg(sig));
        QDir().mkpath(dir);
        const QString out = write_file(dir + "/imfs.csv", "previous\n");
        QProcess p;
        p.start(QStringLiteral(GYROPRINT_CLI), {"emd", big, "--output", out});
        QVERIFY(p.waitForStarted());
        QElapsedTimer t;
        t.start();
        bool seen = false;
        while (!seen && p.state() == QProcess::Running && t.elapsed() < 120000) {
            seen = !temporary_files(dir).isEmpty();
            if (!seen) QTest::qWait(1);
        }
        if (!seen) QSKIP("the output was written before its temporary file could be seen");
        ::kill(pid_t(p.processId()), sig);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);   // dies of the signal, as without a handler
        QVERIFY2(temporary_files(dir).isEmpty(), qPrintable(temporary_files(dir).join(", ")));
        QCOMPARE(read_all(out), QByteArray("previous\n"));
    }

    // A signal taken by any thread while a set is switched in waits for the switch to end.
    void deferredDuringCriticalSection() {
        static volatile std::sig_atomic_t got = 0;
        ::signal(SIGUSR1, [](int) { got = got + 1; });
        {
            gp::CriticalSection switching;
            QVERIFY(gp::defer_signal(SIGUSR1));
            QCOMPARE(int(got), 0);
        }
        QCOMPARE(int(got), 1);
        QVERIFY(!gp::defer_signal(SIGUSR1));
        ::signal(SIGUSR1, SIG_DFL);
    }

    void staleTemporaryFilesSwept() {
        const QString dir = tmp.filePath("stale");
        QDir().mkpath(dir);
        const qint64 dead = ended_pid(), alive = ::getpid();
        const QStringList gone{QString(".gyroprint-%1-1.tmp").arg(dead),
                               QString("av.csv.tmp-%1-123456").arg(dead)};
        const QStringList kept{QString(".gyroprint-%1-1.tmp").arg(alive), "notes.tmp-draft",
                               "x.tmp-12-ab", "y.tmp", QString("notes.tmp-%1-05").arg(dead)};
        for (const QString& n : gone + kept) write_file(dir + "/" + n, "partial");
        const QString in = write_file(tmp.filePath("small.csv"), recording_text(2000, 8));
        const Run r = cli({"allan", in, "--output", dir + "/adev.csv"});
        QVERIFY2(r.status == 0, r.err.constData());
        for (const QString& n : gone)
            QVERIFY2(!QFile::exists(dir + "/" + n), qPrintable(n + " was not removed"));
        for (const QString& n : kept)
            QVERIFY2(QFile::exists(dir + "/" + n), qPrintable(n + " was removed"));
    }
};

QTEST_GUILESS_MAIN(FaultSignals)
#include "tst_fault_signals.moc"
