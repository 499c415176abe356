// The total family and the Theo family: NIST SP 1065 published NBS14 values for MTOTDEV,
// TTOTDEV and HTOTDEV in both bias conventions, and exact theory for Thêo1 and TheoH
// (closed form on a quadratic phase, expectations on white and random-walk rate noise).
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "gyroprint/allan/confidence.hpp"
#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "allan/extended_estimators.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

using gp::test::nbs14_1000pt_freq;

double one_dev(std::span<const double> data, Estimator e, std::size_t m, DataKind kind, bool bias,
               double tau0 = 1.0) {
    DeviationOptions o;
    o.estimator = e;
    o.kind = kind;
    o.tau0 = tau0;
    o.bias_correction = bias;
    const auto pts = compute_deviation(data, {m}, o);
    if (pts.size() != 1) return std::nan("");
    return pts[0].dev;
}

// Thêo1 straight from its SP 1065 definition (O(N m) double loop), for reference.
double theo1_direct(const std::vector<double>& x, std::size_t m, double tau0) {
    const std::size_t N = x.size(), h = m / 2;
    long double s = 0;
    for (std::size_t i = 0; i + m < N; ++i)
        for (std::size_t d = 0; d < h; ++d) {
            const long double t = (x[i] - x[i + h - d]) + (x[i + m] - x[i + h + d]);
            s += t * t / static_cast<long double>(h - d);
        }
    const double tau = m * tau0;
    return static_cast<double>(s / (0.75L * (N - m) * tau * tau));
}

double oavar_direct(const std::vector<double>& x, std::size_t m, double tau0) {
    long double s = 0;
    const std::size_t n = x.size() - 2 * m;
    for (std::size_t i = 0; i < n; ++i) {
        const long double t = x[i + 2 * m] - 2.0L * x[i + m] + x[i];
        s += t * t;
    }
    const double tau = m * tau0;
    return static_cast<double>(s / (2.0L * n * tau * tau));
}

std::vector<double> random_walk(std::size_t n, std::uint64_t seed) {
    auto y = test::white_noise(n, seed);
    for (std::size_t i = 1; i < n; ++i) y[i] += y[i - 1];
    return y;
}

// SP 1065 bias factors for white FM (the NBS14 data are uniform white noise, identified
// as alpha = 0 at every published tau).
constexpr double kMtotBiasWhiteFm = 0.73;
constexpr double kHtotBiasWhiteFm = 1 - 0.005;

}   // namespace

class TstTotalTheo : public QObject {
    Q_OBJECT
private slots:
    void published_totals_data() {
        QTest::addColumn<QString>("estimator");
        QTest::addColumn<int>("m");
        QTest::addColumn<double>("published");
        QTest::addColumn<bool>("as_phase");
        std::ifstream in(GYROPRINT_REFERENCE_DIR "/nbs14-total-published.csv");
        QVERIFY2(in.good(), "cannot open nbs14-total-published.csv");
        std::string line;
        std::getline(in, line);
        int rows = 0;
        while (std::getline(in, line)) {
            if (line.empty()) continue;
            std::stringstream ss(line);
            std::string f[7];
            for (auto& v : f) std::getline(ss, v, ',');
            for (bool as_phase : {true, false}) {
                const std::string name =
                    f[3] + "/m=" + f[4] + (as_phase ? "/phase-in" : "/freq-in");
                QTest::newRow(name.c_str()) << QString::fromStdString(f[3]) << std::stoi(f[4])
                                            << std::stod(f[5]) << as_phase;
            }
            ++rows;
        }
        QCOMPARE(rows, 9);
    }
    // The published values are the bias-corrected ones (white FM factor), except htotdev at
    // m = 1, which is the plain overlapping Hadamard deviation in either convention. The
    // default output is uncorrected: published * sqrt(bias).
    void published_totals() {
        QFETCH(QString, estimator);
        QFETCH(int, m);
        QFETCH(double, published);
        QFETCH(bool, as_phase);
        const auto y = nbs14_1000pt_freq();
        const auto x = rate_to_phase(y, 1.0);
        const auto e = *parse_estimator(estimator.toStdString());
        const std::span<const double> data =
            as_phase ? std::span<const double>(x) : std::span<const double>(y);
        const DataKind kind = as_phase ? DataKind::Angle : DataKind::Rate;
        const double corrected = one_dev(data, e, m, kind, true);
        const double plain = one_dev(data, e, m, kind, false);
        const double bias =
            e == Estimator::Htotdev ? (m == 1 ? 1.0 : kHtotBiasWhiteFm) : kMtotBiasWhiteFm;
        QVERIFY2(
            std::fabs(corrected / published - 1) < 1e-6,
            qPrintable(
                QString("corrected %1 published %2").arg(corrected, 0, 'g', 10).arg(published)));
        QVERIFY2(std::fabs(plain / (published * std::sqrt(bias)) - 1) < 1e-6,
                 qPrintable(QString("plain %1 expected %2")
                                .arg(plain, 0, 'g', 10)
                                .arg(published * std::sqrt(bias))));
    }

    // The O(N)-per-tau sums of products against the term-by-term sum, on white and random-
    // walk phase (large, strongly correlated values: the cancellation case), over every range
    // shape (m below and above the block, a single window, a partial last block).
    void fast_equals_direct() {
        const auto w = test::white_noise(20000, 21);
        std::vector<double> rw = w;
        for (std::size_t i = 1; i < rw.size(); ++i) rw[i] += rw[i - 1];
        QStringList fails;
        std::vector<double> rrw = rw;
        for (std::size_t i = 1; i < rrw.size(); ++i) rrw[i] += rrw[i - 1];
        // a biased gyro's angle with rate random walk: large, steep values
        std::vector<double> gyro = rrw;
        for (std::size_t i = 0; i < gyro.size(); ++i) gyro[i] += 500.0 * double(i) + 1e6;
        for (const std::vector<double>* v : {&w, static_cast<const std::vector<double>*>(&rw),
                                             static_cast<const std::vector<double>*>(&rrw),
                                             static_cast<const std::vector<double>*>(&gyro)}) {
            for (std::size_t m : {1u, 2u, 3u, 5u, 16u, 17u, 100u, 1365u, 2000u, 6666u}) {
                const long double a = detail::total_mean_square_direct(*v, m);
                const long double b = detail::total_mean_square_fast(*v, m);
                if (!(std::fabs(static_cast<double>(b / a) - 1) < 1e-9))
                    fails << QString("m=%1 direct %2 fast %3")
                                 .arg(m)
                                 .arg(double(a), 0, 'g', 15)
                                 .arg(double(b), 0, 'g', 15);
            }
        }
        QVERIFY2(fails.isEmpty(), qPrintable(fails.join("; ")));
        const std::vector<double> small(w.begin(), w.begin() + 30);
        QVERIFY(std::fabs(double(detail::total_mean_square_fast(small, 10) /
                                 detail::total_mean_square_direct(small, 10)) -
                          1) < 1e-12);
    }

    void ttot_is_scaled_mtot() {
        const auto y = nbs14_1000pt_freq();
        for (std::size_t m : {1u, 3u, 7u, 50u, 333u}) {
            const double tau0 = 0.01;
            const double mt = one_dev(y, Estimator::Mtotdev, m, DataKind::Rate, false, tau0);
            const double tt = one_dev(y, Estimator::Ttotdev, m, DataKind::Rate, false, tau0);
            QVERIFY(std::fabs(tt / (mt * m * tau0 / std::sqrt(3.0)) - 1) < 1e-12);
        }
    }

    void grids_and_terms() {
        const std::size_t N = 1001;   // phase points
        QCOMPARE(max_averaging_factor(Estimator::Mtotdev, N), std::size_t{333});
        QCOMPARE(max_averaging_factor(Estimator::Htotdev, N), std::size_t{333});
        QCOMPARE(max_averaging_factor(Estimator::Theo1, N), std::size_t{1000});
        QCOMPARE(max_averaging_factor(Estimator::Theo1, 1000), std::size_t{998});
        QCOMPARE(number_of_terms(Estimator::Mtotdev, 333, N), std::size_t{3});
        QCOMPARE(number_of_terms(Estimator::Htotdev, 333, N), std::size_t{2});
        QCOMPARE(number_of_terms(Estimator::Theo1, 3, N), std::size_t{0});
        QCOMPARE(number_of_terms(Estimator::Theo1, 1000, N), std::size_t{1});
        // theoh: oadev for m < 100, Theo for even m >= 134 (0.75 m >= 100), nothing between
        QCOMPARE(number_of_terms(Estimator::Theoh, 99, N), N - 198);
        QCOMPARE(number_of_terms(Estimator::Theoh, 100, N), std::size_t{0});
        QCOMPARE(number_of_terms(Estimator::Theoh, 132, N), std::size_t{0});
        QCOMPARE(number_of_terms(Estimator::Theoh, 134, N), N - 134);
        QCOMPARE(number_of_terms(Estimator::Theoh, 135, N), std::size_t{0});
        const auto y = nbs14_1000pt_freq();
        DeviationOptions o;
        o.estimator = Estimator::Theo1;
        const auto pts = compute_deviation(y, make_tau_grid(parse_tau_grid("all"), 1000), o);
        QCOMPARE(pts.size(), std::size_t{500});
        for (const auto& p : pts) {
            QVERIFY(p.m % 2 == 0);
            QCOMPARE(p.tau,
                     double(p.m));   // listed at m tau0 (the Allan-equivalent tau is 0.75 of it)
            QCOMPARE(p.n, N - p.m);
        }
        QCOMPARE(pts.back().tau, 1000.0);   // Allan-equivalent 750 s: 75 % of the 1000 s record
        for (Estimator e : {Estimator::Mtotdev, Estimator::Ttotdev, Estimator::Htotdev,
                            Estimator::Theo1, Estimator::Theoh}) {
            QCOMPARE(*parse_estimator(estimator_name(e)), e);
            QVERIFY(
                compute_deviation(std::vector<double>{1.0}, {1, 2}, DeviationOptions{e}).empty());
        }
    }

    // On a quadratic phase x_i = c i^2 (linear rate drift) every Thêo1 term is
    // c (m^2/2 - 2 d^2), independent of i: Theo1 = sum_d c^2 (m^2/2 - 2d^2)^2 / (m/2 - d)
    // / (0.75 m^2 tau0^2), whatever N. A frequency offset and phase offset change nothing.
    void theo1_quadratic_phase_closed_form() {
        const double c = 3e-3, tau0 = 0.5;
        const std::size_t N = 5000;
        std::vector<double> x(N);
        for (std::size_t i = 0; i < N; ++i)
            x[i] = c * double(i) * double(i) + 40.0 + 0.25 * double(i);
        for (std::size_t m : {2u, 10u, 64u, 1000u, 4998u}) {
            long double s = 0;
            const long double h = m / 2.0L;
            for (std::size_t d = 0; d < m / 2; ++d) {
                const long double t = c * (m * (long double)m / 2 - 2.0L * d * d);
                s += t * t / (h - d);
            }
            const double expected = static_cast<double>(s / (0.75L * m * m * tau0 * tau0));
            const double got = one_dev(x, Estimator::Theo1, m, DataKind::Angle, false, tau0);
            QVERIFY2(
                std::fabs(got * got / expected - 1) < 1e-9,
                qPrintable(QString("m=%1 got %2 expected %3").arg(m).arg(got * got).arg(expected)));
        }
    }

    void theo1_matches_definition() {
        auto y = test::white_noise(700, 11);
        const auto x = rate_to_phase(y, 0.2);
        for (std::size_t m : {2u, 4u, 22u, 100u, 698u, 700u}) {
            const double got = one_dev(y, Estimator::Theo1, m, DataKind::Rate, false, 0.2);
            const double want = std::sqrt(theo1_direct(x, m, 0.2));
            QVERIFY2(std::fabs(got / want - 1) < 1e-10,
                     qPrintable(QString("m=%1 %2 vs %3").arg(m).arg(got).arg(want)));
        }
    }

    // White rate noise sigma: E[Theo1(m)] = sigma^2 / (0.75 m) = Avar(0.75 m tau0) exactly
    // (each bracket is two disjoint sums of m/2 - d samples). 64 records of 4000 samples:
    // the mean is within 2-7 % (edf per record >= 106), a 0.75 or m/2 slip is 25 %+.
    void theo1_white_fm_expectation() {
        const std::size_t n = 4000;
        for (std::size_t m : {10u, 40u, 200u}) {
            double mean = 0;
            const int runs = 64;
            for (int r = 0; r < runs; ++r) {
                const auto y = test::white_noise(n, 100 + r);
                const double d = one_dev(y, Estimator::Theo1, m, DataKind::Rate, false);
                mean += d * d / runs;
            }
            const double expected = 1.0 / (0.75 * m);
            const double edf = greenhall_edf(Estimator::Theo1, 0, m, n + 1);
            const double tol = 4 * std::sqrt(2 / (edf * runs));
            QVERIFY2(std::fabs(mean / expected - 1) < tol,
                     qPrintable(QString("m=%1 mean %2 expected %3 tol %4")
                                    .arg(m)
                                    .arg(mean)
                                    .arg(expected)
                                    .arg(tol)));
            QVERIFY(tol < 0.08);
        }
    }

    // TheoH: the oadev rows are oadev; the Theo rows are Thêo1 times the mean of
    // Avar(9+3i)/Theo1(12+4i), i = 0..floor(0.1 N/3 - 3) (N = 1001: i = 0..30, all terms).
    void theoh_definition() {
        const auto y = test::white_noise(1000, 5);
        const auto x = rate_to_phase(y, 1.0);
        long double ratio = 0;
        for (int i = 0; i <= 30; ++i)
            ratio += oavar_direct(x, 9 + 3 * i, 1.0) / theo1_direct(x, 12 + 4 * i, 1.0);
        ratio /= 31;
        DeviationOptions o;
        o.estimator = Estimator::Theoh;
        const auto pts = compute_deviation(y, make_tau_grid(parse_tau_grid("octave"), 1000), o);
        QCOMPARE(pts.size(), std::size_t{9});   // 1..64 oadev, 256 and 512 Theo
        for (const auto& p : pts) {
            if (p.m < 100) {
                QCOMPARE(p.tau, double(p.m));
                QVERIFY(std::fabs(p.dev * p.dev / oavar_direct(x, p.m, 1.0) - 1) < 1e-10);
            } else {
                QCOMPARE(p.tau, 0.75 * p.m);
                const double want = static_cast<double>(theo1_direct(x, p.m, 1.0) * ratio);
                QVERIFY2(std::fabs(p.dev * p.dev / want - 1) < 1e-10,
                         qPrintable(QString("m=%1").arg(p.m)));
            }
        }
    }

    // Random-walk rate (steps sigma = 1): Avar(m) = (2 m^2 + 1) / (6 m). Thêo1 alone reads
    // ~2.7x low there; TheoH and Thêo1 with --bias-correction must land on Avar.
    void theoh_removes_random_walk_bias() {
        const std::size_t n = 3000;
        const int runs = 24;
        const std::size_t m = 1024;   // Theo row: effective m 768 > 10 % of the record
        double theo = 0, theoh = 0, corrected = 0;
        for (int r = 0; r < runs; ++r) {
            const auto y = random_walk(n, 500 + r);
            auto sq = [](double d) { return d * d; };
            theo += sq(one_dev(y, Estimator::Theo1, m, DataKind::Rate, false)) / runs;
            theoh += sq(one_dev(y, Estimator::Theoh, m, DataKind::Rate, false)) / runs;
            corrected += sq(one_dev(y, Estimator::Theo1, m, DataKind::Rate, true)) / runs;
        }
        const double me = 0.75 * m, avar = (2 * me * me + 1) / (6 * me);
        QVERIFY2(theo / avar < 0.5, qPrintable(QString("theo1 %1 avar %2").arg(theo).arg(avar)));
        QVERIFY2(std::fabs(theoh / avar - 1) < 0.25,
                 qPrintable(QString("theoh %1 avar %2").arg(theoh).arg(avar)));
        QVERIFY2(std::fabs(corrected / avar - 1) < 0.25,
                 qPrintable(QString("corrected %1 avar %2").arg(corrected).arg(avar)));
    }

    void independent_of_thread_count() {
        const auto y = test::white_noise(20000, 9);
        const auto ms = make_tau_grid(parse_tau_grid("octave"), 20000);
        for (Estimator e :
             {Estimator::Mtotdev, Estimator::Htotdev, Estimator::Theo1, Estimator::Theoh}) {
            DeviationOptions o;
            o.estimator = e;
            std::vector<DeviationPoint> one, many;
            {
                tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
                one = compute_deviation(y, ms, o);
            }
            many = compute_deviation(y, ms, o);
            QCOMPARE(one.size(), many.size());
            for (std::size_t k = 0; k < one.size(); ++k) QCOMPARE(one[k].dev, many[k].dev);
        }
    }

    void edfs() {
        const std::size_t N = 1001;
        // MTOT: b N/m - c (white FM 1.10, 1.20), TTOT the same
        QVERIFY(std::fabs(greenhall_edf(Estimator::Mtotdev, 0, 10, N) - (1.10 * 100.1 - 1.20)) <
                1e-9);
        QCOMPARE(greenhall_edf(Estimator::Ttotdev, -2, 10, N),
                 greenhall_edf(Estimator::Mtotdev, -2, 10, N));
        // HTOT below m = 16 is ohdev's; from 16 (N/m)/(b0 + b1 m/N), e.g. RWFM 0.938, 1.696
        QCOMPARE(greenhall_edf(Estimator::Htotdev, 0, 8, N),
                 greenhall_edf(Estimator::Ohdev, 0, 8, N));
        QVERIFY(std::fabs(greenhall_edf(Estimator::Htotdev, -2, 20, N) -
                          50.05 / (0.938 + 1.696 / 50.05)) < 1e-9);
        // Theo1 white FM: ((4.1 N + 0.8)/r - (3.1 N + 6.5)/N) r^1.5/(r^1.5 + 5.2), r = 0.75 m
        const double r = 75, Nd = 1001;
        const double want = ((4.1 * Nd + 0.8) / r - (3.1 * Nd + 6.5) / Nd) * std::pow(r, 1.5) /
                            (std::pow(r, 1.5) + 5.2);
        QVERIFY(std::fabs(greenhall_edf(Estimator::Theo1, 0, 100, N) - want) < 1e-9);
        // theoh: oadev's EDF on its oadev rows, Theo1's beyond
        QCOMPARE(greenhall_edf(Estimator::Theoh, 0, 50, N),
                 greenhall_edf(Estimator::Oadev, 0, 50, N));
        QCOMPARE(greenhall_edf(Estimator::Theoh, 0, 200, N),
                 greenhall_edf(Estimator::Theo1, 0, 200, N));
        // every new estimator gives finite, ordered bounds with --ci
        const auto y = test::white_noise(4000, 3);
        for (Estimator e : {Estimator::Mtotdev, Estimator::Ttotdev, Estimator::Htotdev,
                            Estimator::Theo1, Estimator::Theoh}) {
            DeviationOptions o;
            o.estimator = e;
            o.confidence = true;
            const auto pts = compute_deviation(y, make_tau_grid(parse_tau_grid("octave"), 4000), o);
            QVERIFY(!pts.empty());
            for (const auto& p : pts) {
                QVERIFY2(p.edf > 0 && p.dev_lo < p.dev && p.dev < p.dev_hi,
                         qPrintable(QString("%1 m=%2 edf %3")
                                        .arg(QString::fromUtf8(estimator_name(e).data()))
                                        .arg(p.m)
                                        .arg(p.edf)));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TstTotalTheo)
#include "tst_total_theo.moc"
