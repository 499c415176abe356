// The results file reopens as the same analysis: every number that went in comes back.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "synthetic.hpp"

using namespace gp;

class TestEmdavResultsFile : public QObject {
    Q_OBJECT
private slots:
    void roundTrip() {
        test::SyntheticGyro g;
        g.N = 1e-4;
        g.K = 1e-6;
        auto x = test::synthesize_rate(g, 8000, 5);
        EmdavSettings s;
        s.keep_imfs = true;
        auto r = run_emdav(x, 100, RateUnit::RadPerSec, s);
        QTemporaryDir dir;
        const std::string path = dir.filePath("run.gyroprint.h5").toStdString();
        write_emdav_results(path, r, {"rec.csv", "unit 7", "gyro_x", "{\"estimator\":\"oadev\"}"});
        auto back = read_emdav_results(path);
        QCOMPARE(QString::fromStdString(back.provenance.label), QString("unit 7"));
        QCOMPARE(QString::fromStdString(back.provenance.settings_json),
                 QString("{\"estimator\":\"oadev\"}"));
        const auto& b = back.result;
        QCOMPARE(b.sample_rate_hz, 100.0);
        QVERIFY(b.unit == RateUnit::RadPerSec);
        QCOMPARE(b.recommended_level, r.recommended_level);
        QCOMPARE(b.levels.size(), r.levels.size());
        QVERIFY(b.ms == r.ms);
        // The CSV exports are a complete fingerprint of the numbers: they must be identical.
        QCOMPARE(QString::fromStdString(av_matrix_csv(b)),
                 QString::fromStdString(av_matrix_csv(r)));
        QCOMPARE(QString::fromStdString(level_coefficients_csv(b)),
                 QString::fromStdString(level_coefficients_csv(r)));
        for (std::size_t l = 0; l < r.levels.size(); ++l) {
            QCOMPARE(b.levels[l].curve.size(), r.levels[l].curve.size());
            for (std::size_t i = 0; i < r.levels[l].curve.size(); ++i) {
                QCOMPARE(b.levels[l].curve[i].dev_lo, r.levels[l].curve[i].dev_lo);
                QCOMPARE(b.levels[l].curve[i].edf, r.levels[l].curve[i].edf);
                QCOMPARE(b.levels[l].curve[i].n, r.levels[l].curve[i].n);
            }
            QCOMPARE(b.levels[l].ridge_tau_s.has_value(), r.levels[l].ridge_tau_s.has_value());
            QCOMPARE(b.levels[l].coefficients.N.sigma.has_value(),
                     r.levels[l].coefficients.N.sigma.has_value());
        }
        QCOMPARE(b.decomposition.imfs.size(), r.decomposition.imfs.size());
        QVERIFY(b.decomposition.imfs == r.decomposition.imfs);
        QVERIFY(b.decomposition.residue == r.decomposition.residue);
        QCOMPARE(b.decomposition.info.size(), r.decomposition.info.size());
        QCOMPARE(b.decomposition.info[0].sifts, r.decomposition.info[0].sifts);
    }

    // Bounds, tau ranges, sources, notes, the curve minimum, warnings and the sensor features
    // (an LSB and a tone here) come back too: a reopened session shows the same table.
    void roundTripKeepsBoundsAndFeatures() {
        test::SyntheticGyro g;
        g.N = 1e-3;
        auto x = test::synthesize_rate(g, 40000, 8);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 1e-3 * std::round((x[i] + 0.02 * std::sin(0.9 * double(i))) / 1e-3);
        EmdavSettings s;
        s.tau_min_s = 0.02;
        auto r = run_emdav(x, 100, RateUnit::RadPerSec, s);
        QVERIFY(r.levels[0].features.lsb.has_value());
        QVERIFY(!r.levels[0].features.tones.empty());
        QVERIFY(r.levels[0].coefficients.B.upper_95.has_value());
        QTemporaryDir dir;
        const std::string path = dir.filePath("run.gyroprint.h5").toStdString();
        ResultsSettings rs;
        rs.analysis = s;
        write_emdav_results(path, r, {"rec.csv", "unit 7", "gyro_x", results_settings_json(rs)});
        const auto back = read_emdav_results(path);
        for (std::size_t l = 0; l < r.levels.size(); ++l)
            QCOMPARE(QString::fromStdString(noise_json(back.result.levels[l].coefficients)),
                     QString::fromStdString(noise_json(r.levels[l].coefficients)));
        const auto& f = back.result.levels[0].features;
        QCOMPARE(*f.lsb, *r.levels[0].features.lsb);
        QCOMPARE(f.tones.size(), r.levels[0].features.tones.size());
        QCOMPARE(f.tones[0].freq_hz, r.levels[0].features.tones[0].freq_hz);
        QVERIFY(f.warnings == r.levels[0].features.warnings);
        QVERIFY(back.settings.has_value());
        QCOMPARE(back.settings->analysis.tau_min_s, 0.02);
        QCOMPARE(back.settings->analysis.tau_max_s, 0.0);
    }

    void rejectsOtherFiles() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("rec.h5").toStdString();
        Recording rec;
        rec.sample_rate_hz = 10;
        rec.channels.push_back({"x", RateUnit::DegPerSec, {1, 2, 3, 4}});
        write_hdf5_recording(path, rec);
        try {
            read_emdav_results(path);
            QFAIL("a recording file was accepted as results");
        } catch (const InputError& e) {
            QVERIFY(QString(e.what()).contains("not a Gyroprint results file"));
        }
    }
};

QTEST_APPLESS_MAIN(TestEmdavResultsFile)
#include "tst_emdav_results_file.moc"
