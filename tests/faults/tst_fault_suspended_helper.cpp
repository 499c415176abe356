// Fault injection: the HDF5 helper process stopped for longer than the hang timeout (Ctrl-Z of
// the whole job, SIGSTOP, a laptop asleep) is not a hung libhdf5: only time in which the helper
// could run counts, and the read completes once it continues.
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

using namespace gp::fault;

class FaultSuspendedHelper : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString file;

    // A wrapper that stops itself (and with `also_parent` the CLI too) for 4 s, then continues
    // as the real helper.
    QString wrapper(const QString& name, bool also_parent) {
        const QString real = QFileInfo(QStringLiteral(GYROPRINT_CLI)).absolutePath() +
                             "/../core/gyroprint-hdf5-reader";
        const QString parent = also_parent ? "kill -CONT $P; " : "";
        const QString stop_parent = also_parent ? "kill -STOP $P; " : "";
        const QString script = "#!/bin/sh\nP=$PPID\n(sleep 4; " + parent + "kill -CONT $$) &\n" +
                               stop_parent + "kill -STOP $$\nexec '" + real + "' \"$@\"\n";
        const QString path = write_file(tmp.filePath(name), script.toUtf8());
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        return path;
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        file = tmp.filePath("rec.h5");
        gp::write_hdf5_file(file.toStdString(), "recording", [&](gp::Hdf5Builder& b) {
            b.vector("/recording/rate", gp::test::white_noise(2000, 6));
            b.attribute("/recording/rate", "sample_rate_hz", 100.0);
        });
    }

    void stoppedIsNotHung_data() {
        QTest::addColumn<bool>("also_parent");
        QTest::newRow("helper stopped") << false;
        QTest::newRow("helper and CLI stopped") << true;
    }

    void stoppedIsNotHung() {
        QFETCH(bool, also_parent);
        Fault f;
        f.env = {
            "GYROPRINT_HDF5_TIMEOUT_S=2",
            "GYROPRINT_HDF5_HELPER=" + wrapper(also_parent ? "both.sh" : "helper.sh", also_parent)};
        const Run expected = cli({"allan", file});
        QVERIFY2(expected.status == 0, expected.err.constData());
        const Run r = cli({"allan", file}, f);
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY2(r.ms >= 3500, qPrintable(QString::number(r.ms)));   // it was stopped
        QCOMPARE(r.out, expected.out);
    }
};

QTEST_GUILESS_MAIN(FaultSuspendedHelper)
#include "tst_fault_suspended_helper.moc"
