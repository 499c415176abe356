// Fault injection: outputs that are not plain files. A device, a FIFO or standard output is
// written through and stays what it was; a symbolic link stays a link and its target gets
// the content; a name of NAME_MAX bytes works; a replaced file keeps its permissions.
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include "fault_support.hpp"

using namespace gp::fault;

namespace {
bool is_char_device(const QString& p) {
    struct stat st {};
    return ::stat(p.toLocal8Bit().constData(), &st) == 0 && S_ISCHR(st.st_mode);
}
bool is_fifo(const QString& p) {
    struct stat st {};
    return ::lstat(p.toLocal8Bit().constData(), &st) == 0 && S_ISFIFO(st.st_mode);
}
}   // namespace

class FaultOutputTargets : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString in;
    QByteArray expected;   // allan's CSV for `in`

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        in = write_file(tmp.filePath("rec.csv"), recording_text(3000, 11));
        const Run r = cli({"allan", in});
        QCOMPARE(r.status, 0);
        expected = r.out;
        QVERIFY(expected.startsWith("tau_s,"));
    }

    // /dev/null and /dev/stdout by those exact names. As root the run is in a private mount
    // namespace with its own /dev (a tmpfs holding a fresh null node and the stdout link), so
    // that a writer that replaced them could not touch the real ones.
    void devNullAndDevStdout() {
        const QString check =
            "\"$@\"; rc=$?; [ -c /dev/null ] || exit 97; [ -L /dev/stdout ] || exit 98; exit $rc";
        for (const QString target : {"/dev/null", "/dev/stdout"}) {
            const QStringList args{"allan", in, "--output", target};
            Run r;
            if (can_use_private_mounts()) {
                r = in_private_mounts(
                    "mount -t tmpfs tmpfs /dev && mknod -m 666 /dev/null c 1 3 && "
                    "ln -s /proc/self/fd /dev/fd && ln -s /proc/self/fd/1 /dev/stdout && " +
                        check,
                    QStringList{QStringLiteral(GYROPRINT_CLI)} + args);
            } else {
                r = cli(args);
                QVERIFY(is_char_device("/dev/null"));
            }
            QVERIFY2(r.status == 0,
                     qPrintable(target + ": status " + QString::number(r.status) + " " + r.err));
            QCOMPARE(r.out, target == "/dev/stdout" ? expected : QByteArray());
        }
    }

    // A character device node of our own (root only: mknod) is written, not replaced.
    void characterDeviceNode() {
        if (::geteuid() != 0) QSKIP("creating a device node needs root");
        const QString node = tmp.filePath("null");
        QVERIFY(::mknod(node.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 3)) == 0);
        const Run r = cli({"allan", in, "--output", node});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(is_char_device(node));
        QVERIFY(temporary_files(tmp.path()).isEmpty());
    }

    // A FIFO with a reader: the reader gets the CSV, the FIFO stays a FIFO.
    void fifo() {
        const QString fifo = tmp.filePath("pipe");
        QVERIFY(::mkfifo(fifo.toLocal8Bit().constData(), 0600) == 0);
        QProcess reader;
        reader.start("cat", {fifo});
        QVERIFY(reader.waitForStarted());
        const Run r = cli({"allan", in, "--output", fifo});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(reader.waitForFinished(10000));
        QCOMPARE(reader.readAllStandardOutput(), expected);
        QVERIFY(is_fifo(fifo));
    }

    // "-" and a link to this process's standard output (as /dev/stdout is).
    void standardOutput() {
        Run r = cli({"allan", in, "--output", "-"});
        QCOMPARE(r.status, 0);
        QCOMPARE(r.out, expected);
        const QString link = tmp.filePath("stdout-link");
        QVERIFY(QFile::link("/proc/self/fd/1", link));
        r = cli({"allan", in, "--output", link});
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(r.out, expected);
        QVERIFY(QFileInfo(link).isSymLink());
    }

    // A relative link (to an existing and to a missing target): the target is written, the
    // link stays a link, no temporary file is left beside either.
    void symbolicLinks() {
        QDir(tmp.path()).mkpath("real");
        write_file(tmp.filePath("real/a.csv"), "old\n");
        QVERIFY(QFile::link("real/a.csv", tmp.filePath("a-link.csv")));
        QVERIFY(QFile::link("real/b.csv", tmp.filePath("b-link.csv")));
        for (const QString name : {"a", "b"}) {
            const QString link = tmp.filePath(name + "-link.csv");
            const Run r = cli({"allan", in, "--output", link});
            QVERIFY2(r.status == 0, r.err.constData());
            QVERIFY(QFileInfo(link).isSymLink());
            QCOMPARE(read_all(tmp.filePath("real/" + name + ".csv")), expected);
        }
        QVERIFY(temporary_files(tmp.path()).isEmpty());
        QVERIFY(temporary_files(tmp.filePath("real")).isEmpty());
    }

    // The longest name the file system takes (255 bytes) for text and HDF5 outputs.
    void nameMax() {
        const long name_max = ::pathconf(tmp.path().toLocal8Bit().constData(), _PC_NAME_MAX);
        QVERIFY(name_max >= 255);
        const QString csv = tmp.filePath(QString(int(name_max) - 4, 'a') + ".csv");
        Run r = cli({"allan", in, "--output", csv});
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(read_all(csv), expected);
        const QString h5 = tmp.filePath(QString(int(name_max) - 3, 'b') + ".h5");
        r = cli({"emd", in, "--output", h5});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(QFileInfo(h5).size() > 0);
    }

    // Replacing a file keeps its permission bits.
    void permissionsKept() {
        const QString out = write_file(tmp.filePath("private.csv"), "x\n");
        QVERIFY(::chmod(out.toLocal8Bit().constData(), 0640) == 0);
        const Run r = cli({"allan", in, "--output", out});
        QCOMPARE(r.status, 0);
        struct stat st {};
        QVERIFY(::stat(out.toLocal8Bit().constData(), &st) == 0);
        QCOMPARE(int(st.st_mode & 07777), 0640);
    }
};

QTEST_GUILESS_MAIN(FaultOutputTargets)
#include "tst_fault_output_targets.moc"
