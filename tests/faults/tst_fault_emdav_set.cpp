// Fault injection: emdav --output DIR is one set. A write that fails part-way (a full disk,
// here a file size limit that fails the large imfs.csv as a full disk would, or SIGTERM)
// leaves the previous run's files byte for byte; a run without --imfs removes the previous
// imfs.csv.
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QMap>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

#include "fault_support.hpp"

using namespace gp::fault;

namespace {
QMap<QString, QByteArray> folder_contents(const QString& dir) {
    QMap<QString, QByteArray> out;
    for (const QString& n : QDir(dir).entryList(QDir::Files | QDir::Hidden))
        out[n] = read_all(dir + "/" + n);
    return out;
}
}   // namespace

class FaultEmdavSet : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void initTestCase() { QVERIFY(tmp.isValid()); }

    void failedWriteKeepsPreviousSet() {
        const QString a = write_file(tmp.filePath("a.csv"), recording_text(20000, 1));
        const QString b = write_file(tmp.filePath("b.csv"), recording_text(20000, 2));
        const QString out = tmp.filePath("set");
        Run r = cli({"emdav", a, "--output", out, "--imfs"});
        QVERIFY2(r.status == 0, r.err.constData());
        const auto before = folder_contents(out);
        QCOMPARE(before.keys(),
                 (QStringList{"av.csv", "coefficients.csv", "imfs.csv", "summary.json"}));
        QVERIFY(before["imfs.csv"].size() > 2'000'000);
        QVERIFY(before["summary.json"].size() < 500'000);

        Fault full;
        full.file_size_limit = 1'000'000;   // every other member fits, imfs.csv does not
        r = cli({"emdav", b, "--output", out, "--imfs"}, full);
        QVERIFY2(r.finished && !r.crashed, r.err.constData());
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.contains("imfs.csv"), r.err.constData());
        const auto after = folder_contents(out);
        QCOMPARE(after.keys(), before.keys());   // and no temporary file
        for (const auto& k : before.keys())
            QVERIFY2(after[k] == before[k], qPrintable(k + " changed"));
    }

    // Root only: the same with a real full disk, an 8 MiB tmpfs in a private mount namespace
    // (one set with its 5 MB imfs.csv fits, a second imfs.csv beside it does not).
    void fullTmpfsKeepsPreviousSet() {
        if (!can_use_private_mounts()) QSKIP("a tmpfs of our own needs root and unshare");
        const QString a = write_file(tmp.filePath("fa.csv"), recording_text(20000, 3));
        const QString b = write_file(tmp.filePath("fb.csv"), recording_text(20000, 4));
        const QString disk = tmp.filePath("disk");
        QDir().mkpath(disk);
        const Run r = in_private_mounts(
            "mount -t tmpfs -o size=8m tmpfs \"$1\" && \"$2\" emdav \"$3\" --output \"$1/set\" "
            "--imfs || exit 90; "
            "cd \"$1/set\" && sha256sum * > \"$1/../before.sum\"; "
            "\"$2\" emdav \"$4\" --output \"$1/set\" --imfs; rc=$?; [ $rc = 1 ] || exit 91; "
            "cd \"$1/set\" && sha256sum -c --quiet \"$1/../before.sum\" || exit 92; "
            "[ -z \"$(ls -A \"$1/set\" | grep tmp)\" ] || exit 93; exit 0",
            {disk, QStringLiteral(GYROPRINT_CLI), a, b});
        QVERIFY2(r.status == 0, qPrintable("step " + QString::number(r.status) + ": " + r.err));
    }

    // SIGTERM while imfs.csv is being written (its temporary file has grown past 1 MB).
    void signalWhileImfsWrittenKeepsPreviousSet() {
        const QString a = write_file(tmp.filePath("sa.csv"), recording_text(5000, 6));
        const QString b = write_file(tmp.filePath("sb.csv"), recording_text(200000, 7));
        const QString out = tmp.filePath("set3");
        const Run r = cli({"emdav", a, "--output", out, "--imfs"});
        QCOMPARE(r.status, 0);
        const auto before = folder_contents(out);
        QProcess p;
        p.start(QStringLiteral(GYROPRINT_CLI), {"emdav", b, "--output", out, "--imfs"});
        QVERIFY(p.waitForStarted());
        QElapsedTimer t;
        t.start();
        bool writing = false;
        while (!writing && p.state() == QProcess::Running && t.elapsed() < 120000) {
            for (const QString& n : temporary_files(out))
                if (QFileInfo(out + "/" + n).size() > 1'000'000) writing = true;
            if (!writing) QTest::qWait(1);
        }
        if (!writing) QSKIP("imfs.csv was written before its temporary file could be seen");
        ::kill(pid_t(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        const auto after = folder_contents(out);
        QCOMPARE(after.keys(), before.keys());
        for (const auto& k : before.keys())
            QVERIFY2(after[k] == before[k], qPrintable(k + " changed"));
    }

    void runWithoutImfsRemovesTheOldOne() {
        const QString a = write_file(tmp.filePath("c.csv"), recording_text(5000, 5));
        const QString out = tmp.filePath("set2");
        Run r = cli({"emdav", a, "--output", out, "--imfs"});
        QCOMPARE(r.status, 0);
        QVERIFY(QFile::exists(out + "/imfs.csv"));
        write_file(out + "/notes.txt", "mine\n");
        r = cli({"emdav", a, "--output", out});
        QCOMPARE(r.status, 0);
        QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden),
                 (QStringList{"av.csv", "coefficients.csv", "notes.txt", "summary.json"}));
    }
};

QTEST_GUILESS_MAIN(FaultEmdavSet)
#include "tst_fault_emdav_set.moc"
