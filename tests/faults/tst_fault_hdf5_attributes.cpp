// Fault injection: attributes of an HDF5 recording that change what its numbers mean. CF
// packing (scale_factor, add_offset) is applied, so that raw counts give the same result as the
// physical values; packing attributes that are not one finite number, and a sample rate attribute
// outside the plausible range the text reader applies to a time column, are refused naming the
// file and the dataset.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <utility>

#include "fault_support.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

using namespace gp::fault;

namespace {

std::vector<double> counts(std::size_t n) {
    const auto x = gp::test::white_noise(n, 77);
    std::vector<double> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = std::round(x[i] * 2000.0);   // int16-like counts
    return c;
}

// /recording/rate with its sample rate, unit and `extra` attributes.
QString write_rate(const QString& path, const std::vector<double>& v, double rate_hz,
                   const std::function<void(gp::Hdf5Builder&)>& extra = {}) {
    gp::write_hdf5_file(path.toStdString(), "recording", [&](gp::Hdf5Builder& b) {
        b.vector("/recording/rate", v);
        b.attribute("/recording/rate", "sample_rate_hz", rate_hz);
        b.attribute("/recording/rate", "units", "deg/s");
        if (extra) extra(b);
    });
    return path;
}

}   // namespace

class FaultHdf5Attributes : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void packingIsApplied() {
        QVERIFY(tmp.isValid());
        QDir(tmp.path()).mkpath("raw");
        QDir(tmp.path()).mkpath("physical");
        const double scale = 0.0005, offset = 0.02;
        const auto raw = counts(20000);
        std::vector<double> physical(raw.size());
        for (std::size_t i = 0; i < raw.size(); ++i) physical[i] = raw[i] * scale + offset;
        const QString packed =
            write_rate(tmp.filePath("raw/imu.h5"), raw, 100, [&](gp::Hdf5Builder& b) {
                b.attribute("/recording/rate", "scale_factor", scale);
                b.attribute("/recording/rate", "add_offset", offset);
            });
        const QString plain = write_rate(tmp.filePath("physical/imu.h5"), physical, 100);
        for (const QStringList& args :
             {QStringList{"allan"}, QStringList{"noise", "--format", "csv"}}) {
            const Run a = cli(QStringList{args.front(), packed} + args.mid(1));
            const Run b = cli(QStringList{args.front(), plain} + args.mid(1));
            QVERIFY2(a.status == 0 && b.status == 0, (a.err + b.err).constData());
            QCOMPARE(a.out, b.out);
        }
    }

    // CF files spell units the UDUNITS way.
    void udunitsSpellings() {
        const auto raw = counts(5000);
        QDir(tmp.path()).mkpath("units");
        for (const auto& [cf, plain] :
             {std::pair{"rad s-1", "rad/s"}, std::pair{"degree s-1", "deg/s"},
              std::pair{"degrees h-1", "deg/h"}}) {
            const auto with = [&](const char* u) {
                return [u](gp::Hdf5Builder& b) { b.attribute("/recording/rate", "units", u); };
            };
            const QString a = write_rate(tmp.filePath("units/cf.h5"), raw, 100, with(cf));
            const QString b = write_rate(tmp.filePath("units/plain.h5"), raw, 100, with(plain));
            const Run ra = cli({"noise", a, "--format", "csv"});
            const Run rb = cli({"noise", b, "--format", "csv"});
            QVERIFY2(ra.status == 0, ra.err.constData());
            QCOMPARE(ra.out, rb.out);
        }
    }

    void badPackingRefused_data() {
        QTest::addColumn<QString>("attribute");
        QTest::newRow("scale_factor text") << "scale_factor";
        QTest::newRow("add_offset text") << "add_offset";
    }

    void badPackingRefused() {
        QFETCH(QString, attribute);
        const QString f = write_rate(
            tmp.filePath("bad_" + attribute + ".h5"), counts(1000), 100, [&](gp::Hdf5Builder& b) {
                b.attribute("/recording/rate", attribute.toStdString(), "0.001");
            });
        const Run r = cli({"allan", f});
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ": dataset /recording/rate") &&
                     r.err.contains(attribute.toUtf8()),
                 r.err.constData());
    }

    void implausibleRateRefused_data() {
        QTest::addColumn<double>("rate");
        QTest::newRow("1e12 Hz") << 1e12;
        QTest::newRow("1e-9 Hz") << 1e-9;
        QTest::newRow("denormal") << 4.9e-324;
    }

    void implausibleRateRefused() {
        QFETCH(double, rate);
        const QString f = write_rate(tmp.filePath("rate.h5"), counts(1000), rate);
        for (const QString cmd : {"allan", "noise"}) {
            const Run r = cli({cmd, f});
            QCOMPARE(r.status, 1);
            QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ": dataset /recording/rate") &&
                         r.err.contains("sample_rate_hz") && !r.out.contains("inf"),
                     r.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(FaultHdf5Attributes)
#include "tst_fault_hdf5_attributes.moc"
