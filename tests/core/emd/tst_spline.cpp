// Cubic spline envelopes: exactness properties independent of the implementation.
#include <QtTest>

#include <cmath>
#include <random>
#include <vector>

#include "gyroprint/emd/extrema.hpp"
#include "gyroprint/emd/spline.hpp"

class TstSpline : public QObject {
    Q_OBJECT
private slots:
    void naturalReproducesLinear();
    void naturalThreeKnotClosedForm();
    void notAKnotReproducesCubic();
    void notAKnotThreeKnotsIsParabola();
    void twoKnotsIsLine();
    void rejectsNonIncreasingKnots();
    void extremaPlateauAndZeroCrossings();
};

void TstSpline::naturalReproducesLinear() {
    // A line has zero second derivative everywhere, so the natural conditions hold exactly.
    std::vector<double> kx{-3.5, 0.0, 1.0, 4.25, 9.0, 10.5, 17.0, 31.0, 40.0};
    std::vector<double> ky;
    for (double x : kx) ky.push_back(2.5 - 0.75 * x);
    std::vector<double> out(38);
    gp::SplineWorkspace w;
    gp::cubic_spline_eval(kx, ky, gp::SplineKind::Natural, out, w);
    for (std::size_t t = 0; t < out.size(); ++t)
        QVERIFY(std::fabs(out[t] - (2.5 - 0.75 * double(t))) < 1e-12);
}

void TstSpline::naturalThreeKnotClosedForm() {
    // Knots (0,0), (h,1), (2h,0). By hand: S'' is 0 at both ends and -3/h^2 at the middle, so on
    // [0,h] S(s) = 3s/(2h) - s^3/(2h^3), and S is symmetric about h.
    const double h = 10;
    std::vector<double> kx{0, h, 2 * h}, ky{0, 1, 0};
    std::vector<double> out(21);
    gp::SplineWorkspace w;
    gp::cubic_spline_eval(kx, ky, gp::SplineKind::Natural, out, w);
    for (int t = 0; t <= 20; ++t) {
        const double s = t <= 10 ? t : 20 - t;
        const double expect = 1.5 * s / h - 0.5 * s * s * s / (h * h * h);
        QVERIFY2(std::fabs(out[std::size_t(t)] - expect) < 1e-13, qPrintable(QString::number(t)));
    }
}

void TstSpline::notAKnotReproducesCubic() {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-2, 2), gap(0.3, 7.0);
    gp::SplineWorkspace w;   // reused across sizes on purpose
    for (int m = 4; m <= 40; m += 3) {
        const double a = u(rng), b = u(rng), c = u(rng), d = u(rng) * 0.01;
        auto p = [&](double x) { return a + x * (b + x * (c + x * d)); };
        std::vector<double> kx{-gap(rng)}, ky;
        for (int i = 1; i < m; ++i) kx.push_back(kx.back() + gap(rng));
        for (double x : kx) ky.push_back(p(x));
        const auto n = static_cast<std::size_t>(std::floor(kx.back())) + 1;
        std::vector<double> out(n);
        gp::cubic_spline_eval(kx, ky, gp::SplineKind::NotAKnot, out, w);
        double scale = 0;
        for (std::size_t t = 0; t < n; ++t) scale = std::max(scale, std::fabs(p(double(t))));
        for (std::size_t t = 0; t < n; ++t)
            QVERIFY2(std::fabs(out[t] - p(double(t))) <= 1e-10 * (1 + scale),
                     qPrintable(QString("m=%1 t=%2").arg(m).arg(t)));
    }
}

void TstSpline::notAKnotThreeKnotsIsParabola() {
    auto p = [](double x) { return 1.0 - 0.3 * x + 0.05 * x * x; };
    std::vector<double> kx{0.0, 2.5, 9.0}, ky{p(0.0), p(2.5), p(9.0)};
    std::vector<double> out(12);
    gp::SplineWorkspace w;
    gp::cubic_spline_eval(kx, ky, gp::SplineKind::NotAKnot, out, w);
    for (std::size_t t = 0; t < out.size(); ++t) QVERIFY(std::fabs(out[t] - p(double(t))) < 1e-12);
}

void TstSpline::twoKnotsIsLine() {
    std::vector<double> kx{1.0, 5.0}, ky{2.0, -6.0};
    std::vector<double> out(8);
    gp::SplineWorkspace w;
    for (auto kind : {gp::SplineKind::Natural, gp::SplineKind::NotAKnot}) {
        gp::cubic_spline_eval(kx, ky, kind, out, w);
        for (std::size_t t = 0; t < out.size(); ++t)
            QVERIFY(std::fabs(out[t] - (2.0 - 2.0 * (double(t) - 1.0))) < 1e-12);
    }
}

void TstSpline::rejectsNonIncreasingKnots() {
    std::vector<double> kx{0, 2, 2, 3}, ky{0, 1, 2, 3}, out(4);
    gp::SplineWorkspace w;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             gp::cubic_spline_eval(kx, ky, gp::SplineKind::Natural, out, w));
}

void TstSpline::extremaPlateauAndZeroCrossings() {
    //                     0  1  2  3  4  5   6   7  8  9
    std::vector<double> x{0, 1, 3, 3, 3, 1, -2, -2, 0, 4};
    std::vector<double> mp, mv, np, nv;
    gp::find_extrema(x, mp, mv, np, nv);
    QCOMPARE(mp.size(), std::size_t(1));
    QCOMPARE(mp[0], 3.0);   // plateau 2..4 counted once, at its middle
    QCOMPARE(mv[0], 3.0);
    QCOMPARE(np.size(), std::size_t(1));
    QCOMPARE(np[0], 6.5);   // plateau 6..7
    QCOMPARE(gp::count_extrema(x), std::size_t(2));
    // Signs: (0) + + + + + - - (0) + : crossings + -> - and - -> +, the zeros do not count.
    QCOMPARE(gp::count_zero_crossings(x), std::size_t(2));
    // Same counts from the branch-free path (no plateaus, no zeros).
    std::vector<double> y{1, 2, -1, 3, -4, 5, 6, -7};
    QCOMPARE(gp::count_extrema(y), std::size_t(5));
    QCOMPARE(gp::count_zero_crossings(y), std::size_t(5));
}

QTEST_APPLESS_MAIN(TstSpline)
#include "tst_spline.moc"
