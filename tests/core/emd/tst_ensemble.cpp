// EEMD / CEEMDAN: determinism across thread counts, reproducibility by seed, completeness.
// TBB before Qt: Qt's `emit` macro breaks oneTBB's profiling header.
#include <tbb/task_arena.h>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

#include "gyroprint/emd/emd.hpp"
#include "synthetic.hpp"

namespace {

std::vector<double> signal(std::size_t n) {
    auto x = gp::test::white_noise(n, 21);
    for (std::size_t t = 0; t < n; ++t)
        x[t] = 0.5 * x[t] + std::sin(2 * std::numbers::pi * double(t) / 50.0);
    return x;
}

gp::EmdSettings fast_settings() {
    gp::EmdSettings s;
    s.rule = gp::StopRule::FixedSifts;
    s.fixed_sifts = 8;
    return s;
}

bool identical(const gp::Decomposition& a, const gp::Decomposition& b) {
    if (a.imf_count() != b.imf_count() || a.imfs != b.imfs || a.residue != b.residue) return false;
    for (std::size_t k = 0; k < a.info.size(); ++k)
        if (a.info[k].sifts != b.info[k].sifts || a.info[k].extrema != b.info[k].extrema)
            return false;
    return true;
}

using Method = gp::Decomposition (*)(std::span<const double>, const gp::EmdSettings&,
                                     const gp::EnsembleSettings&, const gp::Progress*);

gp::Decomposition run_in_arena(int threads, Method m, const std::vector<double>& x,
                               const gp::EmdSettings& s, const gp::EnsembleSettings& e) {
    tbb::task_arena arena(threads);
    gp::Decomposition d;
    arena.execute([&] { d = m(x, s, e, nullptr); });
    return d;
}

}   // namespace

class TstEnsemble : public QObject {
    Q_OBJECT
private slots:
    void sameForAnyThreadCount_data();
    void sameForAnyThreadCount();
    void seedReproducible();
    void ceemdanComplete();
    void eemdApproximatelyComplete();
    void eemdSeparatesTone();
    void cancellation();
};

void TstEnsemble::sameForAnyThreadCount_data() {
    QTest::addColumn<int>("method");
    QTest::newRow("eemd") << 0;
    QTest::newRow("ceemdan") << 1;
}

void TstEnsemble::sameForAnyThreadCount() {
    QFETCH(int, method);
    const Method m = method == 0 ? &gp::eemd : &gp::ceemdan;
    const auto x = signal(3000);
    gp::EnsembleSettings e;
    e.trials = 12;
    e.seed = 777;
    for (const auto& s : {fast_settings(), gp::EmdSettings{}}) {
        const auto d1 = run_in_arena(1, m, x, s, e);
        const auto d2 = run_in_arena(2, m, x, s, e);
        const auto d4 = run_in_arena(4, m, x, s, e);
        QVERIFY(d1.imf_count() >= 5);
        QVERIFY(identical(d1, d2));
        QVERIFY(identical(d1, d4));
    }
}

void TstEnsemble::seedReproducible() {
    const auto x = signal(2000);
    gp::EnsembleSettings e;
    e.trials = 8;
    for (Method m : {Method(&gp::eemd), Method(&gp::ceemdan)}) {
        const auto a = m(x, fast_settings(), e, nullptr);
        const auto b = m(x, fast_settings(), e, nullptr);
        QVERIFY(identical(a, b));
        auto e2 = e;
        e2.seed = e.seed + 1;
        const auto c = m(x, fast_settings(), e2, nullptr);
        QVERIFY(!identical(a, c));
    }
}

void TstEnsemble::ceemdanComplete() {
    const auto x = signal(4000);
    gp::EnsembleSettings e;
    e.trials = 10;
    const auto d = gp::ceemdan(x, gp::EmdSettings{}, e, nullptr);
    QVERIFY(d.imf_count() >= 5);
    double scale = 0, err = 0;
    for (double v : x) scale = std::max(scale, std::fabs(v));
    for (std::size_t t = 0; t < x.size(); ++t) {
        double s = d.residue[t];
        for (const auto& imf : d.imfs) s += imf[t];
        err = std::max(err, std::fabs(s - x[t]));
    }
    QVERIFY2(err < 1e-12 * scale, qPrintable(QString::number(err / scale)));
}

void TstEnsemble::eemdApproximatelyComplete() {
    // sum(IMFs) + residue = x + mean of the trial noises, whose std is amp * std(x) / sqrt(T).
    const auto x = signal(4000);
    gp::EnsembleSettings e;
    e.trials = 16;
    e.noise_amplitude = 0.2;
    const auto d = gp::eemd(x, fast_settings(), e, nullptr);
    double mean = 0, var = 0, ss = 0;
    for (double v : x) mean += v;
    mean /= double(x.size());
    for (double v : x) var += (v - mean) * (v - mean);
    var /= double(x.size());
    for (std::size_t t = 0; t < x.size(); ++t) {
        double s = d.residue[t];
        for (const auto& imf : d.imfs) s += imf[t];
        ss += (s - x[t]) * (s - x[t]);
    }
    const double rms = std::sqrt(ss / double(x.size()));
    const double expect = e.noise_amplitude * std::sqrt(var) / std::sqrt(double(e.trials));
    QVERIFY2(rms > 0.7 * expect && rms < 1.3 * expect,
             qPrintable(QString("%1 vs %2").arg(rms).arg(expect)));
}

void TstEnsemble::eemdSeparatesTone() {
    // A 50-sample sine under white noise lands in one IMF (or two neighbouring ones).
    const std::size_t n = 4000;
    const auto x = signal(n);
    gp::EnsembleSettings e;
    e.trials = 20;
    const auto d = gp::eemd(x, gp::EmdSettings{}, e, nullptr);
    double best = 0;
    for (std::size_t k = 0; k + 1 < d.imf_count(); ++k) {
        double sab = 0, saa = 0, sbb = 0;
        for (std::size_t t = n / 10; t < n - n / 10; ++t) {
            const double a = d.imfs[k][t] + d.imfs[k + 1][t];
            const double b = std::sin(2 * std::numbers::pi * double(t) / 50.0);
            sab += a * b, saa += a * a, sbb += b * b;
        }
        best = std::max(best, sab / std::sqrt(saa * sbb));
    }
    QVERIFY2(best > 0.95, qPrintable(QString::number(best)));
}

void TstEnsemble::cancellation() {
    const auto x = signal(5000);
    gp::CancelToken token;
    token.cancel();
    gp::Progress p;
    p.cancel = &token;
    gp::EnsembleSettings e;
    e.trials = 8;
    QVERIFY_THROWS_EXCEPTION(gp::Cancelled, gp::eemd(x, gp::EmdSettings{}, e, &p));
    QVERIFY_THROWS_EXCEPTION(gp::Cancelled, gp::ceemdan(x, gp::EmdSettings{}, e, &p));
    // Cancel after the first reported trial.
    gp::CancelToken t2;
    gp::Progress p2;
    p2.cancel = &t2;
    p2.report = [&](std::string_view, double f) {
        if (f > 0) t2.cancel();
    };
    QVERIFY_THROWS_EXCEPTION(gp::Cancelled, gp::eemd(x, gp::EmdSettings{}, e, &p2));
}

QTEST_APPLESS_MAIN(TstEnsemble)
#include "tst_ensemble.moc"
