// gp::emd against a plain, obviously-correct EMD written here (fixed sift count, natural
// cubic splines, mirrored end extrema, end sample as knot when beyond the nearest extremum):
// every IMF and the residue must agree bit for bit. Guards the optimized sift engine.
#include <QtTest>

#include <cmath>
#include <vector>

#include "gyroprint/emd/emd.hpp"
#include "synthetic.hpp"

using namespace gp;
using Vec = std::vector<double>;

namespace {

// Natural cubic spline through (X, Y), evaluated at t = 0..n-1: plain tridiagonal solve
// for the second derivatives, then for each t the piece [X[j], X[j+1]) with X[j+1] > t found
// by a linear search (the last piece beyond the knots).
Vec spline(const Vec& X, const Vec& Y, std::size_t n) {
    const std::size_t m = X.size();
    Vec M(m, 0.0);
    if (m > 2) {
        const std::size_t s = m - 2;
        Vec cp(s), dp(s);
        for (std::size_t r = 0; r < s; ++r) {
            const std::size_t i = r + 1;
            const double hl = X[i] - X[i - 1], hr = X[i + 1] - X[i];
            const double dl = (Y[i] - Y[i - 1]) / hl, dr = (Y[i + 1] - Y[i]) / hr;
            const double sub = hl, diag = 2.0 * (hl + hr), sup = hr, rhs = 6.0 * (dr - dl);
            if (r == 0) {
                cp[r] = sup / diag;
                dp[r] = rhs / diag;
            } else {
                const double den = diag - sub * cp[r - 1];
                cp[r] = sup / den;
                dp[r] = (rhs - sub * dp[r - 1]) / den;
            }
        }
        M[s] = dp[s - 1];
        for (std::size_t r = s - 1; r-- > 0;) M[r + 1] = dp[r] - cp[r] * M[r + 2];
    }
    Vec out(n);
    std::size_t j = 0;
    for (std::size_t t = 0; t < n; ++t) {
        while (j + 2 < m && !(double(t) < std::ceil(X[j + 1]))) ++j;
        const double h = X[j + 1] - X[j], m0 = M[j], m1 = M[j + 1];
        const double b = (Y[j + 1] - Y[j]) / h - h * (2.0 * m0 + m1) / 6.0;
        const double c = 0.5 * m0, d = (m1 - m0) / (6.0 * h);
        const double sx = double(t) - X[j];
        out[t] = Y[j] + sx * (b + sx * (c + sx * d));
    }
    return out;
}

// Knots of one envelope: strict interior extrema plus the boundary rule.
void knots(const Vec& h, bool upper, Vec& X, Vec& Y) {
    const std::size_t n = h.size();
    Vec px, py;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const bool ext =
            upper ? (h[i] > h[i - 1] && h[i] > h[i + 1]) : (h[i] < h[i - 1] && h[i] < h[i + 1]);
        if (ext) {
            px.push_back(double(i));
            py.push_back(h[i]);
        }
    }
    auto beyond = [upper](double s, double e) { return upper ? s > e : s < e; };
    const std::size_t mir = px.size() >= 2 ? 2 : 1;
    X.clear();
    Y.clear();
    for (std::size_t j = mir; j-- > 0;) {
        X.push_back(-px[j]);
        Y.push_back(py[j]);
    }
    if (beyond(h[0], py[0])) {
        X.push_back(0.0);
        Y.push_back(h[0]);
    }
    X.insert(X.end(), px.begin(), px.end());
    Y.insert(Y.end(), py.begin(), py.end());
    const double last = double(n - 1);
    if (beyond(h[n - 1], py.back())) {
        X.push_back(last);
        Y.push_back(h[n - 1]);
    }
    for (std::size_t j = 0; j < mir; ++j) {
        X.push_back(2.0 * last - px[px.size() - 1 - j]);
        Y.push_back(py[py.size() - 1 - j]);
    }
}

std::size_t count(const Vec& h, bool upper) {
    std::size_t c = 0;
    for (std::size_t i = 1; i + 1 < h.size(); ++i)
        c += upper ? (h[i] > h[i - 1] && h[i] > h[i + 1]) : (h[i] < h[i - 1] && h[i] < h[i + 1]);
    return c;
}

bool enough(const Vec& h) {
    const std::size_t a = count(h, true), b = count(h, false);
    return a >= 1 && b >= 1 && a + b >= 3;
}

// Plain EMD with `sifts` sifts per IMF (stops early when a sift leaves too few extrema).
std::vector<Vec> plain_emd(Vec r, int sifts, int max_imfs, Vec& residue) {
    std::vector<Vec> imfs;
    const std::size_t n = r.size();
    while (int(imfs.size()) < max_imfs && enough(r)) {
        Vec h = r, X, Y;
        for (int k = 0; k < sifts && enough(h); ++k) {
            knots(h, true, X, Y);
            const Vec up = spline(X, Y, n);
            knots(h, false, X, Y);
            const Vec lo = spline(X, Y, n);
            for (std::size_t t = 0; t < n; ++t) h[t] = h[t] - 0.5 * (up[t] + lo[t]);
        }
        for (std::size_t t = 0; t < n; ++t) r[t] -= h[t];
        imfs.push_back(h);
    }
    residue = r;
    return imfs;
}

}   // namespace

class TstEmdReference : public QObject {
    Q_OBJECT
private slots:
    void fixed_sifts_bit_identical_data() {
        QTest::addColumn<int>("signal");
        QTest::addColumn<int>("n");
        QTest::newRow("white 1000") << 0 << 1000;
        QTest::newRow("white 20000") << 0 << 20000;
        QTest::newRow("gyro 5000") << 1 << 5000;
        QTest::newRow("chirp+noise 4096") << 2 << 4096;
    }
    void fixed_sifts_bit_identical() {
        QFETCH(int, signal);
        QFETCH(int, n);
        Vec x;
        if (signal == 0) {
            x = test::white_noise(std::size_t(n), 17);
        } else if (signal == 1) {
            test::SyntheticGyro g;
            g.N = 1e-3;
            g.K = 1e-4;
            g.bias = 0.01;
            x = test::synthesize_rate(g, std::size_t(n), 3);
        } else {
            x = test::white_noise(std::size_t(n), 5);
            for (int t = 0; t < n; ++t)
                x[std::size_t(t)] = 0.1 * x[std::size_t(t)] + std::sin(1e-4 * t * t);
        }
        EmdSettings s;
        s.rule = StopRule::FixedSifts;
        s.fixed_sifts = 10;
        const Decomposition d = emd(x, s);
        Vec res;
        const auto ref = plain_emd(x, 10, default_max_imfs(x.size()), res);
        QCOMPARE(d.imf_count(), ref.size());
        for (std::size_t k = 0; k < ref.size(); ++k)
            for (std::size_t t = 0; t < x.size(); ++t)
                if (d.imfs[k][t] != ref[k][t])
                    QFAIL(qPrintable(QString("IMF %1 sample %2: %3 vs %4")
                                         .arg(k + 1)
                                         .arg(t)
                                         .arg(d.imfs[k][t], 0, 'g', 17)
                                         .arg(ref[k][t], 0, 'g', 17)));
        for (std::size_t t = 0; t < x.size(); ++t) QCOMPARE(d.residue[t], res[t]);
    }
};

QTEST_APPLESS_MAIN(TstEmdReference)
#include "tst_emd_reference.moc"
