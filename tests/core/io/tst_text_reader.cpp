// Text recordings: delimiters, headers, comments, units, columns and every rejection.
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include <sys/resource.h>
#include <random>

#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/sensor_columns.hpp"
#include "io_test_util.hpp"

using namespace gp;
using iotest::write_file;

class TstTextReader : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    std::string file(const std::string& name, const std::string& content) {
        return write_file(dir, name, content);
    }

    // Loads `p` on another thread, cancels once the reported progress reaches `at`, and returns
    // the milliseconds from cancel() to the end of the load; *cancelled: it threw Cancelled.
    static double cancel_load_at(const std::string& p, double at, bool* cancelled) {
        CancelToken tok;
        std::atomic<double> frac{0};
        Progress prog;
        prog.cancel = &tok;
        prog.report = [&](std::string_view, double f) { frac = f; };
        std::atomic<bool> done{false};
        *cancelled = false;
        std::thread reader([&] {
            try {
                read_recording(p, {}, &prog);
            } catch (const Cancelled&) { *cancelled = true; }
            done = true;
        });
        while (frac < at && !done) std::this_thread::sleep_for(std::chrono::microseconds(200));
        const auto t0 = std::chrono::steady_clock::now();
        tok.cancel();
        reader.join();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
            .count();
    }

private slots:
    void csvWithHeader() {
        auto p = file("a.csv", "time,x,y\n0,1,2\n0.01,3,4\n0.02,5,6\n");
        Recording r = read_text_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].name, std::string("x"));
        QCOMPARE(r.channels[1].name, std::string("y"));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{1, 3, 5}));
        QCOMPARE(r.channels[1].samples, (std::vector<double>{2, 4, 6}));
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerSec);
        QVERIFY(std::abs(r.sample_rate_hz - 100.0) < 1e-9);
        QVERIFY(r.timing.has_time_column);
        QCOMPARE(r.label, std::string("a"));
        QCOMPARE(r.source, p);
    }

    void delimiters_data() {
        QTest::addColumn<QString>("content");
        // One sample per second: the unit is in the header (a bare "t" of 0, 1, 2 could be ms).
        QTest::newRow("tsv") << "t [s]\tx\n0\t1.5\n1\t-2.5\n2\t3\n";
        QTest::newRow("semicolon") << "t [s];x\n0;1.5\n1;-2.5\n2;3\n";
        QTest::newRow("semicolon-decimal-comma") << "t [s];x\n0;1,5\n1;-2,5\n2;3\n";
        QTest::newRow("whitespace") << "t [s]   x\n0   1.5\n 1  -2.5\n2 \t 3\n";
        QTest::newRow("crlf-bom") << "\xEF\xBB\xBFt [s],x\r\n0,1.5\r\n1,-2.5\r\n2,3\r\n\r\n\r\n";
        QTest::newRow("comments")
            << "# recorded 2024\n// bench 3\nt [s],x\n0,1.5\n# mid comment\n1,-2.5\n\n2,3\n\n";
        QTest::newRow("plus-exponent") << "t [s],x\n0,+1.5e0\n1,-25E-1\n2,+3\n";
        QTest::newRow("spaces-around-cells") << "t [s] , x\n 0 , 1.5 \n1,-2.5\n2,3\n";
        QTest::newRow("quoted") << "\"t [s]\",\"x\"\n0,\"1.5\"\n1,-2.5\n2,3\n";
    }
    void delimiters() {
        QFETCH(QString, content);
        auto p = file("d.txt", content.toStdString());
        Recording r = read_text_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].name, std::string("x"));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{1.5, -2.5, 3}));
        QVERIFY(std::abs(r.sample_rate_hz - 1.0) < 1e-12);
    }

    void noHeaderOnePerLine() {
        const std::string p = std::string(GYROPRINT_TEST_DATA) + "/one_per_line.txt";
        // No time column and no rate in the comments: the rate must be given (no 1 Hz default).
        EXPECT_INPUT_ERROR(read_text_recording(p), "one_per_line.txt",
                           "no time column and states no sample rate");
        ReadOptions o;
        o.rate_hz = 200;
        o.unit = RateUnit::DegPerHour;
        o.label = "imu";
        Recording r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].name, std::string("column 1"));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{0.5, -0.25, 1.5e-3, 2}));
        QVERIFY(!r.timing.has_time_column);
        QCOMPARE(r.sample_rate_hz, 200.0);
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerHour);
        QCOMPARE(r.label, std::string("imu"));
    }

    void noHeaderThreeColumns() {
        auto p = file("n.csv", "1,2,3\n4,5,6\n");
        ReadOptions o;
        o.rate_hz = 10;
        Recording r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[2].name, std::string("column 3"));
        QCOMPARE(r.channels[2].samples, (std::vector<double>{3, 6}));
    }

    void eurocSample() {
        const std::string p = std::string(GYROPRINT_TEST_DATA) + "/euroc_imu0_sample.csv";
        Recording r = read_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(3));   // accelerometer columns skipped
        QCOMPARE(r.channels[0].name, std::string("w_RS_S_x"));
        QCOMPARE(r.channels[2].name, std::string("w_RS_S_z"));
        for (const auto& c : r.channels) QCOMPARE(c.unit, RateUnit::RadPerSec);
        QCOMPARE(r.channels[0].samples[0], -0.099134701513277898);
        QCOMPARE(r.channels[1].samples[5], 0.10983835427402393);
        QCOMPARE(r.samples(), std::size_t(6));
        QVERIFY(std::abs(r.sample_rate_hz - 200.0) < 0.01);
        QVERIFY(r.timing.has_time_column);
        QVERIFY(std::abs(r.timing.median_dt_s - 0.005) < 1e-7);   // 4999936 ns
        QVERIFY(r.timing.jitter_rms_s < 1e-6);
        // Accelerometer channel by name, unit overridden.
        ReadOptions o;
        o.columns = {"a_RS_S_z"};
        o.unit = RateUnit::DegPerSec;
        r = read_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].samples[0], -2.4026292499999999);
    }

    void rateUnits_data() {
        QTest::addColumn<QString>("header");
        QTest::addColumn<int>("unit");
        QTest::addColumn<QString>("name");
        QTest::newRow("rad brackets") << "w_x [rad s^-1]" << int(RateUnit::RadPerSec) << "w_x";
        QTest::newRow("deg paren") << "gyro_x (deg/s)" << int(RateUnit::DegPerSec) << "gyro_x";
        QTest::newRow("dph suffix") << "rate_dph" << int(RateUnit::DegPerHour) << "rate";
        QTest::newRow("deg/h brackets") << "z[deg/h]" << int(RateUnit::DegPerHour) << "z";
        QTest::newRow("rad/s paren") << "omega (rad/s)" << int(RateUnit::RadPerSec) << "omega";
        QTest::newRow("degree sign") << "g [\xC2\xB0/s]" << int(RateUnit::DegPerSec) << "g";
        QTest::newRow("no unit") << "gyro_x" << int(RateUnit::DegPerSec) << "gyro_x";
    }
    void rateUnits() {
        QFETCH(QString, header);
        QFETCH(int, unit);
        QFETCH(QString, name);
        auto p = file("u.csv", "time [s]," + header.toStdString() + "\n0,1\n1,2\n");
        Recording r = read_text_recording(p);
        QCOMPARE(int(r.channels[0].unit), unit);
        QCOMPARE(r.channels[0].name, name.toStdString());
        ReadOptions o;
        o.unit = RateUnit::DegPerHour;
        QCOMPARE(read_text_recording(p, o).channels[0].unit, RateUnit::DegPerHour);
    }

    void timeUnits_data() {
        QTest::addColumn<QString>("header");
        QTest::addColumn<QString>("times");
        QTest::addColumn<double>("rate");
        QTest::newRow("s") << "time [s]"
                           << "0,0.01,0.02" << 100.0;
        QTest::newRow("plain t") << "t"
                                 << "0,0.5,1.0" << 2.0;
        QTest::newRow("ms") << "time [ms]"
                            << "0,10,20" << 100.0;
        QTest::newRow("us paren") << "time (us)"
                                  << "0,2500,5000" << 400.0;
        QTest::newRow("micro sign") << "time [\xC2\xB5s]"
                                    << "0,1000,2000" << 1000.0;
        QTest::newRow("ns") << "#timestamp [ns]"
                            << "1403636579758555392,1403636579763555392,1403636579768555392"
                            << 200.0;
        QTest::newRow("suffix _us") << "time_us"
                                    << "100,1100,2100" << 1000.0;
        QTest::newRow("suffix _ns") << "Timestamp_ns"
                                    << "0,1000000,2000000" << 1000.0;
        QTest::newRow("suffix _ms") << "TIME_MS"
                                    << "5,15,25" << 100.0;
    }
    void timeUnits() {
        QFETCH(QString, header);
        QFETCH(QString, times);
        QFETCH(double, rate);
        const auto t = times.split(',');
        std::string content = header.toStdString() + ",x\n";
        for (int i = 0; i < t.size(); ++i)
            content += t[i].toStdString() + "," + std::to_string(i) + "\n";
        Recording r = read_text_recording(file("t.csv", content));
        QCOMPARE(r.channels.size(), std::size_t(1));
        QVERIFY2(std::abs(r.sample_rate_hz / rate - 1) < 1e-9,
                 std::to_string(r.sample_rate_hz).c_str());
    }

    // a time column in the wrong unit gives a specific error naming the column, the
    // implied rate and the likely unit; an explicit time unit or rate is the user's word.
    void implausibleTimeUnit() {
        std::string ns = "time [s],x\n";
        for (int i = 0; i < 50; ++i)
            ns += std::to_string(1700000000000000000LL + 10000000LL * i) + "," +
                  std::to_string(i % 3) + "\n";
        const auto p = file("epoch_ns.csv", ns);
        const std::string msg = iotest::expect_input_error(
            [&] { read_text_recording(p); }, "epoch_ns.csv:1",
            "column 1 (\"time [s]\") shows a median interval of 1e+07 s (1e-07 Hz)");
        QVERIFY(!msg.empty());
        QVERIFY2(msg.find("look like nanoseconds (that would be 100 Hz)") != std::string::npos,
                 msg.c_str());
        QVERIFY2(msg.find("\"time [ns]\"") != std::string::npos, msg.c_str());
        ReadOptions o;
        o.time_unit = TimeUnit::Nanoseconds;
        QVERIFY(std::abs(read_text_recording(p, o).sample_rate_hz - 100) < 1e-6);
        o = {};
        o.rate_hz = 100;   // the user's rate: no plausibility error
        QCOMPARE(read_text_recording(p, o).samples(), std::size_t(50));
        // Seconds under a [ns] header: 1e11 Hz, "look like seconds".
        EXPECT_INPUT_ERROR(
            read_text_recording(file("s_as_ns.csv", "time [ns],x\n0,1\n0.01,2\n0.02,3\n")),
            "s_as_ns.csv:1", "look like seconds (that would be 100 Hz)");
        // Slow but plausible (one sample every 100 s = 0.01 Hz) and fast but plausible (5 MHz).
        QVERIFY(std::abs(read_text_recording(file("slow.csv", "t [s],x\n0,1\n100,2\n200,3\n"))
                             .sample_rate_hz -
                         0.01) < 1e-12);
        QVERIFY(std::abs(read_text_recording(file("fast.csv", "time [ns],x\n0,1\n200,2\n400,3\n"))
                                 .sample_rate_hz /
                             5e6 -
                         1) < 1e-9);
        // Just outside (one sample per 2000 s): microseconds would give 500 Hz.
        EXPECT_INPUT_ERROR(read_text_recording(file("glacial.csv", "t,x\n0,1\n2000,2\n4000,3\n")),
                           "glacial.csv:1", "look like microseconds (that would be 500 Hz)");
        // No unit gives a usual rate: the generic hint.
        EXPECT_INPUT_ERROR(read_text_recording(file("absurd.csv", "t,x\n0,1\n1e13,2\n2e13,3\n")),
                           "absurd.csv:1", "check the unit of the time column");
    }

    // Without a time column the rate is never guessed: the caller's, or one the comments before
    // the data state; else NeedsOptionError(SampleRate) naming the file. (The reader used to
    // assume 1 Hz: a 100 Hz file gave taus 100 times too long and N 10 times too small.)
    void noTimeColumnNeedsARate() {
        const auto p = file("norate.csv", "gyro_x\n0.1\n0.2\n0.3\n");
        try {
            read_text_recording(p);
            QFAIL("read without a rate");
        } catch (const NeedsOptionError& e) {
            QCOMPARE(e.option(), NeedsOptionError::Option::SampleRate);
            QCOMPARE(e.where(), p);
            QCOMPARE(e.problem(),
                     std::string("the file has no time column and states no sample rate"));
            const std::string what = e.what();
            QVERIFY2(
                what.find("set the sample rate, or add a time column, or a comment line such as "
                          "\"# sample_rate: 100 Hz\" before the data") != std::string::npos,
                what.c_str());
        }
        ReadOptions o;
        o.rate_hz = 100;
        const Recording r = read_text_recording(p, o);
        QCOMPARE(r.sample_rate_hz, 100.0);
        QVERIFY(r.timing.rate_from_comment.empty());
        QVERIFY(r.timing.warnings.empty());
    }

    void rateFromComments_data() {
        QTest::addColumn<QString>("content");
        QTest::addColumn<double>("rate");    // 0 = no rate taken
        QTest::addColumn<QString>("from");   // Recording::timing.rate_from_comment
        const QString data = "Gyro_X,Gyro_Y\n0.9,-0.95\n1.45,-0.35\n0.85,-1.0\n";
        QTest::newRow("free text (ADIS export)")
            << "# ADIS16405 IMU (unit 3), static, 100 Hz, 1000000 samples, no time column; gyro "
               "deg/s, accel g\n" +
                   data
            << 100.0 << "line 1: \"100 Hz\"";
        QTest::newRow("rate: N") << "# rate: 200\n" + data << 200.0 << "line 1: \"rate: 200\"";
        QTest::newRow("sample_rate=N over one column")
            << QString("# sample_rate=250\n0.1\n0.2\n0.3\n") << 250.0
            << "line 1: \"sample_rate=250\"";
        QTest::newRow("fs = 1 kHz, // comment")
            << "// logger 2.1\n// fs = 1 kHz\n" + data << 1000.0 << "line 2: \"fs = 1 kHz\"";
        QTest::newRow("Update Rate: 400.0Hz")
            << "# Update Rate: 400.0Hz\n" + data << 400.0 << "line 1: \"Update Rate: 400.0Hz\"";
        QTest::newRow("key beats free text")
            << "# bench 3 at 50 Hz\n# sampling rate: 125 Hz\n" + data << 125.0
            << "line 2: \"sampling rate: 125 Hz\"";
        QTest::newRow("filter is not the rate") << "# low-pass filter 20 Hz\n" + data << 0.0 << "";
        QTest::newRow("rate in another unit") << "# rate: 5 deg/s\n" + data << 0.0 << "";
        QTest::newRow("after the header") << "Gyro_X\n# 100 Hz\n0.1\n0.2\n" << 0.0 << "";
        QTest::newRow("a model number") << "# ADXRS450Hz test\n" + data << 0.0 << "";
    }
    void rateFromComments() {
        QFETCH(QString, content);
        QFETCH(double, rate);
        QFETCH(QString, from);
        const auto p = file("comment_rate.csv", content.toStdString());
        if (rate == 0) {
            EXPECT_INPUT_ERROR(read_text_recording(p), "comment_rate.csv",
                               "no time column and states no sample rate");
            return;
        }
        const Recording r = read_text_recording(p);
        QCOMPARE(r.sample_rate_hz, rate);
        QCOMPARE(QString::fromStdString(r.timing.rate_from_comment), from);
        QCOMPARE(r.channels.front().samples.size(), r.samples());
        QVERIFY(r.channels.front().name.find("rate") ==
                std::string::npos);   // "# sample_rate=250" is no header
        bool said = false;
        for (const auto& w : r.timing.warnings)
            said |= w.find("no time column: the sample rate") != std::string::npos &&
                    w.find("is taken from the comments (" + from.toStdString() + ")") !=
                        std::string::npos;
        QVERIFY(said);
        // The caller's rate wins and nothing is said.
        ReadOptions o;
        o.rate_hz = 10;
        const Recording r2 = read_text_recording(p, o);
        QCOMPARE(r2.sample_rate_hz, 10.0);
        QVERIFY(r2.timing.rate_from_comment.empty());
    }

    void conflictingCommentRates() {
        const auto p = file("decimated.csv", "# decimated from 1000 Hz to 100 Hz\ngx\n1\n2\n3\n");
        EXPECT_INPUT_ERROR(
            read_text_recording(p), "decimated.csv",
            "its comments state different sample rates: 1000 Hz (line 1), 100 Hz (line 1)");
        const auto q = file("two_keys.csv", "# rate: 100\n# odr = 200 Hz\ngx\n1\n2\n3\n");
        EXPECT_INPUT_ERROR(read_text_recording(q), "two_keys.csv",
                           "100 Hz (line 1), 200 Hz (line 2)");
    }

    // A time column without a unit and an interval of 1 or more: seconds or milliseconds? An
    // error naming both rates and the fix, not a silent 0.1 Hz for a 100 Hz recording.
    void unitlessTimeColumnIsAmbiguous() {
        const auto p = file("t_ms.csv", "t,x\n0,1\n10,2\n20,3\n30,1\n");
        try {
            read_text_recording(p);
            QFAIL("read a unitless millisecond column as seconds");
        } catch (const NeedsOptionError& e) {
            QCOMPARE(e.option(), NeedsOptionError::Option::TimeUnit);
            QCOMPARE(e.likely(), std::string("ms"));
            QCOMPARE(e.where(), p + ":1");   // the header line
            const std::string what = e.what();
            QVERIFY2(
                what.find(
                    "t_ms.csv:1: the time column 1 (\"t\") has no unit and a median interval of "
                    "10, which "
                    "fits more than one unit: in seconds that is 0.1 Hz, in milliseconds 100 Hz; "
                    "set the "
                    "time unit, or write the unit in the header, e.g. \"t [ms]\" or \"t [s]\"") !=
                    std::string::npos,
                what.c_str());
        }
        ReadOptions o;
        o.time_unit = TimeUnit::Milliseconds;
        QVERIFY(std::abs(read_text_recording(p, o).sample_rate_hz - 100) < 1e-9);
        o.time_unit = TimeUnit::Seconds;
        QVERIFY(std::abs(read_text_recording(p, o).sample_rate_hz - 0.1) < 1e-12);
        o = {};
        o.rate_hz = 100;   // the user's rate (applied by the caller): the unit does not matter
        QCOMPARE(read_text_recording(p, o).samples(), std::size_t(4));
        // A unit in the header, as a suffix, or intervals under 1: no question.
        QVERIFY(
            std::abs(
                read_text_recording(file("t_s.csv", "t [s],x\n0,1\n10,2\n20,3\n")).sample_rate_hz -
                0.1) < 1e-12);
        QVERIFY(std::abs(read_text_recording(file("t_sfx.csv", "time_ms,x\n0,1\n10,2\n20,3\n"))
                             .sample_rate_hz -
                         100) < 1e-9);
        QVERIFY(std::abs(read_text_recording(file("t_frac.csv", "t,x\n0,1\n0.01,2\n0.02,3\n"))
                             .sample_rate_hz -
                         100) < 1e-9);
        // A time column chosen in a file without a header.
        ReadOptions by_index;
        by_index.time_column = "1";
        EXPECT_INPUT_ERROR(read_text_recording(file("t_nohdr.csv", "0,1\n10,2\n20,3\n"), by_index),
                           "t_nohdr.csv", "e.g. \"time [ms]\" or \"time [s]\"");
        // Fractional intervals of 1 or more, and microseconds.
        EXPECT_INPUT_ERROR(read_text_recording(file("t_25.csv", "time,x\n0,1\n2.5,2\n5,3\n")),
                           "t_25.csv:1", "in seconds that is 0.4 Hz, in milliseconds 400 Hz");
        try {
            read_text_recording(file("t_us.csv", "time,x\n0,1\n500,2\n1000,3\n"));
            QFAIL("no error");
        } catch (const NeedsOptionError& e) {
            QCOMPARE(e.likely(), std::string("us"));
            QVERIFY2(std::string(e.what()).find("in microseconds 2000 Hz") != std::string::npos,
                     e.what());
            QVERIFY2(
                std::string(e.what()).find("\"time [us]\" or \"time [s]\"") != std::string::npos,
                e.what());
        }
    }

    // Accelerometer columns (by name or unit) are never gyro axes by default, also when the
    // rate unit is forced; chosen explicitly they are read, with a warning.
    void accelerometerColumnsAreSkipped_data() {
        QTest::addColumn<QString>("header");
        QTest::addColumn<QString>("gyro");   // the channels read, comma-separated
        QTest::newRow("ADIS") << "Gyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z"
                              << "Gyro_X,Gyro_Y,Gyro_Z";
        QTest::newRow("acc_x") << "gyro_x,gyro_y,acc_x,acc_y"
                               << "gyro_x,gyro_y";
        QTest::newRow("Acc/acc prefixes") << "wx,AccX,acc1,accelerometer_m_s2[0]"
                                          << "wx";
        QTest::newRow("a_x, a_RS_S_x") << "w_x,a_x,gyro_y,a_RS_S_y"
                                       << "w_x,gyro_y";
        QTest::newRow("ROS names") << "angular_velocity.x,linear_acceleration.x"
                                   << "angular_velocity.x";
        QTest::newRow("ax ay az triad") << "gx,gy,gz,ax,ay,az"
                                        << "gx,gy,gz";
        QTest::newRow("az alone is kept") << "gx,az"
                                          << "gx,az";
        QTest::newRow("unit g") << "rate_x [deg/s],load [g],lat (mg)"
                                << "rate_x";
        QTest::newRow("unit m/s^2") << "w_x [rad/s],f_x [m/s^2],f_y [m s^-2],f_z [m/s\xC2\xB2]"
                                    << "w_x";
    }
    void accelerometerColumnsAreSkipped() {
        QFETCH(QString, header);
        QFETCH(QString, gyro);
        const int n = int(header.count(',')) + 1;
        std::string content = "# 100 Hz\n" + header.toStdString() + "\n";
        for (int row = 0; row < 3; ++row) {
            for (int c = 0; c < n; ++c) {
                if (c) content += ',';
                content += std::to_string(row + c);
            }
            content += "\n";
        }
        const auto p = file("imu.csv", content);
        for (bool forced : {false, true}) {
            ReadOptions o;
            if (forced) o.unit = RateUnit::DegPerSec;
            const Recording r = read_text_recording(p, o);
            QStringList names;
            for (const auto& c : r.channels) names << QString::fromStdString(c.name);
            QCOMPARE(names.join(','), gyro);
            int skipped = 0;
            for (const auto& w : r.timing.warnings)
                skipped += w.find("an accelerometer column") != std::string::npos;
            QCOMPARE(skipped, n - int(names.size()));
        }
    }

    void accelerometerColumnChosenOrAlone() {
        const auto p = file("adis.csv", "# 100 Hz\nGyro_X,Accel_X\n1,2\n3,4\n5,6\n");
        ReadOptions o;
        o.columns = {"Accel_X"};
        const Recording r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{2, 4, 6}));
        bool warned = false;
        for (const auto& w : r.timing.warnings)
            warned |= w ==
                      "column 2 (\"Accel_X\") looks like an accelerometer column (by its name); it "
                      "is read as an "
                      "angular rate because it was chosen";
        QVERIFY(warned);
        EXPECT_INPUT_ERROR(
            read_text_recording(file("acc_only.csv", "t [s],acc_x,acc_y\n0,1,2\n0.01,3,4\n")),
            "acc_only.csv:2",
            "no angular-rate column found (skipped column 2 (\"acc_x\"): an accelerometer column "
            "(by its "
            "name), not a gyro axis); choose the gyro columns");
    }

    void accelerometerNamesAndUnits() {
        for (const char* u :
             {"g", "mg", "G", "m/s^2", "m s^-2", "m/s2", "m/s\xC2\xB2", "[m s^-2]", "m/s/s"})
            QVERIFY2(is_acceleration_unit(u), u);
        for (const char* u : {"", "deg/s", "rad/s", "s", "ms", "gauss", "m"})
            QVERIFY2(!is_acceleration_unit(u), u);
        const auto f = accelerometer_names(
            {"Accel_X", "acc", "a_RS_S_x", "accuracy", "gyro_x", "alpha_x", "a", "omega_y"});
        QCOMPARE(f, (std::vector<bool>{true, true, true, false, false, false, false, false}));
        QCOMPARE(accelerometer_names({"ax", "ay", "gz"}), (std::vector<bool>{true, true, false}));
        QCOMPARE(accelerometer_names({"ax", "gz"}), (std::vector<bool>{false, false}));
    }

    void timeUnitOption() {
        auto p = file("to.csv", "t,x\n0,1\n10,2\n20,3\n");
        ReadOptions o;
        o.time_unit = TimeUnit::Milliseconds;
        QVERIFY(std::abs(read_text_recording(p, o).sample_rate_hz - 100) < 1e-9);
        o = {};
        o.time_column = "none";
        o.rate_hz = 50;
        Recording r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(2));   // t read as data
        QCOMPARE(r.sample_rate_hz, 50.0);
        o = {};
        o.time_column = "2";   // odd but allowed: column 2 as time
        auto p2 = file("to2.csv", "1,0\n2,0.1\n3,0.2\n");
        r = read_text_recording(p2, o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QVERIFY(std::abs(r.sample_rate_hz - 10) < 1e-9);
    }

    void columnSelection() {
        auto p = file("c.csv", "time [s],w_x [deg/s],W_Y [rad/s],temp\n0,1,2,30\n1,3,4,31\n");
        ReadOptions o;
        o.columns = {"W_Y"};
        Recording r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{2, 4}));
        QCOMPARE(r.channels[0].unit, RateUnit::RadPerSec);
        o.columns = {"w_y"};   // case-insensitive fallback
        QCOMPARE(read_text_recording(p, o).channels[0].samples, (std::vector<double>{2, 4}));
        o.columns = {"w_x [deg/s]"};   // full header text
        QCOMPARE(read_text_recording(p, o).channels[0].samples, (std::vector<double>{1, 3}));
        o.columns = {"4", "2"};   // 1-based indices, in the given order
        r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].name, std::string("temp"));
        QCOMPARE(r.channels[0].samples, (std::vector<double>{30, 31}));
        QCOMPARE(r.channels[1].samples, (std::vector<double>{1, 3}));
        o.columns = {"9"};
        EXPECT_INPUT_ERROR(read_text_recording(p, o), "c.csv",
                           "column 9 does not exist: the file has 4 columns");
        o.columns = {"w_q"};
        EXPECT_INPUT_ERROR(read_text_recording(p, o), "c.csv", "no column named \"w_q\"");
    }

    void hashHeaderVsComment() {
        // A '#' line followed by data whose cells are names: header.
        auto p = file("h.csv", "# exported by tool\n#t,gx,gy\n0,1,2\n0.01,3,4\n");
        Recording r = read_text_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[1].name, std::string("gy"));
        QVERIFY(r.timing.has_time_column);
        // A '#' comment with a different number of words is just a comment.
        p = file("h2.csv", "# just some words here\n0,1,2\n1,3,4\n");
        ReadOptions o;
        o.rate_hz = 1;
        r = read_text_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(3));
        QVERIFY(!r.timing.has_time_column);
    }

    void whitespaceHeaderWithUnits() {
        auto p = file("w.txt", "time [s]   gx [deg/h]   gy (rad/s)\n0 1 2\n0.1 3 4\n0.2 5 6\n");
        Recording r = read_text_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerHour);
        QCOMPARE(r.channels[1].unit, RateUnit::RadPerSec);
        QVERIFY(std::abs(r.sample_rate_hz - 10) < 1e-9);
    }

    void errors() {
        EXPECT_INPUT_ERROR(read_text_recording(file("e0.csv", "")), "e0.csv", "empty file");
        EXPECT_INPUT_ERROR(read_text_recording(file("e1.csv", "\n\n  \n")), "e1.csv", "empty file");
        EXPECT_INPUT_ERROR(read_text_recording(file("e2.csv", "# only\n# comments\n")), "e2.csv",
                           "no data");
        EXPECT_INPUT_ERROR(read_text_recording(file("e3.csv", "time,x\n\n")), "e3.csv:1",
                           "header only");
        EXPECT_INPUT_ERROR(read_text_recording(file("e4.csv", "time,x\n0,1\n1,2,3\n")), "e4.csv:3",
                           "expected 2 cells as in the first data row (line 2), found 3");
        EXPECT_INPUT_ERROR(read_text_recording(file("e5.csv", "time,x\n0,1\n1\n")), "e5.csv:3",
                           "found 1");
        EXPECT_INPUT_ERROR(read_text_recording(file("e6.csv", "time,w_x\n0,1\n1,abc\n2,3\n")),
                           "e6.csv:3", "expected a number in column 2 (\"w_x\"), found \"abc\"");
        EXPECT_INPUT_ERROR(read_text_recording(file("e7.csv", "time,x\n0,1\n1,nan\n")), "e7.csv:3",
                           "expected a finite number in column 2 (\"x\"), found \"nan\"");
        EXPECT_INPUT_ERROR(read_text_recording(file("e8.csv", "time,x\n0,1\n1,-inf\n")), "e8.csv:3",
                           "finite");
        EXPECT_INPUT_ERROR(read_text_recording(file("e9.csv", "time,x\n0,1\n1,\n")), "e9.csv:3",
                           "expected a number in column 2 (\"x\"), found an empty cell");
        EXPECT_INPUT_ERROR(read_text_recording(file("e10.csv", "time,x\n0,1\n1,1e400\n")),
                           "e10.csv:3", "\"1e400\" in column 2 (\"x\") is out of range");
        EXPECT_INPUT_ERROR(read_text_recording(file("e11.csv", "time,x\n0,1\ntime,x\n2,3\n")),
                           "e11.csv:3", "expected a number in column 1 (\"time\"), found \"time\"");
        EXPECT_INPUT_ERROR(
            read_text_recording(file("e12.bin", std::string("\x01\x02\x00\x05garbage", 11))),
            "e12.bin", "not a text file (binary or UTF-16)");
        EXPECT_INPUT_ERROR(read_text_recording(file("e13.csv", std::string("\xFF\xFE"
                                                                           "1\x00\n\x00",
                                                                           6))),
                           "e13.csv", "not a text file (binary or UTF-16)");
        EXPECT_INPUT_ERROR(read_text_recording(file("e14.csv", "1.5\n")), "e14.csv:1",
                           "expected at least 2 samples, found 1");
        EXPECT_INPUT_ERROR(read_text_recording(file("e15.csv", "time,x\n0,1\n")), "e15.csv:2",
                           "at least 2 samples");
        EXPECT_INPUT_ERROR(read_text_recording(file("e16.csv", "time [h],x\n0,1\n1,2\n")),
                           "e16.csv:1", "unknown time unit \"h\"");
        EXPECT_INPUT_ERROR(read_text_recording(file("e17.csv", "t,x [mV]\n0,1\n1,2\n")),
                           "e17.csv:2", "no angular-rate column");
        EXPECT_INPUT_ERROR(read_text_recording(file("e18.csv", "0,1\n1,x2\n")), "e18.csv:2",
                           "expected a number in column 2, found \"x2\"");
        EXPECT_INPUT_ERROR(read_text_recording(file("e19.csv", "a b c\n1 2\n")), "e19.csv:1",
                           "the header has 3 names but the first data row (line 2) has 2 cells");
        EXPECT_INPUT_ERROR(read_text_recording(dir.filePath("missing.csv").toStdString()),
                           "missing.csv", "cannot open file");
        EXPECT_INPUT_ERROR(read_text_recording(file("e20.csv", "1\n2\n+\n")), "e20.csv:3",
                           "found \"+\"");
        EXPECT_INPUT_ERROR(read_text_recording(file("e21.csv", "1\n2\n1.2.3\n")), "e21.csv:3",
                           "found \"1.2.3\"");
        ReadOptions o;
        o.rate_hz = -1;
        EXPECT_INPUT_ERROR(read_text_recording(file("e22.csv", "1\n2\n"), o), "e22.csv",
                           "positive");
        // Line numbers count comments and blank lines.
        EXPECT_INPUT_ERROR(
            read_text_recording(file("e23.csv", "# c\n\nt,x\n# c\n0,1\n\n1,2\n1,oops\n")),
            "e23.csv:8", "found \"oops\"");
    }

    void noCrashOnOddInput() {
        // Whatever the bytes, the reader returns or throws InputError.
        const char* odd[] = {",,,\n,,,\n",   ";\n;\n",        "\"\n\"\n",  "#\n#\n1\n2\n",
                             "\t\t\n1\t\n",  "1e\n2\n",       "0x10\n2\n", "-\n-\n",
                             "1,2\n\n\n,\n", "\r\r\r\n1\n2\n"};
        int i = 0;
        for (const char* c : odd) {
            try {
                read_text_recording(file("odd" + std::to_string(i++) + ".csv", c));
            } catch (const InputError&) {}
        }
        // Random mutations of a valid file (fixed seed): InputError or a recording, never a crash.
        const std::string base =
            "#timestamp [ns],w_x [rad s^-1],w_y\n1000,0.5,1\n2000,-0.5,2\n3000,1e-3,3\n4000,2,4\n";
        std::mt19937 rng(7);
        const char alphabet[] = {',', ';', '\t', ' ', '\n', '\r', '#', '/', '+',    '-',
                                 'e', '.', '0',  '9', 'a',  '"',  '[', ']', '\xC2', '\xB5'};
        int accepted = 0;
        for (int k = 0; k < 400; ++k) {
            std::string c = base;
            const int edits = 1 + static_cast<int>(rng() % 4);
            for (int e = 0; e < edits; ++e) {
                std::size_t pos = rng() % c.size();
                switch (rng() % 3) {
                    case 0:
                        c[pos] = alphabet[rng() % sizeof alphabet];
                        break;
                    case 1:
                        c.insert(pos, 1, alphabet[rng() % sizeof alphabet]);
                        break;
                    default:
                        c.erase(pos, 1 + rng() % 5);
                        break;
                }
            }
            try {
                Recording r = read_text_recording(file("fuzz.csv", c));
                QVERIFY(r.samples() >= 2);
                for (const auto& ch : r.channels) {
                    QCOMPARE(ch.samples.size(), r.samples());
                    for (double v : ch.samples) QVERIFY(std::isfinite(v));
                }
                QVERIFY(r.sample_rate_hz > 0 && std::isfinite(r.sample_rate_hz));
                ++accepted;
            } catch (const InputError& e) { QVERIFY(!e.where().empty()); }
        }
        QVERIFY(accepted > 0);
    }

    void preview() {
        auto p = file("pv.csv", "# c\ntime [s];x;y\n0;1;2\n1;3;4\n2;5;6\n");
        TextPreview pv = preview_text(p, 2);
        QCOMPARE(pv.delimiter, ';');
        QCOMPARE(pv.header, (std::vector<std::string>{"time [s]", "x", "y"}));
        QCOMPARE(pv.time_column, 0);
        QCOMPARE(pv.rows.size(), std::size_t(2));
        QCOMPARE(pv.rows[1], (std::vector<std::string>{"1", "3", "4"}));
        pv = preview_text(std::string(GYROPRINT_TEST_DATA) + "/one_per_line.txt");
        QVERIFY(pv.header.empty());
        QCOMPARE(pv.time_column, -1);
        QCOMPARE(pv.rows.size(), std::size_t(4));
    }

    // Loading reports progress at least once per MiB of the file and checks for cancellation
    // at each report (and between the steps after parsing), so a cancel from another thread
    // takes effect within the time to parse about 1 MiB. Measured: the latency from cancel()
    // to Cancelled on a ~50 MiB file is printed.
    void cancelLatencyOnLargeFile() {
        std::string content = "time [s],gx,gy,gz\n";
        content.reserve(std::size_t(52) << 20);
        char line[128];
        for (int i = 0; i < 1500000; ++i) {
            std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f\n", i * 0.005,
                          std::sin(i * 1e-3) * 1e-2, (i % 101) * 1e-5, -(i % 37) * 1e-4);
            content += line;
        }
        const auto p = file("large.csv", content);
        const std::size_t mib = content.size() >> 20;
        std::string().swap(content);
        std::atomic<double> frac{0};
        std::atomic<int> reports{0};
        Progress prog;
        prog.report = [&](std::string_view, double f) {
            frac = f;
            ++reports;
        };
        const Recording full = read_recording(p, {}, &prog);
        QCOMPARE(full.samples(), std::size_t(1500000));
        QCOMPARE(full.channels.size(), std::size_t(3));
        QVERIFY2(reports >= int(mib),
                 qPrintable(QStringLiteral("%1 reports for %2 MiB").arg(reports.load()).arg(mib)));
        for (double at : {0.05, 0.5}) {
            bool cancelled = false;
            const double ms = cancel_load_at(p, at, &cancelled);
            QVERIFY2(cancelled, "the load finished instead of stopping");
            qInfo("cancel at %.0f%% of a %zu MiB file: stopped %.1f ms later", at * 100, mib, ms);
        }
    }

    // Opt-in (GYROPRINT_BIG_TESTS=1; ~2 GiB of disk, a few minutes): a generated 2 GiB CSV
    // (time + 3 axes, ~60 M rows, same layout as generate.py --big) is read with progress
    // reports and bounded memory (peak RSS printed; bound: the loaded samples x 1.5 + 512 MiB,
    // i.e. the file itself is not held), and cancelled at 10 %, 50 % and 90 % of the parse
    // within 200 ms each.
    void twoGigabyteFile() {
        if (qEnvironmentVariable("GYROPRINT_BIG_TESTS") != "1")
            QSKIP("set GYROPRINT_BIG_TESTS=1 for the 2 GiB file");
        const std::string p = dir.filePath("big_2gb.csv").toStdString();
        std::size_t rows = 0, bytes = 0;
        {
            std::FILE* f = std::fopen(p.c_str(), "wb");
            QVERIFY(f);
            std::string buf = "time,gyro_x,gyro_y,gyro_z\n";
            std::uint64_t x = 4242;
            auto rnd = [&x] {
                x = x * 6364136223846793005ULL + 1442695040888963407ULL;
                return double(x >> 11) / 9007199254740992.0 * 2 - 1;
            };
            char line[128];
            while (bytes < (std::size_t(2) << 30)) {
                const int n =
                    std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f,%.9f\n", double(rows) / 400.0,
                                  rnd() * 1e-2, rnd() * 1e-2, rnd() * 1e-2);
                buf.append(line, std::size_t(n));
                ++rows;
                if (buf.size() > (std::size_t(8) << 20)) {
                    QVERIFY(std::fwrite(buf.data(), 1, buf.size(), f) == buf.size());
                    bytes += buf.size();
                    buf.clear();
                }
            }
            QVERIFY(std::fwrite(buf.data(), 1, buf.size(), f) == buf.size());
            bytes += buf.size();
            QCOMPARE(std::fclose(f), 0);
        }
        struct rusage before {};
        ::getrusage(RUSAGE_SELF, &before);
        std::atomic<int> reports{0};
        Progress prog;
        prog.report = [&](std::string_view, double) { ++reports; };
        const auto t0 = std::chrono::steady_clock::now();
        double load_s = 0;
        {
            const Recording r = read_recording(p, {}, &prog);
            load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            QCOMPARE(r.samples(), rows);
            QCOMPARE(r.channels.size(), std::size_t(3));
            QVERIFY(std::abs(r.sample_rate_hz - 400) < 1e-6);
        }
        struct rusage after {};
        ::getrusage(RUSAGE_SELF, &after);
        const double samples_mib = double(rows) * 4 * 8 / (1 << 20);
        qInfo(
            "2 GiB CSV (%zu bytes, %zu rows): loaded in %.1f s, %d progress reports, peak RSS %ld "
            "MiB "
            "(before %ld MiB; samples incl. time column %.0f MiB)",
            bytes, rows, load_s, reports.load(), after.ru_maxrss / 1024, before.ru_maxrss / 1024,
            samples_mib);
        QVERIFY(reports >= int(bytes >> 20));
        QVERIFY(double(after.ru_maxrss) / 1024 < samples_mib * 1.5 + 512);
        for (double at : {0.1, 0.5, 0.9}) {
            bool cancelled = false;
            const double ms = cancel_load_at(p, at, &cancelled);
            qInfo("2 GiB CSV: cancelled at %.0f %%, stopped %.1f ms later", at * 100, ms);
            QVERIFY(cancelled);
            QVERIFY2(ms < 200, qPrintable(QStringLiteral("%1 ms").arg(ms)));
        }
        std::remove(p.c_str());
    }

    void progressAndCancel() {
        std::string content = "t [s],x\n";
        for (int i = 0; i < 200000; ++i)
            content += std::to_string(i) + "," + std::to_string(i % 7) + ".125\n";
        auto p = file("big.csv", content);
        int calls = 0;
        double last = -1;
        Progress prog;
        prog.report = [&](std::string_view stage, double f) {
            QCOMPARE(stage, std::string_view("Loading"));
            QVERIFY(f >= last);
            last = f;
            ++calls;
        };
        Recording r = read_recording(p, {}, &prog);
        QCOMPARE(r.samples(), std::size_t(200000));
        QCOMPARE(r.channels[0].samples[199999], 199999 % 7 + 0.125);
        QVERIFY(calls >= 3);
        QCOMPARE(last, 1.0);
        CancelToken tok;
        tok.cancel();
        prog.cancel = &tok;
        last = -1;
        QVERIFY_THROWS_EXCEPTION(Cancelled, read_recording(p, {}, &prog));
    }
};

QTEST_APPLESS_MAIN(TstTextReader)
#include "tst_text_reader.moc"
