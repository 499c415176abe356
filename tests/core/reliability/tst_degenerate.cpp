// Reliability, core level: degenerate numerics give defined results and NaN never
// reaches an output. Constant signals, signals too short for EMD or for any tau, zero-variance
// Allan curves, explicit taus beyond the data, and every CSV/JSON writer scanned for nan/inf.
// Also: every file of the bad-input corpus goes through read_recording without anything but
// an InputError (the CLI-level checks of the same corpus are in tests/cli/tst_bad_input_cli.cpp).
#include <QDir>
#include <QtTest>

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "synthetic.hpp"

namespace {

bool has_nonfinite_text(const std::string& s) {
    std::string l;
    l.reserve(s.size());
    for (char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return l.find("nan") != std::string::npos || l.find("inf") != std::string::npos;
}

void expect_finite(const std::vector<double>& v, const char* what) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            QFAIL(qPrintable(QStringLiteral("%1[%2] is not finite").arg(what).arg(i)));
}

void expect_finite_coefficients(const gp::NoiseCoefficients& c) {
    for (const gp::Coefficient* k : {&c.Q, &c.N, &c.B, &c.K, &c.R}) {
        if (k->value)
            QVERIFY2(std::isfinite(*k->value), "a coefficient value is NaN/inf instead of null");
        if (k->sigma) QVERIFY2(std::isfinite(*k->sigma), "a coefficient sigma is NaN/inf");
        QVERIFY(std::isfinite(k->tau_s));
    }
}

void expect_finite_curve(const std::vector<gp::DeviationPoint>& curve) {
    for (const auto& p : curve) {
        QVERIFY(std::isfinite(p.tau));
        QVERIFY(std::isfinite(p.dev));
        QVERIFY(std::isfinite(p.dev_lo));
        QVERIFY(std::isfinite(p.dev_hi));
        QVERIFY(std::isfinite(p.edf));
        QVERIFY(p.n > 0);
    }
}

void expect_clean_emdav(const gp::EmdavResult& r) {
    for (const auto& l : r.levels) {
        QVERIFY(std::isfinite(l.mean_freq_hz));
        QVERIFY(std::isfinite(l.variance));
        expect_finite_curve(l.curve);
        expect_finite_coefficients(l.coefficients);
        if (l.ridge_tau_s) QVERIFY(std::isfinite(*l.ridge_tau_s));
    }
    const std::string av = gp::av_matrix_csv(r);
    const std::string co = gp::level_coefficients_csv(r);
    const std::string js = gp::emdav_summary_json(r, "test", "test");
    QVERIFY2(!has_nonfinite_text(av), av.c_str());
    QVERIFY2(!has_nonfinite_text(co), co.c_str());
    QVERIFY2(!has_nonfinite_text(js), js.c_str());
}

std::vector<double> sum_of(const gp::Decomposition& d, std::size_t n) {
    std::vector<double> s(d.residue);
    s.resize(n, 0.0);
    for (const auto& imf : d.imfs)
        for (std::size_t i = 0; i < n && i < imf.size(); ++i) s[i] += imf[i];
    return s;
}

}   // namespace

class TestDegenerate : public QObject {
    Q_OBJECT

private slots:
    // ---- EMD --------------------------------------------------------------------------
    void constantSignalHasNoImfs_data() {
        QTest::addColumn<double>("value");
        QTest::addColumn<int>("n");
        QTest::newRow("zero 1000") << 0.0 << 1000;
        QTest::newRow("3.5 1000") << 3.5 << 1000;
        QTest::newRow("-1e-9 64") << -1e-9 << 64;
        QTest::newRow("1e300 100") << 1e300 << 100;
    }
    void constantSignalHasNoImfs() {
        QFETCH(double, value);
        QFETCH(int, n);
        const std::vector<double> x(static_cast<std::size_t>(n), value);
        for (auto rule : {gp::StopRule::SdWithImfCondition, gp::StopRule::Sd, gp::StopRule::SNumber,
                          gp::StopRule::FixedSifts, gp::StopRule::Rilling}) {
            gp::EmdSettings s;
            s.rule = rule;
            auto d = gp::emd(x, s);
            QCOMPARE(d.imf_count(), std::size_t(0));
            QCOMPARE(d.imfs.size(), std::size_t(0));
            QCOMPARE(d.residue, x);
            QVERIFY(!d.hit_imf_cap);
        }
    }

    void shortSignalsDecompose_data() {
        QTest::addColumn<int>("n");
        for (int n : {0, 1, 2, 3, 4, 5, 6, 7, 8, 12})
            QTest::newRow(qPrintable(QString::number(n))) << n;
    }
    void shortSignalsDecompose() {
        QFETCH(int, n);
        const auto x = gp::test::white_noise(static_cast<std::size_t>(n), 7);
        for (auto rule :
             {gp::StopRule::SdWithImfCondition, gp::StopRule::FixedSifts, gp::StopRule::Rilling}) {
            gp::EmdSettings s;
            s.rule = rule;
            for (auto spline : {gp::SplineKind::Natural, gp::SplineKind::NotAKnot}) {
                s.spline = spline;
                gp::Decomposition d;
                try {
                    d = gp::emd(x, s);
                } catch (const gp::InputError&) {
                    continue;   // a clear rejection is acceptable for n < 2
                } catch (const gp::SettingsError&) { continue; }
                QCOMPARE(d.residue.size(), x.size());
                for (const auto& imf : d.imfs) {
                    QCOMPARE(imf.size(), x.size());
                    expect_finite(imf, "imf");
                }
                expect_finite(d.residue, "residue");
                const auto s2 = sum_of(d, x.size());
                for (std::size_t i = 0; i < x.size(); ++i)
                    QVERIFY(std::fabs(s2[i] - x[i]) <= 1e-12 * (1 + std::fabs(x[i])));
            }
        }
    }

    void ensembleOnConstantAndShort() {
        gp::EmdSettings s;
        gp::EnsembleSettings e;
        e.trials = 4;
        for (std::size_t n : {std::size_t(2), std::size_t(5), std::size_t(200)}) {
            const std::vector<double> x(n, 2.0);
            for (int method = 0; method < 2; ++method) {
                gp::Decomposition d;
                try {
                    d = method == 0 ? gp::eemd(x, s, e) : gp::ceemdan(x, s, e);
                } catch (const gp::InputError&) { continue; } catch (const gp::SettingsError&) {
                    continue;
                }
                expect_finite(d.residue, "residue");
                for (const auto& imf : d.imfs) expect_finite(imf, "imf");
                const auto s2 = sum_of(d, n);
                for (std::size_t i = 0; i < n; ++i) QVERIFY(std::fabs(s2[i] - x[i]) <= 1e-9);
            }
        }
    }

    // ---- Allan family -----------------------------------------------------------------
    void tausBeyondTheDataAreDropped() {
        const auto x = gp::test::white_noise(100, 3);
        gp::DeviationOptions o;
        for (auto est :
             {gp::Estimator::Adev, gp::Estimator::Oadev, gp::Estimator::Mdev, gp::Estimator::Tdev,
              gp::Estimator::Hdev, gp::Estimator::Ohdev, gp::Estimator::Totdev}) {
            o.estimator = est;
            o.confidence = true;
            auto curve =
                gp::compute_deviation(x, {0, 1, 2, 49, 50, 51, 99, 100, 101, 1000, 1000000}, o);
            QVERIFY(!curve.empty());
            const std::size_t mmax = gp::max_averaging_factor(est, x.size() + 1);
            for (const auto& p : curve) {
                QVERIFY(p.m >= 1 && p.m <= mmax);
                QVERIFY(p.n >= 1);
            }
            expect_finite_curve(curve);
        }
    }

    void tooShortForAnyTau() {
        gp::DeviationOptions o;
        for (std::size_t n : {std::size_t(0), std::size_t(1)}) {
            const std::vector<double> x(n, 1.0);
            for (auto est : {gp::Estimator::Oadev, gp::Estimator::Hdev, gp::Estimator::Totdev}) {
                o.estimator = est;
                const auto ms = gp::make_tau_grid({}, gp::max_averaging_factor(est, n + 1));
                auto curve = gp::compute_deviation(x, ms, o);
                expect_finite_curve(curve);
            }
        }
        QCOMPARE(gp::max_averaging_factor(gp::Estimator::Oadev, 0), std::size_t(0));
        QCOMPARE(gp::max_averaging_factor(gp::Estimator::Oadev, 2), std::size_t(0));
        QVERIFY(gp::make_tau_grid({}, 0).empty());
    }

    void constantSignalHasFiniteZeroDeviationAndCi() {
        const std::vector<double> x(512, 0.125);
        gp::DeviationOptions o;
        o.confidence = true;
        o.tau0 = 0.01;
        for (auto est :
             {gp::Estimator::Adev, gp::Estimator::Oadev, gp::Estimator::Mdev, gp::Estimator::Tdev,
              gp::Estimator::Hdev, gp::Estimator::Ohdev, gp::Estimator::Totdev}) {
            o.estimator = est;
            o.kind = gp::DataKind::Rate;
            auto curve = gp::compute_deviation(
                x, gp::make_tau_grid({}, gp::max_averaging_factor(est, 513)), o);
            QVERIFY(!curve.empty());
            expect_finite_curve(curve);
            const std::string csv = gp::deviation_csv(curve, true);
            QVERIFY2(!has_nonfinite_text(csv), csv.c_str());
        }
    }

    // ---- noise coefficients -----------------------------------------------------------
    void noiseOfDegenerateCurvesIsNullNotNan() {
        std::vector<std::vector<gp::DeviationPoint>> curves(5);
        // 0: empty; 1: one point; 2: all zero; 3: two points; 4: a zero in the middle
        curves[1].push_back({1.0, 1, 10, 1e-3});
        for (std::size_t m = 1; m <= 64; m *= 2)
            curves[2].push_back({0.01 * double(m), m, 100, 0.0});
        curves[3].push_back({0.01, 1, 10, 1e-3});
        curves[3].push_back({0.02, 2, 8, 7e-4});
        for (std::size_t m = 1; m <= 64; m *= 2)
            curves[4].push_back(
                {0.01 * double(m), m, 100, m == 8 ? 0.0 : 1e-3 / std::sqrt(double(m))});
        for (auto& c : curves)
            for (auto method : {gp::NoiseMethod::Slope, gp::NoiseMethod::Fit}) {
                gp::NoiseCoefficients k;
                try {
                    k = gp::estimate_noise(c, method);
                } catch (const gp::InputError&) { continue; } catch (const gp::SettingsError&) {
                    continue;
                }
                expect_finite_coefficients(k);
                const std::string js = gp::noise_json(k);
                QVERIFY2(!has_nonfinite_text(js), js.c_str());
            }
    }

    // the Allan deviation of a constant signal is the rounding error of the phase sums
    // (~eps |y| N / m), not noise. It stays under rounding_floor() for every rate-deviation
    // estimator (measured here: the largest dev / floor is printed; 0.13 at most, totdev at 1e6 samples), and the coefficients of a constant
    // are all "not observable", never 1e-14 "quantization".
    void constantSignalHasNoNoiseCoefficients_data() {
        QTest::addColumn<double>("value");
        QTest::addColumn<int>("n");
        QTest::newRow("0.01 256") << 0.01 << 256;
        QTest::newRow("3.5 4096") << 3.5 << 4096;
        QTest::newRow("-1e-9 1000") << -1e-9 << 1000;
        QTest::newRow("1e6 100000") << 1e6 << 100000;
        QTest::newRow("0.3 1000000") << 0.3 << 1000000;
    }
    void constantSignalHasNoNoiseCoefficients() {
        QFETCH(double, value);
        QFETCH(int, n);
        const std::vector<double> x(static_cast<std::size_t>(n), value);
        const gp::NoiseOptions floor = gp::noise_options_for_series(x, gp::RateUnit::RadPerSec);
        QCOMPARE(floor.samples, std::size_t(n));
        QCOMPARE(floor.rate_abs_max, std::abs(value));
        double worst = 0;
        QString worst_at;
        // Every estimator of a rate deviation (tdev = tau mdev / sqrt 3 is a time deviation,
        // not on this scale).
        for (auto est : {gp::Estimator::Adev, gp::Estimator::Oadev, gp::Estimator::Mdev,
                         gp::Estimator::Hdev, gp::Estimator::Ohdev, gp::Estimator::Totdev}) {
            gp::DeviationOptions o;
            o.estimator = est;
            o.tau0 = 0.01;
            const auto curve = gp::compute_deviation(
                x, gp::make_tau_grid({}, gp::max_averaging_factor(est, x.size() + 1)), o);
            for (const auto& p : curve) {
                QVERIFY2(p.dev <= gp::rounding_floor(floor, p.m),
                         qPrintable(QStringLiteral("%1 m=%2 dev=%3 floor=%4")
                                        .arg(QString::fromUtf8(gp::estimator_name(est).data()))
                                        .arg(p.m)
                                        .arg(p.dev)
                                        .arg(gp::rounding_floor(floor, p.m))));
                if (p.dev / gp::rounding_floor(floor, p.m) > worst) {
                    worst = p.dev / gp::rounding_floor(floor, p.m);
                    worst_at = QString::fromUtf8(gp::estimator_name(est).data()) +
                               " m=" + QString::number(p.m);
                }
            }
        }
        qInfo("largest constant-signal deviation: %.3g of the rounding floor (%s)", worst,
              qPrintable(worst_at));
        for (auto method : {gp::NoiseMethod::Slope, gp::NoiseMethod::Fit}) {
            const auto r = gp::analyse_series_noise(x, 100.0, gp::RateUnit::DegPerSec, method);
            QVERIFY(!r.coefficients.Q.value && !r.coefficients.N.value && !r.coefficients.B.value &&
                    !r.coefficients.K.value && !r.coefficients.R.value);
            const std::string js = gp::noise_json(r.coefficients);
            QVERIFY2(js.find("null") != std::string::npos && !has_nonfinite_text(js), js.c_str());
        }
    }

    // The same through the EMDAV pipeline: level 0 of a constant gets the same floor as the noise
    // command (it reported Q ~ 3e-14 before), with the signal's own unit.
    void constantSignalEmdavHasNoCoefficients() {
        for (auto unit : {gp::RateUnit::DegPerSec, gp::RateUnit::RadPerSec}) {
            const std::vector<double> x(20000, 0.37);
            gp::EmdavSettings s;
            for (auto method : {gp::NoiseMethod::Slope, gp::NoiseMethod::Fit}) {
                s.noise_method = method;
                const auto r = gp::run_emdav(x, 100.0, unit, s);
                QVERIFY(!r.levels.empty());
                const auto& k = r.levels[0].coefficients;
                QVERIFY2(!k.Q.value && !k.N.value && !k.B.value && !k.K.value && !k.R.value,
                         gp::noise_json(k).c_str());
            }
        }
    }

    // The floor never touches real noise: a 1 deg/s bias with 1e-6 deg/s white noise gives the
    // same coefficients with and without it, and N is observable.
    void roundingFloorKeepsRealNoise() {
        auto x = gp::test::white_noise(100000, 3);
        for (double& v : x) v = 1.0 + 1e-6 * v;
        const auto r =
            gp::analyse_series_noise(x, 100.0, gp::RateUnit::DegPerSec, gp::NoiseMethod::Fit);
        std::vector<gp::DeviationPoint> si = r.curve;
        for (auto& p : si) {
            p.dev *= gp::to_rad_per_s(gp::RateUnit::DegPerSec);
            p.dev_lo *= gp::to_rad_per_s(gp::RateUnit::DegPerSec);
            p.dev_hi *= gp::to_rad_per_s(gp::RateUnit::DegPerSec);
        }
        const auto plain = gp::estimate_noise(si, gp::NoiseMethod::Fit);
        QVERIFY(r.coefficients.N.value.has_value());
        QCOMPARE(*r.coefficients.N.value, *plain.N.value);
        QCOMPARE(r.coefficients.Q.value.has_value(), plain.Q.value.has_value());
        QCOMPARE(r.coefficients.B.value.has_value(), plain.B.value.has_value());
    }

    // ---- EMDAV ------------------------------------------------------------------------
    void emdavOnConstantSignal() {
        const std::vector<double> x(1000, 0.3);
        gp::EmdavSettings s;
        auto r = gp::run_emdav(x, 100.0, gp::RateUnit::DegPerSec, s);
        QCOMPARE(r.decomposition.imf_count(), std::size_t(0));
        QCOMPARE(r.levels.size(), std::size_t(1));
        expect_clean_emdav(r);
    }

    void emdavOnShortSignals_data() {
        QTest::addColumn<int>("n");
        for (int n : {2, 3, 4, 5, 8, 16, 33}) QTest::newRow(qPrintable(QString::number(n))) << n;
    }
    void emdavOnShortSignals() {
        QFETCH(int, n);
        const auto x = gp::test::white_noise(static_cast<std::size_t>(n), 11);
        for (auto est : {gp::Estimator::Oadev, gp::Estimator::Hdev, gp::Estimator::Totdev}) {
            gp::EmdavSettings s;
            s.estimator = est;
            s.keep_imfs = (n % 2) == 0;
            gp::EmdavResult r;
            try {
                r = gp::run_emdav(x, 50.0, gp::RateUnit::RadPerSec, s);
            } catch (const gp::InputError&) { continue; } catch (const gp::SettingsError&) {
                continue;
            }
            expect_clean_emdav(r);
        }
    }

    void emdavExplicitTausBeyondData() {
        const auto x = gp::test::white_noise(300, 5);
        gp::EmdavSettings s;
        s.taus = gp::parse_tau_grid("1,2,3,1000,100000");
        gp::EmdavResult r;
        try {
            r = gp::run_emdav(x, 10.0, gp::RateUnit::DegPerSec, s);
        } catch (const gp::SettingsError&) {
            return;   // rejected with a message: acceptable
        } catch (const gp::InputError&) { return; }
        for (std::size_t m : r.ms) QVERIFY(m <= 150);
        expect_clean_emdav(r);
    }

    // ---- the corpus through the core reader -------------------------------------------
    void corpusReadsOrRejectsCleanly() {
        QDir dir(QStringLiteral(GYROPRINT_TEST_DATA "/bad"));
        const auto files = dir.entryList(QDir::Files, QDir::Name);
        QVERIFY(files.size() > 40);
        int ok = 0, rejected = 0;
        for (const auto& f : files) {
            if (f.endsWith(".py") || f.endsWith(".c") || f.endsWith(".md") ||
                f == QLatin1String("expectations.tsv"))
                continue;
            const std::string path = dir.filePath(f).toStdString();
            try {
                gp::Recording rec = gp::read_recording(path);
                for (const auto& c : rec.channels) expect_finite(c.samples, "sample");
                QVERIFY(rec.sample_rate_hz > 0 && std::isfinite(rec.sample_rate_hz));
                ++ok;
            } catch (const gp::InputError& e) {
                // The message names the file.
                QVERIFY2(std::string(e.what()).find(path) != std::string::npos, e.what());
                ++rejected;
            }
        }
        qInfo("corpus: %d files read, %d rejected with InputError", ok, rejected);
    }
};

QTEST_APPLESS_MAIN(TestDegenerate)
#include "tst_degenerate.moc"
