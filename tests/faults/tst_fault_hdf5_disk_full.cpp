// Fault injection: an HDF5 output that cannot be written (a full disk; here a file size
// limit, which fails writes as a full disk does) is an error naming the file, exit 1, no file
// and no temporary file left, and the process ends normally: libhdf5 is left with no file
// half-closed to crash on at exit.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultHdf5DiskFull : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString in;

    void expect_clean_failure(const QStringList& args, const QString& dir, int status) {
        Fault full;
        full.file_size_limit = 100'000;
#ifdef GYROPRINT_SANITIZE
        // Leak checks off in the child: libhdf5 keeps the buffers of a file whose close failed,
        // and freeing them is exactly the exit-time cleanup that crashes (H5dont_atexit). The
        // test is about a clean exit; the successful-write paths keep their leak checks.
        const QString asan = qEnvironmentVariable("ASAN_OPTIONS");
        full.env << QStringLiteral("ASAN_OPTIONS=") + asan + (asan.isEmpty() ? "" : ":") +
                        QStringLiteral("detect_leaks=0");
#endif
        const Run r = cli(args, full);
        QVERIFY2(r.finished && !r.crashed, qPrintable(args.join(' ') + " crashed: " + r.err));
        QVERIFY2(r.status == status,
                 qPrintable(args.join(' ') + ": " + QString::number(r.status) + " " + r.err));
        QVERIFY2(r.err.contains("too large") || r.err.contains("disk is full"), r.err.constData());
        QVERIFY2(temporary_files(dir).isEmpty(), qPrintable(temporary_files(dir).join(", ")));
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        in = write_file(tmp.filePath("rec.csv"), recording_text(20000, 31));
    }

    void emd() {
        const QString dir = tmp.filePath("emd");
        QDir().mkpath(dir);
        expect_clean_failure({"emd", in, "--output", dir + "/d.h5"}, dir, 1);
        QVERIFY(!QFile::exists(dir + "/d.h5"));
    }

    void emdavResults() {
        const QString dir = tmp.filePath("emdav");
        expect_clean_failure({"emdav", in, "--output", dir, "--results", dir + "/r.gyroprint.h5"},
                             dir, 1);
        QVERIFY(!QFile::exists(dir + "/r.gyroprint.h5"));
    }

    // batch reports the file in its row and still writes summary.csv (which fits).
    void batch() {
        const QString bench = tmp.filePath("bench"), out = tmp.filePath("bench-out");
        QDir().mkpath(bench);
        QFile::copy(in, bench + "/rec.csv");
        expect_clean_failure({"batch", bench, "--output", out}, out, 1);
        QVERIFY(read_all(out + "/summary.csv").contains(",error,"));
    }
};

QTEST_GUILESS_MAIN(FaultHdf5DiskFull)
#include "tst_fault_hdf5_disk_full.moc"
