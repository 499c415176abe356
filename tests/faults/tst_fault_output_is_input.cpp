// Fault injection: an output that names an input, however it is spelled, is a usage error
// (exit 2) that leaves the recording byte for byte as it was; nothing is read or written.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <unistd.h>

#include "fault_support.hpp"
#include "gyroprint/io/recording_reader.hpp"

using namespace gp::fault;

class FaultOutputIsInput : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QByteArray original;

    QString fresh(const QString& name) {
        const QString p = tmp.filePath(name);
        QFile::remove(p);
        return write_file(p, original);
    }

    void expect_refused(const QStringList& args, const QString& input) {
        const Run r = cli(args);
        QVERIFY2(r.finished && !r.crashed, qPrintable(args.join(' ')));
        QVERIFY2(r.status == 2,
                 qPrintable(args.join(' ') + " -> " + QString::number(r.status) + ": " + r.err));
        QVERIFY2(r.err.startsWith("error: ") && r.err.contains("is the input"), r.err.constData());
        QVERIFY2(read_all(input) == original,
                 qPrintable(input + " was changed by " + args.join(' ')));
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        original = recording_text(4000, 3);
    }

    // allan, noise, psd and emd --output: the same name, another spelling, a hard link and a
    // symbolic link to the recording.
    void fileOutputs() {
        const QString in = fresh("rec.csv");
        QDir(tmp.path()).mkpath("sub");
        QVERIFY(::link(in.toLocal8Bit().constData(),
                       tmp.filePath("hard.csv").toLocal8Bit().constData()) == 0);
        QVERIFY(QFile::link(in, tmp.filePath("soft.csv")));
        for (const QString cmd : {"allan", "noise", "psd", "emd"})
            for (const QString& out : {in, tmp.filePath("sub/../rec.csv"), tmp.filePath("hard.csv"),
                                       tmp.filePath("soft.csv")})
                expect_refused({cmd, in, "--output", out}, in);
    }

    // emd IN.h5 --output IN.h5: the HDF5 recording is not replaced by its decomposition.
    void emdHdf5() {
        gp::Recording rec;
        rec.sample_rate_hz = 100;
        gp::Channel ch;
        ch.name = "gyro_x";
        ch.samples = gp::test::white_noise(2000, 5);
        rec.channels.push_back(ch);
        const QString in = tmp.filePath("rec.h5");
        gp::write_hdf5_recording(in.toStdString(), rec);
        const QByteArray before = read_all(in);
        const Run r = cli({"emd", in, "--output", in});
        QCOMPARE(r.status, 2);
        QVERIFY(read_all(in) == before);
    }

    // emdav: --results naming the recording, and a folder whose set would replace or remove it
    // (imfs.csv is removed by a run without --imfs, so it counts even then).
    void emdavOutputs() {
        const QString in = fresh("rec.csv");
        expect_refused({"emdav", in, "--output", tmp.filePath("out"), "--results", in}, in);
        QDir(tmp.path()).mkpath("set");
        for (const QString name : {"av.csv", "coefficients.csv", "summary.json", "imfs.csv"}) {
            const QString member = fresh("set/" + name);
            expect_refused({"emdav", member, "--output", tmp.filePath("set")}, member);
        }
    }

    // batch DIR --output DIR with a recording called summary.csv.
    void batchSummary() {
        QDir(tmp.path()).mkpath("bench");
        const QString summary = fresh("bench/summary.csv");
        fresh("bench/other.csv");
        expect_refused({"batch", tmp.filePath("bench"), "--output", tmp.filePath("bench")},
                       summary);
        QVERIFY(!QFile::exists(tmp.filePath("bench/other.csv.gyro_x.gyroprint.h5")));
    }
};

QTEST_GUILESS_MAIN(FaultOutputIsInput)
#include "tst_fault_output_is_input.moc"
