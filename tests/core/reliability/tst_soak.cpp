// Reliability: soak test. 200 consecutive EMDAV analyses of different synthetic
// recordings (lengths, seeds, noise mixes, estimators, methods and keep_imfs vary) in one
// process; resident memory is reported at the start, after a warm-up and at the end, and its
// growth after the warm-up must stay small (no per-run leak or unbounded cache).
#include <QElapsedTimer>
#include <QtTest>

#include <cmath>
#include <cstdio>

#include "gyroprint/emdav/emdav.hpp"
#include "process_memory.hpp"
#include "synthetic.hpp"

using gp::test::resident_kib;

class TestSoak : public QObject {
    Q_OBJECT

private slots:
    void twoHundredAnalyses() {
        const int runs = qEnvironmentVariableIntValue("GYROPRINT_SOAK_RUNS") > 0
                             ? qEnvironmentVariableIntValue("GYROPRINT_SOAK_RUNS")
                             : 200;
        const int warmup = 10;
        const long start = resident_kib();
        long after_warmup = start, peak = start;
        double checksum = 0;
        QElapsedTimer t;
        t.start();
        for (int i = 0; i < runs; ++i) {
            gp::test::SyntheticGyro g;
            g.rate_hz = 50 + 10 * (i % 7);
            g.N = 1e-4 * (1 + i % 5);
            g.K = (i % 3) ? 1e-6 * (i % 4) : 0;
            g.Q = (i % 4 == 0) ? 1e-6 : 0;
            g.bias = 1e-3 * (i % 2);
            const std::size_t n = 1500 + 97 * static_cast<std::size_t>(i % 23);
            const auto x = gp::test::synthesize_rate(g, n, 1000 + static_cast<std::uint64_t>(i));

            gp::EmdavSettings s;
            s.keep_imfs = (i % 2) == 0;
            s.estimator = (i % 3 == 0)   ? gp::Estimator::Oadev
                          : (i % 3 == 1) ? gp::Estimator::Adev
                                         : gp::Estimator::Mdev;
            s.noise_method = (i % 2) ? gp::NoiseMethod::Slope : gp::NoiseMethod::Fit;
            if (i % 25 == 0) {
                s.method = gp::EmdMethod::Eemd;
                s.ensemble.trials = 4;
            } else if (i % 25 == 12) {
                s.method = gp::EmdMethod::Ceemdan;
                s.ensemble.trials = 4;
            }
            auto r = gp::run_emdav(x, g.rate_hz, gp::RateUnit::RadPerSec, s);
            QVERIFY(!r.levels.empty());
            for (const auto& l : r.levels)
                for (const auto& p : l.curve) {
                    QVERIFY(std::isfinite(p.dev));
                    checksum += p.dev;
                }
            if (i + 1 == warmup) after_warmup = resident_kib();
            peak = std::max(peak, resident_kib());
        }
        const long end = resident_kib();
        qInfo(
            "soak: %d EMDAV runs in %lld ms; RSS start %ld KiB, after %d runs %ld KiB, end %ld "
            "KiB, peak %ld KiB "
            "(checksum %.6g)",
            runs, static_cast<long long>(t.elapsed()), start, warmup, after_warmup, end, peak,
            checksum);
        QVERIFY(start > 0 && end > 0);
#if defined(GYROPRINT_SANITIZE)
        // A sanitizer build cannot check the bound: ASan keeps freed blocks in its quarantine
        // (RSS grows by ~270 MB over the runs) and TSan adds shadow memory per touched page.
        // Leaks are what the bound stands for, and LeakSanitizer checks them exactly instead.
        qInfo(
            "soak: RSS growth bound not checked in a sanitizer build (grew by %ld KiB after "
            "warm-up)",
            end - after_warmup);
#else
        // Generous: the working set of one run is a few MiB; a leak of even one recording per
        // run (~20 KiB) over 190 runs would show as several MiB of steady growth.
        QVERIFY2(
            end - after_warmup < 32 * 1024,
            qPrintable(QStringLiteral("RSS grew by %1 KiB after warm-up").arg(end - after_warmup)));
#endif
    }
};

QTEST_APPLESS_MAIN(TestSoak)
#include "tst_soak.moc"
