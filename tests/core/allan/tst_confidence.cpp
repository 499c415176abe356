// Chi-square quantiles, Greenhall EDF, lag-1 noise identification, confidence bounds.
#include <QtTest>

#include <cmath>
#include <vector>

#include "gyroprint/allan/confidence.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

// Power-law noise by Kasdin-style fractional integration: (1-B)^(-a) w, h_k = h_{k-1} (k-1+a)/k.
std::vector<double> frac_integrate(const std::vector<double>& w, double a) {
    const std::size_t n = w.size();
    std::vector<double> h(n);
    h[0] = 1;
    for (std::size_t k = 1; k < n; ++k)
        h[k] = h[k - 1] * (static_cast<double>(k) - 1 + a) / static_cast<double>(k);
    std::vector<double> out(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double s = 0;
        for (std::size_t k = 0; k <= i; ++k) s += h[k] * w[i - k];
        out[i] = s;
    }
    return out;
}
std::vector<double> cumsum(const std::vector<double>& v) {
    std::vector<double> out(v.size() + 1, 0.0);
    for (std::size_t i = 0; i < v.size(); ++i) out[i + 1] = out[i] + v[i];
    return out;
}

}   // namespace

class TstConfidence : public QObject {
    Q_OBJECT
private slots:
    void chi2_table_data() {
        QTest::addColumn<double>("p");
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("tol");   // absolute, from the table's digits
        QTest::newRow("0.975,10") << 0.975 << 10.0 << 20.483 << 5e-4;
        QTest::newRow("0.025,10") << 0.025 << 10.0 << 3.247 << 5e-4;
        QTest::newRow("0.5,1") << 0.5 << 1.0 << 0.4549 << 5e-5;
        QTest::newRow("0.95,1") << 0.95 << 1.0 << 3.841 << 5e-4;
        QTest::newRow("0.99,5") << 0.99 << 5.0 << 15.086 << 5e-4;
        QTest::newRow("0.01,5") << 0.01 << 5.0 << 0.554 << 5e-4;
        QTest::newRow("0.95,30") << 0.95 << 30.0 << 43.773 << 5e-4;
        QTest::newRow("0.05,100") << 0.05 << 100.0 << 77.929 << 5e-4;
        QTest::newRow("0.995,1000") << 0.995 << 1000.0 << 1118.948 << 5e-3;
        // exact: k = 2 -> x = -2 ln(1-p); k = 1 at the 1-sigma probability -> x = 1
        QTest::newRow("k2,0.05") << 0.05 << 2.0 << -2 * std::log(0.95) << 1e-12;
        QTest::newRow("k2,0.99") << 0.99 << 2.0 << -2 * std::log(0.01) << 1e-11;
        QTest::newRow("k1,1sigma") << 0.682689492137086 << 1.0 << 1.0 << 1e-10;
        QTest::newRow("k1,2sigma") << 0.954499736103642 << 1.0 << 4.0 << 1e-9;
    }
    void chi2_table() {
        QFETCH(double, p);
        QFETCH(double, k);
        QFETCH(double, x);
        QFETCH(double, tol);
        const double q = chi2_quantile(p, k);
        QVERIFY2(
            std::fabs(q - x) < tol,
            qPrintable(
                QString("chi2(%1,%2)=%3 expected %4").arg(p).arg(k).arg(q, 0, 'g', 12).arg(x)));
        QVERIFY(std::fabs(chi2_cdf(q, k) - p) < 1e-12);
    }
    void chi2_non_integer() {
        // monotone in edf, and the CDF inverts for fractional degrees of freedom
        for (double k : {0.3, 1.7, 2.5, 7.25, 33.3, 512.9}) {
            for (double p : {0.001, 0.158655, 0.5, 0.841345, 0.999}) {
                const double q = chi2_quantile(p, k);
                QVERIFY(std::fabs(chi2_cdf(q, k) - p) < 1e-11);
                QVERIFY(chi2_quantile(p, k + 0.5) > q);
            }
        }
        // k = 3: P = erf(sqrt(x/2)) - sqrt(2x/pi) e^{-x/2}
        const double x = 2.366;
        QVERIFY(std::fabs(chi2_cdf(x, 3) - (std::erf(std::sqrt(x / 2)) -
                                            std::sqrt(2 * x / M_PI) * std::exp(-x / 2))) < 1e-13);
    }

    void edf_white_fm_nonoverlapping_exact() {
        // Non-overlapping ADEV, white FM, m >= 34 (F = inf): adjacent second differences
        // correlate -1/2, others 0 -> edf = M / (1 + (1 - 1/M)/2).
        for (std::size_t m : {40u, 100u}) {
            for (std::size_t M : {1u, 2u, 5u, 50u}) {
                const std::size_t N = (M + 1) * m + 1;   // (N-1)/m - 1 = M
                QCOMPARE(number_of_terms(Estimator::Adev, m, N), M);
                const double expect = M / (1 + (1 - 1.0 / M) / 2);
                QVERIFY(std::fabs(greenhall_edf(Estimator::Adev, 0, m, N) / expect - 1) < 1e-12);
            }
        }
    }
    void edf_white_pm_closed_form() {
        // Overlapping ADEV, white PM: correlations (-4/6, 1/6) at lags m, 2m:
        // edf = M / (70/36 - 1/r), r = M/m; general basic sum for the modified case agrees
        // only loosely, so compare to the SP 1065 simple formula within 3 %.
        const std::size_t N = 1001, m = 10;
        const double M = N - 2 * m, r = M / m;
        const double edf = greenhall_edf(Estimator::Oadev, 2, m, N);
        QVERIFY(std::fabs(edf / (M / (70.0 / 36 - 1 / r)) - 1) < 1e-12);
        const double simple = (N + 1.0) * (N - 2.0 * m) / (2.0 * (N - m));
        QVERIFY(std::fabs(edf / simple - 1) < 0.03);
        // ohdev white PM: (20 -15 6 -1) correlations -> a0 = C(12,6)/C(6,3)^2, a1 = 3/2
        const double Mh = N - 3 * m;
        const double edfh = greenhall_edf(Estimator::Ohdev, 2, m, N);
        QVERIFY(std::fabs(edfh / (Mh / (924.0 / 400 - 1.5 / (Mh / m))) - 1) < 1e-12);
    }
    void edf_vs_simple_approximations() {
        // SP 1065 Table 5 (simple overlapping-ADEV EDF approximations), valid for large N.
        const double N = 10001;
        // Greenhall uses F = inf from m(d+1) > 100 on; there white FM agrees to 0.1 %.
        for (double m : {34.0, 64.0, 128.0, 256.0}) {
            const double wfm =
                (3 * (N - 1) / (2 * m) - 2 * (N - 2) / N) * 4 * m * m / (4 * m * m + 5);
            const double rwfm = (N - 2) / m * ((N - 1) * (N - 1) - 3 * m * (N - 1) + 4 * m * m) /
                                ((N - 3) * (N - 3));
            const double ffm = 5 * N * N / (4 * m * (N + 3 * m));
            const auto mm = static_cast<std::size_t>(m);
            QVERIFY2(std::fabs(greenhall_edf(Estimator::Oadev, 0, mm, 10001) / wfm - 1) < 0.01,
                     qPrintable(QString("wfm m=%1 %2 vs %3")
                                    .arg(m)
                                    .arg(greenhall_edf(Estimator::Oadev, 0, mm, 10001))
                                    .arg(wfm)));
            QVERIFY2(std::fabs(greenhall_edf(Estimator::Oadev, -2, mm, 10001) / rwfm - 1) < 0.08,
                     qPrintable(QString("rwfm m=%1 %2 vs %3")
                                    .arg(m)
                                    .arg(greenhall_edf(Estimator::Oadev, -2, mm, 10001))
                                    .arg(rwfm)));
            QVERIFY2(std::fabs(greenhall_edf(Estimator::Oadev, -1, mm, 10001) / ffm - 1) < 0.07,
                     qPrintable(QString("ffm m=%1 %2 vs %3")
                                    .arg(m)
                                    .arg(greenhall_edf(Estimator::Oadev, -1, mm, 10001))
                                    .arg(ffm)));
        }
    }
    void edf_monte_carlo_data() {
        QTest::addColumn<int>("est");
        QTest::addColumn<int>("noise");   // 0 white FM, 2 white PM, -2 RW FM
        QTest::addColumn<int>("m");
        for (int e : {int(Estimator::Adev), int(Estimator::Oadev), int(Estimator::Mdev),
                      int(Estimator::Hdev), int(Estimator::Ohdev)})
            for (int a : {0, 2, -2})
                for (int m : {4, 16}) {
                    const QString n =
                        QString("%1/alpha=%2/m=%3")
                            .arg(QString::fromUtf8(estimator_name(Estimator(e)).data()))
                            .arg(a)
                            .arg(m);
                    QTest::newRow(qPrintable(n)) << e << a << m;
                }
    }
    void edf_monte_carlo() {
        // Empirical edf = 2 E[v]^2 / Var[v] over R independent records vs Greenhall.
        QFETCH(int, est);
        QFETCH(int, noise);
        QFETCH(int, m);
        const Estimator e = Estimator(est);
        const std::size_t n = 400, R = 3000;
        DeviationOptions o;
        o.estimator = e;
        o.kind = DataKind::Angle;
        std::vector<double> v(R);
        for (std::size_t r = 0; r < R; ++r) {
            auto w = test::white_noise(n + 1, 1000 + r);
            std::vector<double> x;
            if (noise == 2)
                x = w;
            else if (noise == 0)
                x = cumsum(std::vector<double>(w.begin(), w.end() - 1));
            else
                x = cumsum(cumsum(std::vector<double>(w.begin(), w.end() - 2)));
            x.resize(n + 1);
            const auto p = compute_deviation(x, {static_cast<std::size_t>(m)}, o);
            v[r] = p.at(0).dev * p.at(0).dev;
        }
        double mean = 0, var = 0;
        for (double a : v) mean += a;
        mean /= R;
        for (double a : v) var += (a - mean) * (a - mean);
        var /= (R - 1);
        const double emp = 2 * mean * mean / var;
        const double edf = greenhall_edf(e, noise, static_cast<std::size_t>(m), n + 1);
        // sampling error of emp: about sqrt((2 + kurtosis excess)/R) ~ 5 %; model error is
        // small at these m. 15 % catches wrong cases/branches (factors of 1.5 - 3).
        QVERIFY2(std::fabs(emp / edf - 1) < 0.15,
                 qPrintable(QString("empirical %1 greenhall %2").arg(emp).arg(edf)));
    }
    void edf_large_m_continuity() {
        // J > Jmax rescaling and F = inf switch keep the EDF smooth in m (no jumps > 3 %)
        const std::size_t N = 100001;
        for (Estimator e : {Estimator::Oadev, Estimator::Mdev, Estimator::Ohdev})
            for (int a : {2, 1, 0, -1, -2}) {
                double prev = greenhall_edf(e, a, 20, N);
                for (std::size_t m = 21; m < 60; ++m) {
                    const double cur = greenhall_edf(e, a, m, N);
                    QVERIFY(cur > 0);
                    QVERIFY2(std::fabs(cur / prev - 1) < 0.06,
                             qPrintable(QString("%1 a=%2 m=%3 %4 -> %5")
                                            .arg(QString::fromUtf8(estimator_name(e).data()))
                                            .arg(a)
                                            .arg(m)
                                            .arg(prev)
                                            .arg(cur)));
                    prev = cur;
                }
            }
        QCOMPARE(greenhall_edf(Estimator::Oadev, 0, 600, 1000), 0.0);
        // totdev: SP 1065 totvar formula
        QVERIFY(std::fabs(greenhall_edf(Estimator::Totdev, 0, 10, 1001) - 150.0) < 1e-12);
        QVERIFY(std::fabs(greenhall_edf(Estimator::Totdev, -2, 10, 1001) - (0.927 * 100 - 0.358)) <
                1e-12);
    }

    void noise_id_data() {
        QTest::addColumn<int>("alpha");
        QTest::addColumn<int>("est");
        QTest::addColumn<int>("m");
        for (int a : {2, 1, 0, -1, -2})
            for (int e : {int(Estimator::Oadev), int(Estimator::Mdev), int(Estimator::Ohdev)})
                for (int m : {1, 4, 16}) {
                    if (a == 1 && m == 16) continue;   // flicker PM needs more than 250 points
                    const QString n =
                        QString("alpha=%1/%2/m=%3")
                            .arg(a)
                            .arg(QString::fromUtf8(estimator_name(Estimator(e)).data()))
                            .arg(m);
                    QTest::newRow(qPrintable(n)) << a << e << m;
                }
        QTest::newRow("alpha=-3/ohdev/m=1") << -3 << int(Estimator::Ohdev) << 1;
        QTest::newRow("alpha=-4/ohdev/m=4") << -4 << int(Estimator::Ohdev) << 4;
    }
    void noise_id() {
        QFETCH(int, alpha);
        QFETCH(int, est);
        QFETCH(int, m);
        // phase x with S_x ~ f^(alpha-2): fractional integration of order (2-alpha)/2
        const std::size_t n = 4000;
        int hits = 0;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            const auto w = test::white_noise(n, 77 * seed + static_cast<std::uint64_t>(alpha + 10));
            std::vector<double> x;
            const double order = (2.0 - alpha) / 2.0;
            const int whole = static_cast<int>(std::floor(order));
            x = (order - whole > 0) ? frac_integrate(w, order - whole) : w;
            for (int k = 0; k < whole; ++k) {
                x = cumsum(x);
                x.erase(x.begin());
            }
            hits += identify_noise_alpha(x, static_cast<std::size_t>(m), Estimator(est)) == alpha;
        }
        QVERIFY2(hits >= 4, qPrintable(QString("identified in %1 of 5").arg(hits)));
    }
    void noise_id_short_record_fallback() {
        const auto w = test::white_noise(200, 5);
        const auto x = cumsum(w);   // white FM, 201 points
        QCOMPARE(identify_noise_alpha(x, 50, Estimator::Oadev),
                 0);   // 5 points at m=50: falls back
        QCOMPARE(identify_noise_alpha(std::vector<double>{1, 2, 3}, 1, Estimator::Oadev), 0);
    }

    void bounds() {
        // CI fields filled, bracket dev, consistent with the chi-square formula
        const auto y = test::white_noise(10000, 11);
        DeviationOptions o;
        o.confidence = true;
        for (Estimator e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Tdev,
                            Estimator::Hdev, Estimator::Ohdev, Estimator::Totdev}) {
            o.estimator = e;
            const auto pts = compute_deviation(y, {1, 10, 100, 1000}, o);
            QCOMPARE(pts.size(), std::size_t{4});
            for (const auto& p : pts) {
                // lag-1 ID is reliable with >= 1000 points; at m = 100 (101 points) this seed reads
                // alpha = 1 (a 2.5-sigma excursion of r1), at m = 1000 it uses 30 points
                if (p.m <= 10)
                    QVERIFY2(p.alpha == 0,
                             qPrintable(QString("%1 m=%2 alpha=%3")
                                            .arg(QString::fromUtf8(estimator_name(e).data()))
                                            .arg(p.m)
                                            .arg(p.alpha)));
                else
                    QVERIFY(std::abs(p.alpha) <= 1);
                QVERIFY(p.edf > 0);
                QVERIFY(p.dev_lo < p.dev && p.dev < p.dev_hi);
                const double q = (1 - o.ci_probability) / 2;
                QVERIFY(
                    std::fabs(p.dev_lo - p.dev * std::sqrt(p.edf / chi2_quantile(1 - q, p.edf))) <
                    1e-14 * p.dev);
                QVERIFY(std::fabs(p.dev_hi - p.dev * std::sqrt(p.edf / chi2_quantile(q, p.edf))) <
                        1e-14 * p.dev);
                QCOMPARE(p.edf, greenhall_edf(e, p.alpha, p.m, 10001));
            }
            // more data at a tau -> narrower interval
            QVERIFY(pts[0].dev_hi / pts[0].dev_lo < pts[3].dev_hi / pts[3].dev_lo);
        }
    }
};

QTEST_APPLESS_MAIN(TstConfidence)
#include "tst_confidence.moc"
