// Timestamp checks: monotonicity, duplicates, gaps (error or interpolation), jitter.
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/timestamp_check.hpp"
#include "io_test_util.hpp"

using namespace gp;
using iotest::write_file;

class TstTimestamps : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    std::string file(const std::string& name, const std::string& content) {
        return write_file(dir, name, content);
    }

private slots:
    void regular() {
        std::vector<double> t{0, 0.1, 0.2, 0.3, 0.4}, x{1, 2, 3, 4, 5};
// GCC 12 reports a false -Wrestrict inside libstdc++'s `"literal" + std::string&&` when it is
// inlined here at -O3 (a known GCC 12 bug); the concatenation is ordinary and correct.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
        TimingReport r =
            check_timestamps(t, {&x}, {}, [](std::size_t i) { return "s" + std::to_string(i); });
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif
        QVERIFY(r.has_time_column);
        QVERIFY(std::abs(r.median_dt_s - 0.1) < 1e-12);
        QVERIFY(r.jitter_rms_s < 1e-12);
        QCOMPARE(r.gaps_filled, std::size_t(0));
        QVERIFY(r.warnings.empty());
        QCOMPARE(median_interval({0, 1, 3, 6}), 2.0);
        QCOMPARE(median_interval({0, 1, 3, 6, 10}), 2.5);
    }

    void nonMonotonicNamesLine() {
        auto p = file("m.csv", "t,x\n0,1\n0.1,2\n0.05,3\n0.2,4\n");
        EXPECT_INPUT_ERROR(read_text_recording(p), "m.csv:4", "timestamp goes backwards");
    }

    void duplicateNamesLine() {
        auto p = file("d.csv", "# c\nt,x\n0,1\n0.1,2\n\n0.1,3\n0.2,4\n");
        EXPECT_INPUT_ERROR(read_text_recording(p), "d.csv:6", "duplicated timestamp");
    }

    void gapIsError() {
        auto p = file("g.csv", "time [ms],x\n0,0\n10,1\n20,2\n50,5\n60,6\n70,7\n");
        std::string msg =
            iotest::expect_input_error([&] { read_text_recording(p); }, "g.csv:5", "gap of 30 ms");
        QVERIFY(!msg.empty());
        QVERIFY2(msg.find("2 missing samples") != std::string::npos, msg.c_str());
    }

    void gapInterpolated() {
        auto p =
            file("gi.csv", "time [ms],x,y\n0,0,0\n10,1,-1\n20,2,-2\n50,5,-5\n60,6,-6\n70,7,-7\n");
        ReadOptions o;
        o.gaps = GapPolicy::Interpolate;
        Recording r = read_text_recording(p, o);
        QCOMPARE(r.samples(), std::size_t(8));
        QCOMPARE(r.timing.gaps_filled, std::size_t(2));
        std::vector<double> want{0, 1, 2, 3, 4, 5, 6, 7};
        for (std::size_t i = 0; i < want.size(); ++i) {
            QVERIFY(std::abs(r.channels[0].samples[i] - want[i]) < 1e-12);
            QVERIFY(std::abs(r.channels[1].samples[i] + want[i]) < 1e-12);
        }
        QVERIFY(std::abs(r.sample_rate_hz - 100) < 1e-9);
        QCOMPARE(r.timing.warnings.size(), std::size_t(1));
        QVERIFY2(r.timing.warnings[0].find("gi.csv:5") != std::string::npos,
                 r.timing.warnings[0].c_str());
        QVERIFY(r.timing.warnings[0].find("2 linearly interpolated samples") != std::string::npos);
    }

    void jitterWarning() {
        // dt alternates 0.9 / 1.1 ms (10 of each, median 1 ms): 10% jitter.
        std::string c = "time [ms],x\n";
        double t = 0;
        for (int i = 0; i < 21; ++i) {
            c += std::to_string(t) + "," + std::to_string(i) + "\n";
            t += (i % 2) ? 1.1 : 0.9;
        }
        Recording r = read_text_recording(file("j.csv", c));
        QVERIFY(std::abs(r.timing.jitter_rms_s - 1e-4) < 1e-9);
        QCOMPARE(r.timing.warnings.size(), std::size_t(1));
        QVERIFY(r.timing.warnings[0].find("jitter") != std::string::npos);
        // Small jitter (0.1%) passes without warning.
        c = "time [ms],x\n";
        t = 0;
        for (int i = 0; i < 20; ++i) {
            c += std::to_string(t) + "," + std::to_string(i) + "\n";
            t += (i % 2) ? 1.001 : 0.999;
        }
        r = read_text_recording(file("j2.csv", c));
        QVERIFY(r.timing.warnings.empty());
        QVERIFY(r.timing.jitter_rms_s > 0);
    }

    void tooFew() {
        std::vector<double> t{0}, x{1};
        QVERIFY_THROWS_EXCEPTION(InputError, check_timestamps(t, {&x}, {}, [](std::size_t) {
                                     return std::string("w");
                                 }));
    }
};

QTEST_APPLESS_MAIN(TstTimestamps)
#include "tst_timestamps.moc"
