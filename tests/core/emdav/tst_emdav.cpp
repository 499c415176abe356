// The EMDAV pipeline: level 0 is the plain Allan analysis, levels 1..K are the IMFs, the
// streaming mode (IMFs not kept) gives the same numbers, and the ridge/recommendation rules.
#include <QtTest>

#include <cmath>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/emdav/ridge.hpp"
#include "synthetic.hpp"

using namespace gp;

class TestEmdav : public QObject {
    Q_OBJECT

    std::vector<double> gyro() {
        test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = 2e-4;
        g.K = 2e-6;
        g.bias = 1e-3;
        return test::synthesize_rate(g, 30000, 3);
    }

private slots:
    void levelZeroIsThePlainAllanCurve() {
        auto x = gyro();
        EmdavSettings s;
        auto r = run_emdav(x, 100, RateUnit::RadPerSec, s);
        DeviationOptions o;
        o.tau0 = 0.01;
        auto plain = compute_deviation(x, r.ms, o);
        QCOMPARE(r.levels.front().level, 0);
        QCOMPARE(r.levels.front().curve.size(), plain.size());
        for (std::size_t i = 0; i < plain.size(); ++i) {
            QCOMPARE(r.levels[0].curve[i].dev, plain[i].dev);
            QCOMPARE(r.avar(0, i), plain[i].dev * plain[i].dev);
            QCOMPARE(r.taus[i], double(r.ms[i]) * 0.01);
        }
    }

    void levelsAreTheImfs() {
        auto x = gyro();
        EmdavSettings s;
        s.keep_imfs = true;
        auto r = run_emdav(x, 100, RateUnit::RadPerSec, s);
        const auto& d = r.decomposition;
        QVERIFY(d.imf_count() >= 8);
        QCOMPARE(r.levels.size(), d.imf_count() + 1);
        QCOMPARE(d.imfs.size(), d.imf_count());
        DeviationOptions o;
        o.tau0 = 0.01;
        for (std::size_t k = 0; k < d.imfs.size(); ++k) {
            auto c = compute_deviation(d.imfs[k], r.ms, o);
            QCOMPARE(r.levels[k + 1].level, int(k + 1));
            for (std::size_t i = 0; i < c.size(); ++i)
                QCOMPARE(r.levels[k + 1].curve[i].dev, c[i].dev);
        }
        // Mean frequency falls with level, roughly halving (dyadic filter bank).
        for (std::size_t k = 2; k < r.levels.size() - 1; ++k) {
            double ratio = r.levels[k - 1].mean_freq_hz / r.levels[k].mean_freq_hz;
            QVERIFY2(ratio > 1.3 && ratio < 3.2,
                     qPrintable(QString("level %1 ratio %2").arg(k).arg(ratio)));
        }
        // The denoised signal from level 1 is the input itself.
        auto all = denoised_signal(r, 1);
        for (std::size_t i = 0; i < x.size(); ++i) QVERIFY(std::abs(all[i] - x[i]) <= 1e-12 * 1e-2);
        QVERIFY(r.recommended_level >= 1 && r.recommended_level <= int(d.imf_count()));
        QVERIFY(!r.recommendation_criterion.empty());
    }

    void streamingGivesIdenticalNumbers() {
        auto x = gyro();
        EmdavSettings kept;
        kept.keep_imfs = true;
        EmdavSettings streamed;
        streamed.keep_imfs = false;
        auto a = run_emdav(x, 100, RateUnit::RadPerSec, kept);
        auto b = run_emdav(x, 100, RateUnit::RadPerSec, streamed);
        QVERIFY(b.decomposition.imfs.empty());
        QCOMPARE(a.levels.size(), b.levels.size());
        for (std::size_t l = 0; l < a.levels.size(); ++l)
            for (std::size_t i = 0; i < a.ms.size(); ++i) {
                const double va = a.avar(l, i), vb = b.avar(l, i);
                QVERIFY((std::isnan(va) && std::isnan(vb)) || va == vb);
            }
    }

    void scaleInvariance() {
        // AV scales with a^2 at every level: thresholds are relative (gyro rates in rad/s are ~1e-4).
        auto x = gyro();
        std::vector<double> y(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] * 1e-4;
        EmdavSettings s;
        auto a = run_emdav(x, 100, RateUnit::RadPerSec, s);
        auto b = run_emdav(y, 100, RateUnit::RadPerSec, s);
        QCOMPARE(a.levels.size(), b.levels.size());
        for (std::size_t l = 0; l < a.levels.size(); ++l)
            for (std::size_t i = 0; i < a.ms.size(); ++i) {
                const double va = a.avar(l, i), vb = b.avar(l, i);
                if (std::isnan(va)) continue;
                QVERIFY(std::abs(vb / (va * 1e-8) - 1) < 1e-6);
            }
    }

    void cancellationThrows() {
        auto x = gyro();
        CancelToken token;
        token.cancel();
        Progress p;
        p.cancel = &token;
        QVERIFY_THROWS_EXCEPTION(gp::Cancelled,
                                 run_emdav(x, 100, RateUnit::RadPerSec, EmdavSettings{}, &p));
    }

    void progressReachesDone() {
        auto x = gyro();
        double last = -1;
        std::string stage;
        Progress p;
        p.report = [&](std::string_view s, double f) {
            stage = s;
            last = f;
        };
        run_emdav(x, 100, RateUnit::RadPerSec, EmdavSettings{}, &p);
        QCOMPARE(QString::fromStdString(stage), QString("Done"));
        QCOMPARE(last, 1.0);
    }

    void ridgeFindsTheVertexOfAParabola() {
        // log dev = -(log tau - log 5)^2: the zero-slope point is tau = 5 exactly.
        std::vector<DeviationPoint> c;
        for (double t : {1.0, 2.0, 4.0, 8.0, 16.0}) {
            DeviationPoint p;
            p.tau = t;
            p.dev = std::exp(-std::pow(std::log(t) - std::log(5.0), 2));
            c.push_back(p);
        }
        auto tau = find_ridge_tau(c, RidgeKind::Maximum);
        QVERIFY(tau.has_value());
        QVERIFY(std::abs(*tau - 5.0) < 1e-9);
        QVERIFY(!find_ridge_tau(c, RidgeKind::Minimum).has_value());   // minimum at an end
    }

    void rejectsBadInput() {
        std::vector<double> few(5, 1.0);
        QVERIFY_THROWS_EXCEPTION(gp::SettingsError,
                                 run_emdav(few, 100, RateUnit::DegPerSec, EmdavSettings{}));
        auto x = gyro();
        x[100] = std::nan("");
        QVERIFY_THROWS_EXCEPTION(gp::SettingsError,
                                 run_emdav(x, 100, RateUnit::DegPerSec, EmdavSettings{}));
    }
};

QTEST_APPLESS_MAIN(TestEmdav)
#include "tst_emdav.moc"
