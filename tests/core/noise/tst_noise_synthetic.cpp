// IEEE-952 coefficients recovered from synthetic gyro signals of known truth through the
// real pipeline: synthesize_rate / flicker_rate -> OADEV (octave grid) -> estimate_noise.
// Tolerances are statistical (a 1e6-sample record, a few seeds) and generous enough not to
// flake, tight enough to catch a wrong factor (sqrt 2, sqrt 3, 0.664, units).
#include <QtTest>

#include <cmath>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "synthetic.hpp"

using namespace gp;
using gp::test::SyntheticGyro;

namespace {

constexpr double kRate = 100.0;
constexpr std::size_t kSamples = 1'000'000;

std::vector<DeviationPoint> oadev(const std::vector<double>& rate, bool confidence = false) {
    const double tau0 = 1.0 / kRate;
    const auto ms =
        make_tau_grid(TauGridSpec{}, max_averaging_factor(Estimator::Oadev, rate.size() + 1));
    DeviationOptions o{Estimator::Oadev, DataKind::Rate, tau0};
    o.confidence = confidence;
    return compute_deviation(rate, ms, o);
}

void check_rel(const Coefficient& c, double truth, double tol, const QString& what) {
    QVERIFY2(c.value.has_value(), qPrintable(what + " missing"));
    const double rel = std::abs(*c.value / truth - 1.0);
    if (!(rel <= tol))
        QFAIL(qPrintable(QString("%1: got %2, truth %3, rel err %4 > %5")
                             .arg(what)
                             .arg(*c.value, 0, 'g', 8)
                             .arg(truth, 0, 'g', 8)
                             .arg(rel)
                             .arg(tol)));
}

void check_null(const Coefficient& c, const QString& what) {
    if (c.value)
        QFAIL(qPrintable(QString("%1 should be unobservable, got %2").arg(what).arg(*c.value)));
}

QString tag(const char* name, NoiseMethod m, std::uint64_t seed) {
    return QString("%1 (%2, seed %3)").arg(name).arg(noise_method_name(m).data()).arg(seed);
}

}   // namespace

class TstNoiseSynthetic : public QObject {
    Q_OBJECT
private slots:
    // Angle random walk alone: N = 1e-4 rad/sqrt(s) within 3%, nothing else reported.
    void white_rate_N() {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            SyntheticGyro g;
            g.rate_hz = kRate;
            g.N = 1e-4;
            g.bias = 0.01;
            const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, seed));
            for (auto m : {NoiseMethod::Fit, NoiseMethod::Slope}) {
                const auto r = estimate_noise(curve, m);
                check_rel(r.N, g.N, 0.03, tag("N", m, seed));
                check_null(r.Q, tag("Q", m, seed));
                check_null(r.B, tag("B", m, seed));
                check_null(r.R, tag("R", m, seed));
                if (m == NoiseMethod::Fit) check_null(r.K, tag("K", m, seed));
                QVERIFY(r.N.sigma.has_value());
            }
        }
    }

    // Rate random walk alone.
    void rate_random_walk_K() {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            SyntheticGyro g;
            g.rate_hz = kRate;
            g.K = 1e-5;
            const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, seed));
            for (auto m : {NoiseMethod::Fit, NoiseMethod::Slope}) {
                const auto r = estimate_noise(curve, m);
                check_rel(r.K, g.K, 0.08, tag("K", m, seed));
                check_null(r.Q, tag("Q", m, seed));
                check_null(r.B, tag("B", m, seed));
            }
        }
    }

    // Quantization (white angle) alone.
    void quantization_Q() {
        for (std::uint64_t seed : {1u, 2u}) {
            SyntheticGyro g;
            g.rate_hz = kRate;
            g.Q = 1e-6;
            const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, seed));
            for (auto m : {NoiseMethod::Fit, NoiseMethod::Slope}) {
                const auto r = estimate_noise(curve, m);
                check_rel(r.Q, g.Q, 0.03, tag("Q", m, seed));
                check_null(r.B, tag("B", m, seed));
                check_null(r.K, tag("K", m, seed));
                check_null(r.R, tag("R", m, seed));
            }
        }
    }

    // Rate ramp: deterministic, so the read-off is exact.
    void rate_ramp_R() {
        SyntheticGyro g;
        g.rate_hz = kRate;
        g.R = 1e-7;
        g.bias = 0.1;
        const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, 1));
        for (auto m : {NoiseMethod::Fit, NoiseMethod::Slope}) {
            const auto r = estimate_noise(curve, m);
            check_rel(r.R, g.R, 1e-4, tag("R", m, 1));   // cumulative-sum rounding only
            check_null(r.N, tag("N", m, 1));
            check_null(r.B, tag("B", m, 1));
        }
    }

    // Angle random walk + rate random walk, crossing at sqrt(3) N/K = 173 s.
    void combo_N_K() {
        for (std::uint64_t seed : {1u, 2u}) {
            SyntheticGyro g;
            g.rate_hz = kRate;
            g.N = 1e-4;
            g.K = 1e-6;
            const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, seed));
            auto r = estimate_noise(curve, NoiseMethod::Fit);
            check_rel(r.N, g.N, 0.03, tag("N", NoiseMethod::Fit, seed));
            check_rel(r.K, g.K, 0.25, tag("K", NoiseMethod::Fit, seed));
            check_null(r.Q, tag("Q", NoiseMethod::Fit, seed));
            check_null(r.R, tag("R", NoiseMethod::Fit, seed));
            r = estimate_noise(curve, NoiseMethod::Slope);
            check_rel(r.N, g.N, 0.03, tag("N", NoiseMethod::Slope, seed));
            check_null(r.Q, tag("Q", NoiseMethod::Slope, seed));
            check_null(r.B, tag("B", NoiseMethod::Slope, seed));
        }
    }

    // Quantization + angle random walk + ramp (a FOG-like static run with a thermal drift).
    void combo_Q_N_R() {
        SyntheticGyro g;
        g.rate_hz = kRate;
        g.Q = 1e-5;   // dominates below ~0.03 s
        g.N = 1e-4;
        g.R = 1e-8;   // R^2 tau^2/2 reaches N^2/tau near tau ~ 580 s
        const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, 5));
        const auto r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.Q, g.Q, 0.05, "Q (fit)");
        check_rel(r.N, g.N, 0.05, "N (fit)");
        check_rel(r.R, g.R, 0.10, "R (fit)");
        check_null(r.B, "B (fit)");
    }

    // The flicker generator itself: exact Allan variance of the GM sum is flat at
    // (2 ln2/pi) B^2 over the documented band, and the generated signal follows it.
    void flicker_generator() {
        const double B = 1e-4, tmin = 0.03, tmax = 1e5;
        const double flat = B * kBiasInstabilityFactor;
        for (double tau = 30 * tmin; tau <= tmax / 10; tau *= 2) {
            const double dev = std::sqrt(gp::test::flicker_avar(B, tmin, tmax, 4, tau));
            QVERIFY2(std::abs(dev / flat - 1) < 0.02,
                     qPrintable(QString("tau %1: %2").arg(tau).arg(dev / flat)));
        }
        // Generated signal: per point within 15% from 0.3 s to 30 s; the mean ratio over
        // 0.3..300 s within 5% (flicker estimates at long tau have very few degrees of freedom).
        for (std::uint64_t seed : {7u, 8u}) {
            const auto curve = oadev(gp::test::flicker_rate(B, kRate, kSamples, seed, tmin, tmax));
            double sum = 0;
            int count = 0;
            for (const auto& p : curve) {
                if (p.tau < 0.3 || p.tau > 300) continue;
                const double ratio =
                    p.dev / std::sqrt(gp::test::flicker_avar(B, tmin, tmax, 4, p.tau));
                sum += ratio;
                ++count;
                if (p.tau <= 30)
                    QVERIFY2(std::abs(ratio - 1) < 0.15,
                             qPrintable(QString("tau %1: ratio %2").arg(p.tau).arg(ratio)));
            }
            QVERIFY(count > 5);
            QVERIFY2(std::abs(sum / count - 1) < 0.05,
                     qPrintable(QString("mean ratio %1").arg(sum / count)));
        }
    }

    // Bias instability (flicker) + angle random walk: B observable in both methods.
    void combo_N_B() {
        const double B = 1e-4;
        SyntheticGyro g;
        g.rate_hz = kRate;
        g.N = 1e-4;   // N^2/tau = (2 ln2/pi) B^2 at tau ~ 2.3 s
        auto rate = gp::test::synthesize_rate(g, kSamples, 11);
        const auto fl = gp::test::flicker_rate(B, kRate, kSamples, 11, 0.03, 1e5);
        for (std::size_t i = 0; i < rate.size(); ++i) rate[i] += fl[i];
        const auto curve = oadev(rate);
        auto r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.N, g.N, 0.10, "N (fit)");
        check_rel(r.B, B, 0.15, "B (fit)");
        check_null(r.Q, "Q (fit)");
        r = estimate_noise(curve, NoiseMethod::Slope);
        // The minimum of the curve still carries some N: min/0.664 overestimates slightly.
        check_rel(r.B, B, 0.20, "B (slope)");
        check_null(r.Q, "Q (slope)");
        check_null(r.R, "R (slope)");
    }

    // With Greenhall EDF on the curve (confidence intervals requested), the fit agrees.
    void with_confidence_intervals() {
        SyntheticGyro g;
        g.rate_hz = kRate;
        g.N = 1e-4;
        g.K = 1e-6;
        const auto curve = oadev(gp::test::synthesize_rate(g, kSamples, 21), true);
        QVERIFY(!curve.empty() && curve.front().edf > 0);
        const auto r = estimate_noise(curve, NoiseMethod::Fit);
        check_rel(r.N, g.N, 0.03, "N (fit, edf)");
        check_rel(r.K, g.K, 0.25, "K (fit, edf)");
        QVERIFY(r.N.sigma && *r.N.sigma > 0 && *r.N.sigma < 0.03 * g.N);
    }
};

QTEST_APPLESS_MAIN(TstNoiseSynthetic)
#include "tst_noise_synthetic.moc"
