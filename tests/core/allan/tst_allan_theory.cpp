// Exact-theory checks on synthetic noise, rate/angle equivalence, determinism, progress.
#include <QtTest>

#include <atomic>
#include <cmath>
#include <vector>

#include <tbb/global_control.h>

#include "gyroprint/allan/confidence.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "synthetic.hpp"

using namespace gp;

class TstAllanTheory : public QObject {
    Q_OBJECT
    // |v / v_true - 1| within 4 standard errors sqrt(2/edf) (chi-square with edf dof)
    static void check_variance(double v, double v_true, double edf, const char* what) {
        const double tol = 4 * std::sqrt(2 / edf);
        QVERIFY2(
            std::fabs(v / v_true - 1) < tol,
            qPrintable(QString("%1: %2 vs %3 (tol %4)").arg(what).arg(v).arg(v_true).arg(tol)));
    }
private slots:
    void white_rate_noise() {
        // white rate noise sigma per sample: avar = hvar = totvar = sigma^2 / m (any tau0)
        const double sigma = 0.7, tau0 = 0.005;
        auto y = test::white_noise(200000, 3);
        for (auto& v : y) v *= sigma;
        const auto ms = make_tau_grid(parse_tau_grid("octave"), 2000);
        for (Estimator e : {Estimator::Adev, Estimator::Oadev, Estimator::Hdev, Estimator::Ohdev,
                            Estimator::Totdev}) {
            DeviationOptions o;
            o.estimator = e;
            o.tau0 = tau0;
            const auto pts = compute_deviation(y, ms, o);
            QCOMPARE(pts.size(), ms.size());
            for (const auto& p : pts) {
                QCOMPARE(p.tau, p.m * tau0);
                check_variance(p.dev * p.dev, sigma * sigma / p.m,
                               greenhall_edf(e, 0, p.m, y.size() + 1), estimator_name(e).data());
            }
        }
    }
    void white_angle_noise() {
        // white phase sigma_x: avar = 3 sigma^2/tau^2, hvar = 10/3 sigma^2/tau^2,
        // mvar = 3 sigma^2/(m tau^2), tvar = sigma^2/m
        const double sx = 2e-3, tau0 = 0.01;
        auto x = test::white_noise(100001, 9);
        for (auto& v : x) v *= sx;
        const std::vector<std::size_t> ms = {1, 2, 5, 10, 50, 200, 1000};
        struct Case {
            Estimator e;
            double k;
            int mpow;
            bool tdev;
        };
        for (const Case c :
             {Case{Estimator::Oadev, 3, 0, false}, Case{Estimator::Adev, 3, 0, false},
              Case{Estimator::Ohdev, 20.0 / 6, 0, false}, Case{Estimator::Mdev, 3, 1, false},
              Case{Estimator::Tdev, 1, 1, true}}) {
            DeviationOptions o;
            o.estimator = c.e;
            o.kind = DataKind::Angle;
            o.tau0 = tau0;
            for (const auto& p : compute_deviation(x, ms, o)) {
                const double tau = p.tau;
                double v = c.k * sx * sx / (c.tdev ? 1.0 : tau * tau);
                if (c.mpow) v /= p.m;
                check_variance(p.dev * p.dev, v, greenhall_edf(c.e, 2, p.m, x.size()),
                               estimator_name(c.e).data());
            }
        }
    }
    void rate_and_angle_agree() {
        gp::test::SyntheticGyro g;
        g.rate_hz = 200;
        g.N = 1e-3;
        g.K = 1e-5;
        g.Q = 1e-6;
        g.bias = 0.3;
        const auto rate = test::synthesize_rate(g, 50000, 5);
        const double tau0 = 1.0 / g.rate_hz;
        const auto angle = rate_to_phase(rate, tau0);
        for (Estimator e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Tdev,
                            Estimator::Hdev, Estimator::Ohdev, Estimator::Totdev}) {
            const auto ms =
                make_tau_grid(parse_tau_grid("decade"), max_averaging_factor(e, angle.size()));
            DeviationOptions o;
            o.estimator = e;
            o.tau0 = tau0;
            o.confidence = true;
            const auto a = compute_deviation(rate, ms, o);
            o.kind = DataKind::Angle;
            const auto b = compute_deviation(angle, ms, o);
            QCOMPARE(a.size(), b.size());
            QCOMPARE(a.size(), ms.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                QCOMPARE(a[i].m, b[i].m);
                QCOMPARE(a[i].n, b[i].n);
                QCOMPARE(a[i].dev, b[i].dev);   // same phase array -> bitwise identical
                QCOMPARE(a[i].alpha, b[i].alpha);
                QCOMPARE(a[i].edf, b[i].edf);
                QCOMPARE(a[i].dev_lo, b[i].dev_lo);
            }
        }
    }
    void bias_and_drift_invariance() {
        // a constant rate (linear angle) changes nothing; large offsets keep 1e-9 accuracy
        const auto y = test::white_noise(100000, 21);
        std::vector<double> yb(y);
        for (auto& v : yb) v += 1e4;
        for (Estimator e : {Estimator::Oadev, Estimator::Mdev, Estimator::Tdev, Estimator::Ohdev,
                            Estimator::Totdev, Estimator::Adev}) {
            DeviationOptions o;
            o.estimator = e;
            const auto ms =
                make_tau_grid(parse_tau_grid("octave"), max_averaging_factor(e, y.size() + 1));
            const auto a = compute_deviation(y, ms, o);
            const auto b = compute_deviation(yb, ms, o);
            for (std::size_t i = 0; i < a.size(); ++i)
                QVERIFY2(std::fabs(b[i].dev / a[i].dev - 1) < 1e-9,
                         qPrintable(QString("%1 m=%2 %3 vs %4")
                                        .arg(estimator_name(e).data())
                                        .arg(a[i].m)
                                        .arg(b[i].dev, 0, 'g', 15)
                                        .arg(a[i].dev, 0, 'g', 15)));
        }
    }
    void deterministic_across_threads() {
        const auto y = test::white_noise(30000, 8);
        DeviationOptions o;
        o.confidence = true;
        const auto ms = make_tau_grid(parse_tau_grid("all"),
                                      max_averaging_factor(Estimator::Mdev, y.size() + 1));
        for (Estimator e : {Estimator::Oadev, Estimator::Mdev, Estimator::Totdev}) {
            o.estimator = e;
            std::vector<DeviationPoint> one;
            {
                tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
                one = compute_deviation(y, ms, o);
            }
            const auto many = compute_deviation(y, ms, o);
            QCOMPARE(one.size(), many.size());
            for (std::size_t i = 0; i < one.size(); ++i) {
                QCOMPARE(one[i].dev, many[i].dev);
                QCOMPARE(one[i].edf, many[i].edf);
            }
        }
    }
    void progress_and_cancel() {
        const auto y = test::white_noise(20000, 8);
        const auto ms = make_tau_grid(parse_tau_grid("all"), 5000);
        std::atomic<int> calls{0};
        std::atomic<bool> saw_one{false};
        Progress p;
        p.report = [&](std::string_view stage, double f) {
            QVERIFY(stage == "allan");
            QVERIFY(f > 0 && f <= 1);
            if (f == 1.0) saw_one = true;
            ++calls;
        };
        DeviationOptions o;
        compute_deviation(y, ms, o, &p);
        QCOMPARE(calls.load(), 5000);
        QVERIFY(saw_one.load());
        CancelToken tok;
        Progress pc;
        pc.cancel = &tok;
        pc.report = [&](std::string_view, double f) {
            if (f > 0.01) tok.cancel();
        };
        QVERIFY_THROWS_EXCEPTION(gp::Cancelled, compute_deviation(y, ms, o, &pc));
    }
};

QTEST_APPLESS_MAIN(TstAllanTheory)
#include "tst_allan_theory.moc"
