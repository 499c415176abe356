// Fault injection: a results file (written by gyroprint-cli emdav --results) edited into a
// layout the reader must refuse rather than show wrong numbers from: an unsupported
// format_version, kept IMFs without their residue, IMF and level counts that disagree, a residue
// of another length, an unknown unit, deviations that are not positive and finite, taus that
// do not increase. Each is an InputError naming the file and the dataset or attribute.
#include <QTemporaryDir>
#include <QtTest>

#include <hdf5.h>

#include <functional>

#include "fault_support.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/emdav_results_file.hpp"

using namespace gp::fault;

namespace {

// Edits of an HDF5 file in place, through the C API.
struct H5Edit {
    hid_t file;
    explicit H5Edit(const QString& path)
        : file(H5Fopen(path.toLocal8Bit().constData(), H5F_ACC_RDWR, H5P_DEFAULT)) {}
    ~H5Edit() {
        if (file >= 0) H5Fclose(file);
    }
    void remove(const char* link) const { H5Ldelete(file, link, H5P_DEFAULT); }
    void vector(const char* name, const std::vector<double>& v) const {
        remove(name);
        const hsize_t n = v.size();
        const hid_t sp = H5Screate_simple(1, &n, nullptr);
        const hid_t d =
            H5Dcreate2(file, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Dclose(d);
        H5Sclose(sp);
    }
    // Reads a whole dataset, lets `change` edit it, writes it back.
    void values(const char* name, const std::function<void(std::vector<double>&)>& change) const {
        const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
        const hid_t sp = H5Dget_space(d);
        std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
        H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        change(v);
        H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(sp);
        H5Dclose(d);
    }
    // Replaces a scalar attribute of `object`, of HDF5 type `type`.
    void attribute(const char* object, const char* name, hid_t type, const void* v) const {
        const hid_t o = H5Oopen(file, object, H5P_DEFAULT);
        H5Adelete(o, name);
        const hid_t sp = H5Screate(H5S_SCALAR);
        const hid_t a = H5Acreate2(o, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, type, v);
        H5Aclose(a);
        H5Sclose(sp);
        H5Oclose(o);
    }
    void number(const char* object, const char* name, double v) const {
        attribute(object, name, H5T_NATIVE_DOUBLE, &v);
    }
    void text(const char* object, const char* name, const char* v) const {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, H5T_VARIABLE);
        attribute(object, name, t, &v);
        H5Tclose(t);
    }
};

using Edit = std::function<void(const H5Edit&)>;

}   // namespace

Q_DECLARE_METATYPE(Edit)

class FaultResultsLayout : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QString valid;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        const QString rec = write_file(tmp.filePath("rec.csv"), recording_text(4000, 9));
        valid = tmp.filePath("valid.gyroprint.h5");
        const Run r = cli({"emdav", rec, "--output", tmp.filePath("set"), "--results", valid});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(gp::read_emdav_results(valid.toStdString()).result.decomposition.imfs.size() > 2);
    }

    void refused_data() {
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("says");
        QTest::newRow("format_version 2")
            << Edit([](const H5Edit& h) { h.number("/gyroprint", "format_version", 2); })
            << "/gyroprint"
            << "format_version 2 is not supported";
        QTest::newRow("format_version 0")
            << Edit([](const H5Edit& h) { h.number("/gyroprint", "format_version", 0); })
            << "/gyroprint"
            << "format_version 0 is not supported";
        QTest::newRow("no residue") << Edit([](const H5Edit& h) { h.remove("/results/residue"); })
                                    << "dataset /results/residue"
                                    << "missing, but the file keeps the IMFs";
        QTest::newRow("short residue") << Edit([](const H5Edit& h) {
            h.vector("/results/residue", {1, 2, 3});
        }) << "dataset /results/residue"
                                       << "holds 3 samples";
        QTest::newRow("imf count") << Edit([](const H5Edit& h) {
            const hid_t d = H5Dopen2(h.file, "/results/imfs", H5P_DEFAULT);
            const hid_t sp = H5Dget_space(d);
            hsize_t dims[2];
            H5Sget_simple_extent_dims(sp, dims, nullptr);
            std::vector<double> v(static_cast<std::size_t>(dims[0] * dims[1]));
            H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            H5Sclose(sp);
            H5Dclose(d);
            h.remove("/results/imfs");
            dims[0] -= 1;   // one IMF fewer than the levels after level 0
            const hid_t sp2 = H5Screate_simple(2, dims, nullptr);
            const hid_t d2 = H5Dcreate2(h.file, "/results/imfs", H5T_IEEE_F64LE, sp2, H5P_DEFAULT,
                                        H5P_DEFAULT, H5P_DEFAULT);
            H5Dwrite(d2, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            H5Dclose(d2);
            H5Sclose(sp2);
        }) << "dataset /results/imfs"
                                   << "levels";
        QTest::newRow("unknown units")
            << Edit([](const H5Edit& h) { h.text("/results", "units", "furlong/fortnight"); })
            << "/results"
            << "furlong/fortnight";
        QTest::newRow("negative deviation") << Edit([](const H5Edit& h) {
            h.values("/results/adev", [](auto& v) { v[1] = -0.5; });
        }) << "dataset /results/adev"
                                            << "expected positive finite deviations";
        QTest::newRow("zero deviation")
            << Edit([](const H5Edit& h) { h.values("/results/adev", [](auto& v) { v[0] = 0; }); })
            << "dataset /results/adev"
            << "found 0";
        QTest::newRow("infinite deviation") << Edit([](const H5Edit& h) {
            h.values("/results/adev", [](auto& v) { v[2] = HUGE_VAL; });
        }) << "dataset /results/adev"
                                            << "found inf";
        QTest::newRow("decreasing tau") << Edit([](const H5Edit& h) {
            h.values("/results/taus", [](auto& v) { std::swap(v[1], v[2]); });
        }) << "dataset /results/taus"
                                        << "expected increasing taus";
    }

    void refused() {
        QFETCH(Edit, edit);
        QFETCH(QString, where);
        QFETCH(QString, says);
        const QString f = tmp.filePath(QString(QTest::currentDataTag()).replace(' ', '_') + ".h5");
        QFile::remove(f);
        QVERIFY(QFile::copy(valid, f));
        {
            H5Edit h(f);
            QVERIFY(h.file >= 0);
            edit(h);
        }
        try {
            gp::read_emdav_results(f.toStdString());
            QFAIL("read without an error");
        } catch (const gp::InputError& e) {
            QCOMPARE(QString::fromStdString(e.where()), f + ": " + where);
            QVERIFY2(QString::fromStdString(e.detail()).contains(says), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(FaultResultsLayout)
#include "tst_fault_results_layout.moc"
