// The optimized oadev paths against a plain reference written here: the cache-blocked pass
// over all taus of a sparse grid, the per-tau vectorized path and a naive double loop.
#include <QtTest>

#include <cmath>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

// Textbook overlapping Allan deviation (SP 1065 eq. 11) on the phase, long double sum.
double naive_oadev(const std::vector<double>& x, std::size_t m, double tau0) {
    const std::size_t N = x.size();
    long double s = 0;
    for (std::size_t i = 0; i + 2 * m < N; ++i) {
        const long double d = (long double)x[i + 2 * m] - 2.0L * x[i + m] + x[i];
        s += d * d;
    }
    const long double tau = (long double)m * tau0;
    return double(std::sqrt(s / (2.0L * (long double)(N - 2 * m) * tau * tau)));
}

// The straightforward form of the engine's sum: (x2 - x1) - (x1 - x) squared, blocks of
// 2048 terms, four interleaved double accumulators (tail into the first), blocks added in
// long double. The engine must give exactly this, bit for bit.
double plain_engine_oadev(const std::vector<double>& x, std::size_t m, double tau0) {
    const std::size_t n = x.size() - 2 * m;
    long double total = 0;
    std::size_t i = 0;
    while (i < n) {
        const std::size_t end = std::min(n, i + 2048);
        double a[4] = {0, 0, 0, 0};
        for (; i + 4 <= end; i += 4)
            for (std::size_t k = 0; k < 4; ++k) {
                const std::size_t j = i + k;
                const double d = (x[j + 2 * m] - x[j + m]) - (x[j + m] - x[j]);
                a[k] += d * d;
            }
        for (; i < end; ++i) {
            const double d = (x[i + 2 * m] - x[i + m]) - (x[i + m] - x[i]);
            a[0] += d * d;
        }
        total += static_cast<long double>((a[0] + a[1]) + (a[2] + a[3]));
    }
    const double tau = double(m) * tau0;
    const long double tau2 = static_cast<long double>(tau) * tau;
    return double(std::sqrt(total / (2 * (long double)n * tau2)));
}

}   // namespace

class TstOadevReference : public QObject {
    Q_OBJECT
private slots:
    void blocked_octave_grid_is_bit_identical() {
        // 300,001 samples: the octave grid takes the cache-blocked all-taus pass.
        for (std::size_t n : {std::size_t(300001), std::size_t(70000)}) {
            const auto y = test::white_noise(n, 5);
            DeviationOptions o;
            o.tau0 = 0.01;
            const auto x = rate_to_phase(y, o.tau0);
            const auto ms = make_tau_grid(parse_tau_grid("octave"),
                                          max_averaging_factor(Estimator::Oadev, n + 1));
            const auto pts = compute_deviation(y, ms, o);
            QCOMPARE(pts.size(), ms.size());
            for (const auto& p : pts) {
                const double ref = plain_engine_oadev(x, p.m, o.tau0);
                QCOMPARE(p.dev, ref);   // exact
                // a single tau goes through the per-tau path: same value
                QCOMPARE(compute_deviation(y, {p.m}, o).front().dev, ref);
                const double naive = naive_oadev(x, p.m, o.tau0);
                QVERIFY2(std::fabs(p.dev - naive) <= 1e-12 * naive,
                         qPrintable(QString::number(p.m)));
            }
        }
    }
    void all_taus_match_reference() {
        const std::size_t n = 3001;
        const auto y = test::white_noise(n, 9);
        DeviationOptions o;
        o.tau0 = 0.5;
        const auto x = rate_to_phase(y, o.tau0);
        const auto ms =
            make_tau_grid(parse_tau_grid("all"), max_averaging_factor(Estimator::Oadev, n + 1));
        const auto pts = compute_deviation(y, ms, o);
        QCOMPARE(pts.size(), ms.size());
        for (const auto& p : pts) {
            QCOMPARE(p.dev, plain_engine_oadev(x, p.m, o.tau0));
            const double naive = naive_oadev(x, p.m, o.tau0);
            QVERIFY(std::fabs(p.dev - naive) <= 1e-12 * naive);
        }
    }
    void angle_input_same_as_rate() {
        const auto y = test::white_noise(100000, 3);
        DeviationOptions o;
        o.tau0 = 0.01;
        const auto x = rate_to_phase(y, o.tau0);
        const auto ms = make_tau_grid(parse_tau_grid("octave"),
                                      max_averaging_factor(Estimator::Oadev, x.size()));
        DeviationOptions oa = o;
        oa.kind = DataKind::Angle;
        const auto a = compute_deviation(y, ms, o), b = compute_deviation(x, ms, oa);
        QCOMPARE(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) QCOMPARE(a[k].dev, b[k].dev);
    }
};

QTEST_APPLESS_MAIN(TstOadevReference)
#include "tst_oadev_reference.moc"
