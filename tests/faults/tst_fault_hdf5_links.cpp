// Fault injection: HDF5 objects that are not what the reader was pointed at. A dangling soft
// link, an external link (never followed: a file must not make the reader open another one), a
// named datatype and a group each get a message saying what the object is, not "file truncated
// or corrupt?".
#include <QTemporaryDir>
#include <QtTest>

#include <hdf5.h>

#include "fault_support.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

using namespace gp::fault;

class FaultHdf5Links : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString file;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        file = tmp.filePath("links.h5");
        const auto x = gp::test::white_noise(1000, 3);
        gp::write_hdf5_file(file.toStdString(), "recording", [&](gp::Hdf5Builder& b) {
            b.vector("/recording/rate", x);
            b.attribute("/recording/rate", "sample_rate_hz", 100.0);
            b.group("/grp");
        });
        const hid_t f = H5Fopen(file.toLocal8Bit().constData(), H5F_ACC_RDWR, H5P_DEFAULT);
        QVERIFY(f >= 0);
        QVERIFY(H5Lcreate_soft("/nowhere/rate", f, "/dangling", H5P_DEFAULT, H5P_DEFAULT) >= 0);
        QVERIFY(H5Lcreate_soft("/recording/rate", f, "/alias", H5P_DEFAULT, H5P_DEFAULT) >= 0);
        QVERIFY(H5Lcreate_external("other.h5", "/recording/rate", f, "/outside", H5P_DEFAULT,
                                   H5P_DEFAULT) >= 0);
        const hid_t t = H5Tcopy(H5T_NATIVE_DOUBLE);
        QVERIFY(H5Tcommit2(f, "/a_type", t, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) >= 0);
        H5Tclose(t);
        H5Fclose(f);
        // The external link's target exists: it must still not be followed.
        QVERIFY(QFile::copy(file, tmp.filePath("other.h5")));
    }

    void refused_data() {
        QTest::addColumn<QString>("dataset");
        QTest::addColumn<QString>("says");
        QTest::newRow("dangling soft link")
            << "/dangling"
            << "is a soft link to /nowhere/rate, which does not exist";
        QTest::newRow("external link")
            << "/outside"
            << "is an external link to other.h5:/recording/rate, which is not followed";
        QTest::newRow("named datatype") << "/a_type"
                                        << "is a named datatype";
        QTest::newRow("group") << "/grp"
                               << "is a group";
    }

    void refused() {
        QFETCH(QString, dataset);
        QFETCH(QString, says);
        const Run r = cli({"allan", file, "--dataset", dataset, "--rate", "100"});
        QCOMPARE(r.status, 1);
        QVERIFY2(
            r.err.startsWith("error: " + file.toUtf8() + ": dataset " + dataset.toUtf8() + ": ") &&
                r.err.contains(says.toUtf8()) && !r.err.contains("corrupt"),
            r.err.constData());
    }

    void softLinkToADatasetReads() {
        const Run a = cli({"allan", file, "--dataset", "/alias"});
        const Run b = cli({"allan", file});
        QVERIFY2(a.status == 0, a.err.constData());
        QCOMPARE(a.out, b.out);
    }
};

QTEST_GUILESS_MAIN(FaultHdf5Links)
#include "tst_fault_hdf5_links.moc"
