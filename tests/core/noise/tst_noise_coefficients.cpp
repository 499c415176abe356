// IEEE-952 coefficients from exact model curves: fit and slope methods, observability of
// absent terms, unit conversions.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"

using namespace gp;

namespace {

struct Truth {
    double Q = 0, N = 0, B = 0, K = 0, R = 0;
};

NoiseCoefficients as_coefficients(const Truth& t) {
    NoiseCoefficients c;
    if (t.Q > 0) c.Q.value = t.Q;
    if (t.N > 0) c.N.value = t.N;
    if (t.B > 0) c.B.value = t.B;
    if (t.K > 0) c.K.value = t.K;
    if (t.R > 0) c.R.value = t.R;
    return c;
}

// Octave grid 0.01 s * 2^k up to 1e4 s (or `per_decade` log-spaced points), exact model
// deviation; n and m chosen like an OADEV of a long record so the weights are plausible.
std::vector<DeviationPoint> model_curve(const Truth& t, int per_decade = 0, double tau_min = 0.01,
                                        double tau_max = 1e4) {
    const auto c = as_coefficients(t);
    std::vector<DeviationPoint> out;
    const double ratio = per_decade > 0 ? std::pow(10.0, 1.0 / per_decade) : 2.0;
    const std::size_t n_total = 10'000'000'000;   // long record: edf >= 1e4 at 1e4 s
    for (double tau = tau_min; tau <= tau_max * (1 + 1e-12); tau *= ratio) {
        DeviationPoint p;
        p.tau = tau;
        p.m = std::size_t(std::llround(tau / tau_min));
        p.n = n_total - 2 * p.m;
        p.dev = std::sqrt(model_avar(c, tau));
        out.push_back(p);
    }
    return out;
}

void check_rel(const Coefficient& c, double truth, double tol, const char* what) {
    QVERIFY2(c.value.has_value(), what);
    const double rel = std::abs(*c.value / truth - 1.0);
    if (!(rel <= tol))
        QFAIL(qPrintable(QString("%1: got %2, truth %3, rel err %4 > %5")
                             .arg(what)
                             .arg(*c.value, 0, 'g', 12)
                             .arg(truth, 0, 'g', 12)
                             .arg(rel)
                             .arg(tol)));
}

void check_null(const Coefficient& c, const char* what) {
    if (c.value)
        QFAIL(qPrintable(QString("%1 should be unobservable, got %2").arg(what).arg(*c.value)));
}

// Every term dominates somewhere in 0.01..1e4 s: Q below 0.03 s, N to ~200 s, B to ~2000 s,
// K to ~8000 s, R at the end.
const Truth kAll{1e-6, 1e-5, 1e-6, 2.6e-8, 2.3e-10};

}   // namespace

class TstNoiseCoefficients : public QObject {
    Q_OBJECT
private slots:
    void parse_method() {
        QCOMPARE(parse_noise_method("slope"), std::optional<NoiseMethod>(NoiseMethod::Slope));
        QCOMPARE(parse_noise_method("FIT"), std::optional<NoiseMethod>(NoiseMethod::Fit));
        QVERIFY(!parse_noise_method("allan").has_value());
        QCOMPARE(noise_method_name(NoiseMethod::Slope), std::string_view("slope"));
    }

    void model_avar_terms() {
        NoiseCoefficients c;
        c.Q.value = 2.0;
        QCOMPARE(model_avar(c, 1.0), 12.0);
        c = {};
        c.N.value = 3.0;
        QCOMPARE(model_avar(c, 2.0), 4.5);
        c = {};
        c.B.value = 1.0;
        QCOMPARE(model_avar(c, 7.0), 2 * std::log(2.0) / std::numbers::pi);
        c = {};
        c.K.value = 3.0;
        QCOMPARE(model_avar(c, 2.0), 6.0);
        c = {};
        c.R.value = 2.0;
        QCOMPARE(model_avar(c, 3.0), 18.0);
        QCOMPARE(model_avar(NoiseCoefficients{}, 3.0), 0.0);
        QCOMPARE(kBiasInstabilityFactor, std::sqrt(2 * std::log(2.0) / std::numbers::pi));
    }

    // (1) exact five-term curve: the fit recovers every coefficient to 1e-6.
    void fit_exact_all_terms() {
        for (int per_decade : {0, 10}) {
            const auto r = estimate_noise(model_curve(kAll, per_decade), NoiseMethod::Fit);
            QCOMPARE(r.method, NoiseMethod::Fit);
            check_rel(r.Q, kAll.Q, 1e-6, "Q");
            check_rel(r.N, kAll.N, 1e-6, "N");
            check_rel(r.B, kAll.B, 1e-6, "B");
            check_rel(r.K, kAll.K, 1e-6, "K");
            check_rel(r.R, kAll.R, 1e-6, "R");
            QVERIFY(r.N.sigma.has_value());
        }
    }

    void fit_exact_scaled_units() {
        // Same curve in very different magnitudes (MEMS-like, 1000x larger).
        Truth t{1e-3, 1e-2, 1e-3, 2.6e-5, 2.3e-7};
        const auto r = estimate_noise(model_curve(t), NoiseMethod::Fit);
        check_rel(r.Q, t.Q, 1e-6, "Q");
        check_rel(r.N, t.N, 1e-6, "N");
        check_rel(r.B, t.B, 1e-6, "B");
        check_rel(r.K, t.K, 1e-6, "K");
        check_rel(r.R, t.R, 1e-6, "R");
    }

    // Slope method on single-term curves: exact read-off.
    void slope_pure_terms() {
        for (int per_decade : {0, 10}) {
            auto r =
                estimate_noise(model_curve({0, 1e-4, 0, 0, 0}, per_decade), NoiseMethod::Slope);
            QCOMPARE(r.method, NoiseMethod::Slope);
            check_rel(r.N, 1e-4, 1e-9, "N");
            QCOMPARE(r.N.tau_s, 1.0);
            check_null(r.Q, "Q");
            check_null(r.B, "B");
            check_null(r.K, "K");
            check_null(r.R, "R");

            r = estimate_noise(model_curve({0, 0, 0, 2e-7, 0}, per_decade), NoiseMethod::Slope);
            check_rel(r.K, 2e-7, 1e-9, "K");
            QCOMPARE(r.K.tau_s, 3.0);
            check_null(r.Q, "Q");
            check_null(r.N, "N");
            check_null(r.B, "B");
            check_null(r.R, "R");

            r = estimate_noise(model_curve({2e-6, 0, 0, 0, 0}, per_decade), NoiseMethod::Slope);
            check_rel(r.Q, 2e-6, 1e-9, "Q");
            QCOMPARE(r.Q.tau_s, std::sqrt(3.0));
            check_null(r.N, "N");
            check_null(r.B, "B");
            check_null(r.K, "K");
            check_null(r.R, "R");

            r = estimate_noise(model_curve({0, 0, 0, 0, 1e-9}, per_decade), NoiseMethod::Slope);
            check_rel(r.R, 1e-9, 1e-9, "R");
            QCOMPARE(r.R.tau_s, std::sqrt(2.0));
            check_null(r.Q, "Q");
            check_null(r.N, "N");
            check_null(r.B, "B");
            check_null(r.K, "K");

            // Pure flat curve: B = sigma / 0.664.
            r = estimate_noise(model_curve({0, 0, 3e-6, 0, 0}, per_decade), NoiseMethod::Slope);
            check_rel(r.B, 3e-6, 1e-9, "B");
            QVERIFY(r.B.tau_s > 0);
            check_null(r.Q, "Q");
            check_null(r.N, "N");
            check_null(r.K, "K");
            check_null(r.R, "R");
        }
    }

    // Slope method on curves dominated by one term over most of the range (the others
    // present but weak): ~1e-3 read-off.
    void slope_dominated_terms() {
        // N dominates from 0.01 s to ~1e3 s; K only appears at the long end.
        auto r = estimate_noise(model_curve({0, 1e-4, 0, 1e-8, 0}), NoiseMethod::Slope);
        check_rel(r.N, 1e-4, 1e-3, "N (with weak K)");
        // K dominates; N only at short tau.
        r = estimate_noise(model_curve({0, 1e-6, 0, 1e-5, 0}), NoiseMethod::Slope);
        check_rel(r.K, 1e-5, 1e-3, "K (with weak N)");
        // Q dominates at short tau, N appears beyond ~100 s.
        r = estimate_noise(model_curve({1e-4, 1e-6, 0, 0, 0}), NoiseMethod::Slope);
        check_rel(r.Q, 1e-4, 1e-3, "Q (with weak N)");
        // R dominates, weak K at short tau.
        r = estimate_noise(model_curve({0, 0, 0, 1e-9, 1e-6}), NoiseMethod::Slope);
        check_rel(r.R, 1e-6, 1e-3, "R (with weak K)");
        // Classic N + B + K curve: each read off its region; B from the minimum / 0.664
        // (an upper bound: N and K still contribute at the minimum).
        const Truth t{0, 1e-5, 1e-5, 6.6e-7, 0};
        r = estimate_noise(model_curve(t), NoiseMethod::Slope);
        check_rel(r.N, t.N, 1e-2, "N (N+B+K)");
        check_rel(r.K, t.K, 5e-2, "K (N+B+K)");
        QVERIFY(r.B.value.has_value());
        QVERIFY(*r.B.value >= t.B);
        QVERIFY(*r.B.value < 1.2 * t.B);
        check_null(r.Q, "Q");
        check_null(r.R, "R");
    }

    // (2) curves with only some terms: the others are null in both methods.
    void absent_terms_are_null_data() {
        QTest::addColumn<double>("Q");
        QTest::addColumn<double>("N");
        QTest::addColumn<double>("B");
        QTest::addColumn<double>("K");
        QTest::addColumn<double>("R");
        QTest::addColumn<int>("per_decade");
        for (int pd : {0, 10}) {
            const auto tag = [pd](const char* s) {
                return QString("%1/%2").arg(s).arg(pd).toLatin1();
            };
            QTest::newRow(tag("N").constData()) << 0.0 << 1e-4 << 0.0 << 0.0 << 0.0 << pd;
            QTest::newRow(tag("N+K").constData()) << 0.0 << 1e-4 << 0.0 << 1e-7 << 0.0 << pd;
            QTest::newRow(tag("N+B").constData()) << 0.0 << 1e-4 << 3e-6 << 0.0 << 0.0 << pd;
            QTest::newRow(tag("Q+N").constData()) << 1e-5 << 1e-4 << 0.0 << 0.0 << 0.0 << pd;
            QTest::newRow(tag("N+R").constData()) << 0.0 << 1e-4 << 0.0 << 0.0 << 1e-8 << pd;
            QTest::newRow(tag("Q+B").constData()) << 1e-5 << 0.0 << 3e-6 << 0.0 << 0.0 << pd;
            QTest::newRow(tag("Q+K").constData()) << 1e-5 << 0.0 << 0.0 << 1e-6 << 0.0 << pd;
            QTest::newRow(tag("B+K").constData()) << 0.0 << 0.0 << 3e-6 << 1e-7 << 0.0 << pd;
            QTest::newRow(tag("N+B+K").constData()) << 0.0 << 1e-5 << 1e-5 << 6.6e-7 << 0.0 << pd;
            QTest::newRow(tag("K+R").constData()) << 0.0 << 0.0 << 0.0 << 1e-5 << 1e-7 << pd;
        }
    }
    void absent_terms_are_null() {
        QFETCH(double, Q);
        QFETCH(double, N);
        QFETCH(double, B);
        QFETCH(double, K);
        QFETCH(double, R);
        QFETCH(int, per_decade);
        const Truth t{Q, N, B, K, R};
        const auto curve = model_curve(t, per_decade);
        const double truth[5] = {Q, N, B, K, R};
        const char* names[5] = {"Q", "N", "B", "K", "R"};
        for (auto method : {NoiseMethod::Fit, NoiseMethod::Slope}) {
            const auto r = estimate_noise(curve, method);
            const Coefficient* got[5] = {&r.Q, &r.N, &r.B, &r.K, &r.R};
            for (int j = 0; j < 5; ++j) {
                const QString what =
                    QString("%1 (%2)").arg(names[j]).arg(noise_method_name(method).data());
                if (truth[j] == 0) {
                    check_null(*got[j], qPrintable(what));
                } else if (method == NoiseMethod::Fit) {
                    check_rel(*got[j], truth[j], 1e-6, qPrintable(what));
                }
            }
        }
    }

    // Weights from EDF or a confidence interval work the same on exact data.
    void fit_with_edf_and_ci() {
        auto curve = model_curve(kAll);
        for (auto& p : curve) {
            p.n = 0;
            p.m = 0;
            p.edf = 1e4;
        }
        auto r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.N, kAll.N, 1e-6, "N (edf)");
        check_rel(r.R, kAll.R, 1e-6, "R (edf)");
        for (auto& p : curve) {
            p.edf = 0;
            p.dev_lo = 0.99 * p.dev;
            p.dev_hi = 1.01 * p.dev;
        }
        r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.Q, kAll.Q, 1e-6, "Q (ci)");
        check_rel(r.K, kAll.K, 1e-6, "K (ci)");
        // No uncertainty information at all: relative weights only.
        for (auto& p : curve) { p.dev_lo = p.dev_hi = 0; }
        r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.B, kAll.B, 1e-6, "B (none)");
    }

    void degenerate_inputs() {
        for (auto method : {NoiseMethod::Fit, NoiseMethod::Slope}) {
            auto r = estimate_noise({}, method);
            QVERIFY(!r.N.value && !r.Q.value && !r.B.value && !r.K.value && !r.R.value);
            DeviationPoint p;
            p.tau = 1;
            p.dev = 1e-4;
            p.n = 100;
            p.m = 1;
            r = estimate_noise({p}, method);
            QVERIFY(!r.N.value && !r.Q.value && !r.B.value && !r.K.value && !r.R.value);
            DeviationPoint bad = p;
            bad.dev = std::nan("");
            r = estimate_noise({bad, bad}, method);
            QVERIFY(!r.N.value);
        }
        // Unsorted input is sorted internally.
        auto curve = model_curve({0, 1e-4, 0, 1e-7, 0});
        std::reverse(curve.begin(), curve.end());
        const auto r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.N, 1e-4, 1e-6, "N (reversed)");
    }

    // Homogeneity: scaling the deviations scales every coefficient, even at extreme
    // magnitudes (weights use sigma^4); results stay finite.
    void extreme_magnitudes() {
        for (double scale : {1e-150, 1e-30, 1e30, 1e100}) {
            auto curve = model_curve(kAll);
            for (auto& p : curve) p.dev *= scale;
            const auto r = estimate_noise(curve, NoiseMethod::Fit);
            check_rel(r.N, kAll.N * scale, 1e-6, "N (scaled)");
            check_rel(r.R, kAll.R * scale, 1e-6, "R (scaled)");
            QVERIFY(r.N.sigma && std::isfinite(*r.N.sigma));
            curve = model_curve({0, 1e-4, 0, 0, 0});
            for (auto& p : curve) p.dev *= scale;
            check_rel(estimate_noise(curve, NoiseMethod::Slope).N, 1e-4 * scale, 1e-9,
                      "N slope (scaled)");
        }
        // Zeros and infinities inside the curve are skipped, never propagated.
        auto curve = model_curve({0, 1e-4, 0, 0, 0});
        curve[3].dev = 0;
        curve[5].dev = std::numeric_limits<double>::infinity();
        curve[7].tau = -1;
        for (auto method : {NoiseMethod::Fit, NoiseMethod::Slope})
            check_rel(estimate_noise(curve, method).N, 1e-4, 1e-6, "N (holes)");
    }

    // (4) unit conversions, hand-computed (1 rad = 206264.806247096 arcsec,
    // 1 rad = 57.2957795130823 deg).
    void ieee_units() {
        // Q: rad -> arcsec.
        QCOMPARE(IeeeUnits::Q_arcsec(1.0), 206264.80624709636);
        QCOMPARE(IeeeUnits::Q_arcsec(1e-6), 0.20626480624709636);
        // N: rad/sqrt(s) -> deg/sqrt(h): 1/sqrt(s) = 60/sqrt(h).
        QCOMPARE(IeeeUnits::N_deg_per_sqrt_h(1e-4), 0.3437746770784939);
        // B: rad/s -> deg/h: 1/s = 3600/h.
        QCOMPARE(IeeeUnits::B_deg_per_h(1e-5), 2.0626480624709636);
        // K: rad/s/sqrt(s) -> deg/h/sqrt(h): s^-1.5 = 3600^1.5 h^-1.5 = 216000 h^-1.5.
        QCOMPARE(IeeeUnits::K_deg_per_h_per_sqrt_h(1e-6), 12.375888374825782);
        // R: rad/s^2 -> deg/h^2: s^-2 = 3600^2 h^-2.
        QCOMPARE(IeeeUnits::R_deg_per_h2(1e-8), 7.425533024895469);
        // Round trips of typical datasheet values: 0.1 deg/sqrt(h) ARW.
        const double n_si = 0.1 / (180.0 / std::numbers::pi) / 60.0;
        QCOMPARE(IeeeUnits::N_deg_per_sqrt_h(n_si), 0.1);
        const double b_si = 1.0 / (180.0 / std::numbers::pi) / 3600.0;
        QCOMPARE(IeeeUnits::B_deg_per_h(b_si), 1.0);
    }
};

QTEST_APPLESS_MAIN(TstNoiseCoefficients)
#include "tst_noise_coefficients.moc"
