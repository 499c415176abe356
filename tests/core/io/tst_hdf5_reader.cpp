// HDF5: Gyroprint layout round trip, foreign files (1-D, 2-D column, time dataset),
// decomposition files, and every rejection naming the dataset.
#include <QTemporaryDir>
#include <QTest>

#include <QElapsedTimer>
#include <QFile>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>

#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "io_test_util.hpp"

using namespace gp;

class TstHdf5Reader : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    std::string path(const std::string& name) {
        return dir.filePath(QString::fromStdString(name)).toStdString();
    }

    // A stand-in for the helper program (GYROPRINT_HDF5_HELPER): a shell script.
    std::string fake_helper(const std::string& name, const std::string& body) {
        const auto p = path(name);
        std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
        QFile::setPermissions(QString::fromStdString(p),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        return p;
    }
    struct HelperOverride {
        HelperOverride(const std::string& helper, const char* timeout = nullptr) {
            ::setenv("GYROPRINT_HDF5_HELPER", helper.c_str(), 1);
            if (timeout) ::setenv("GYROPRINT_HDF5_TIMEOUT_S", timeout, 1);
        }
        ~HelperOverride() {
            ::unsetenv("GYROPRINT_HDF5_HELPER");
            ::unsetenv("GYROPRINT_HDF5_TIMEOUT_S");
        }
    };
    // No helper process left behind (killed and reaped on every way out).
    static bool no_children() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

    static Recording sample() {
        Recording r;
        r.label = "imu-7";
        r.source = "bench.csv";
        r.sample_rate_hz = 250;
        r.channels.push_back({"gx", RateUnit::RadPerSec, {0.1, -0.2, 0.3, 1e-12, -5e10}});
        r.channels.push_back({"gy", RateUnit::DegPerHour, {1, 2, 3, 4, 5}});
        return r;
    }

private slots:
    void roundTrip() {
        const auto p = path("rec.h5");
        Recording in = sample();
        write_hdf5_recording(p, in);
        Recording out = read_recording(p);   // detected by signature
        QCOMPARE(out.sample_rate_hz, 250.0);
        QCOMPARE(out.label, std::string("imu-7"));
        QCOMPARE(out.channels.size(), std::size_t(2));
        for (std::size_t k = 0; k < 2; ++k) {
            QCOMPARE(out.channels[k].name, in.channels[k].name);
            QCOMPARE(out.channels[k].unit, in.channels[k].unit);
            QCOMPARE(out.channels[k].samples, in.channels[k].samples);
        }
        QCOMPARE(read_hdf5_number_attribute(p, "/gyroprint", "format_version").value_or(0), 1.0);
        QCOMPARE(read_hdf5_string_attribute(p, "/gyroprint", "kind").value_or(""),
                 std::string("recording"));
        QCOMPARE(read_hdf5_string_attribute(p, "/recording/rate", "units").value_or(""),
                 std::string("rad/s"));
        // One column of the 2-D dataset.
        ReadOptions o;
        o.hdf5_column = 1;
        out = read_hdf5_recording(p, o);
        QCOMPARE(out.channels.size(), std::size_t(1));
        QCOMPARE(out.channels[0].name, std::string("gy"));
        QCOMPARE(out.channels[0].samples, in.channels[1].samples);
        o.hdf5_column = 2;
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "dataset /recording/rate",
                           "column 2 does not exist");
        // Options override units and label; no temporary files are left behind.
        o = {};
        o.unit = RateUnit::DegPerSec;
        o.label = "x";
        out = read_hdf5_recording(p, o);
        QCOMPARE(out.channels[1].unit, RateUnit::DegPerSec);
        QCOMPARE(out.label, std::string("x"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);
    }

    void foreignOneDimensional() {
        // A file with one 1-D dataset and rate/units attributes, written with the generic builder.
        const auto p = path("foreign.h5");
        write_hdf5_file(p, "test", [](Hdf5Builder& b) {
            b.vector("/imu/gyro_z", {1, 2, 3, 4});
            b.attribute("/imu/gyro_z", "fs", 400.0);
            b.attribute("/imu", "unit", "deg/h");
        });
        Recording r = read_recording(p);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].name, std::string("gyro_z"));
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerHour);
        QCOMPARE(r.channels[0].samples, (std::vector<double>{1, 2, 3, 4}));
        QCOMPARE(r.sample_rate_hz, 400.0);
        QCOMPARE(r.label, std::string("foreign"));
    }

    void siblingTimeDataset() {
        const auto p = path("timed.h5");
        write_hdf5_file(p, "test", [](Hdf5Builder& b) {
            b.vector("/data/rate", {5, 6, 7, 8, 9});
            b.vector("/data/time", {1000, 1002, 1004, 1006, 1008});
            b.attribute("/data/time", "units", "ms");
            b.attribute("/data/rate", "units", "rad/s");
        });
        Recording r = read_recording(p);   // "time" is not a candidate: /data/rate is the only one
        QVERIFY(std::abs(r.sample_rate_hz - 500) < 1e-9);
        QVERIFY(r.timing.has_time_column);
        QCOMPARE(r.channels[0].unit, RateUnit::RadPerSec);
        // Gap in the time dataset names the sample.
        const auto p2 = path("timed_gap.h5");
        write_hdf5_file(p2, "test", [](Hdf5Builder& b) {
            b.vector("/rate", {5, 6, 7, 8, 9});
            b.vector("/time", {0, 1, 2, 5, 6});
            b.attribute("/time", "units", "s");
        });
        EXPECT_INPUT_ERROR(read_recording(p2), "dataset /time, sample 3", "gap of 3");
        ReadOptions o;
        o.gaps = GapPolicy::Interpolate;
        r = read_recording(p2, o);
        QCOMPARE(r.samples(), std::size_t(7));
        QCOMPARE(r.timing.gaps_filled, std::size_t(2));
        QCOMPARE(r.channels[0].samples,
                 (std::vector<double>{5, 6, 7, 7 + 1.0 / 3, 7 + 2.0 / 3, 8, 9}));
        // No "units" attribute and an interval of 1 or more: seconds or milliseconds? Asked, not guessed.
        const auto p3 = path("timed_unitless.h5");
        write_hdf5_file(p3, "test", [](Hdf5Builder& b) {
            b.vector("/rate", {5, 6, 7, 8, 9});
            b.vector("/time", {0, 10, 20, 30, 40});
        });
        EXPECT_INPUT_ERROR(read_recording(p3), "dataset /time",
                           "the time values have no unit and a median interval of 10, which fits "
                           "more than one unit: "
                           "in seconds that is 0.1 Hz, in milliseconds 100 Hz; set the time unit, "
                           "or give the time "
                           "dataset a \"units\" attribute");
        o = {};
        o.time_unit = TimeUnit::Milliseconds;
        QVERIFY(std::abs(read_recording(p3, o).sample_rate_hz - 100) < 1e-9);
    }

    void twoDimensionalForeign() {
        const auto p = path("matrix.h5");
        write_hdf5_file(p, "test", [](Hdf5Builder& b) {
            b.matrix("/m", {{1, 10, 100}, {2, 20, 200}, {3, 30, 300}});
            b.attribute("/m", "sample_rate_hz", 10.0);
        });
        ReadOptions o;
        o.dataset = "/m";
        o.hdf5_column = 2;
        Recording r = read_hdf5_recording(p, o);
        QCOMPARE(r.channels[0].samples, (std::vector<double>{100, 200, 300}));
        QCOMPARE(r.channels[0].name, std::string("m[2]"));
        o.hdf5_column.reset();
        r = read_hdf5_recording(p, o);
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[1].samples, (std::vector<double>{10, 20, 30}));
        // The matrix is not a default candidate (not 1-D).
        EXPECT_INPUT_ERROR(read_hdf5_recording(p), "matrix.h5", "no 1-D numeric dataset");
    }

    void errors() {
        const auto p = path("err.h5");
        write_hdf5_file(p, "test", [](Hdf5Builder& b) {
            b.vector("/a", {1, 2, 3});
            b.vector("/b", {1, 2, std::nan("")});
            b.vector("/one", {1});
            b.group("/grp");
            b.attribute("/b", "rate", 5.0);
            b.attribute("/one", "rate", 5.0);
        });
        EXPECT_INPUT_ERROR(read_hdf5_recording(p), "err.h5", "several 1-D datasets (/a, /b, /one)");
        ReadOptions o;
        o.dataset = "/nope/x";
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "err.h5: dataset /nope/x", "no such dataset");
        o.dataset = "/grp";
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "dataset /grp", "is a group");
        o.dataset = "/a";
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "err.h5: dataset /a", "no sample rate");
        o.rate_hz = 20;
        QCOMPARE(read_hdf5_recording(p, o).sample_rate_hz, 20.0);
        o.dataset = "b";
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "dataset /b", "found NaN at row 2");
        o.dataset = "/one";
        EXPECT_INPUT_ERROR(read_hdf5_recording(p, o), "dataset /one", "at least 2 samples");
        // Wrong type: a string-valued dataset cannot be made with the builder, use a
        // decomposition file whose dataset is 2-D where 1-D is expected.
        write_hdf5_decomposition(path("dec.h5"), {{1, 2}, {5, 6}}, {3, 4}, 1, "deg/s", "{}");
        o = {};
        o.dataset = "/emd/imfs";
        o.rate_hz = 1;
        QCOMPARE(read_hdf5_recording(path("dec.h5"), o).channels.size(), std::size_t(2));
        EXPECT_INPUT_ERROR(read_hdf5_vector(path("dec.h5"), "/emd/imfs"), "dataset /emd/imfs",
                           "expected a 1-D dataset");
    }

    void newerFormatRejected() {
        const auto p = path("future.h5");
        write_hdf5_file(p, "recording", [](Hdf5Builder& b) {
            b.vector("/x", {1, 2, 3});
            b.attribute("/x", "rate", 2.0);
            b.attribute("/gyroprint", "format_version", 99);
        });
        EXPECT_INPUT_ERROR(read_recording(p), "future.h5", "newer Gyroprint (format_version 99)");
    }

    void corruptFiles() {
        // Truncated HDF5: signature present but the rest missing; read_recording sends it to HDF5.
        const auto good = path("good.h5");
        Recording in = sample();
        in.channels[0].samples.assign(100000, 0.5);
        in.channels[1].samples.assign(100000, 1.5);
        write_hdf5_recording(good, in);
        std::ifstream src(good, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(src)), {});
        for (std::size_t cut :
             {std::size_t(8), std::size_t(100), std::size_t(3000), bytes.size() / 2}) {
            const auto bad = path("trunc.h5");
            std::ofstream(bad, std::ios::binary) << bytes.substr(0, cut);
            try {
                read_recording(bad);
                QFAIL("truncated file accepted");
            } catch (const InputError& e) {
                QVERIFY2(std::string(e.where()).find("trunc.h5") != std::string::npos, e.what());
            }
        }
        // Garbage after a valid signature.
        const auto junk = path("junk.h5");
        std::ofstream(junk, std::ios::binary)
            << std::string("\x89HDF\r\n\x1a\n", 8) << std::string(5000, 'z');
        EXPECT_INPUT_ERROR(read_recording(junk), "junk.h5", "cannot open as HDF5");
        EXPECT_INPUT_ERROR(read_hdf5_recording(path("absent.h5")), "absent.h5", "no such file");
    }

    // libhdf5 runs in a helper process. A helper that dies by a signal, exits without an
    // answer, hangs, or cannot be started is an InputError naming the file; nothing is left
    // running. Shell scripts stand in for a crashing/hanging libhdf5.
    void helperFailuresAreErrors() {
        const auto good = path("helper_good.h5");
        write_hdf5_recording(good, sample());
        {
            HelperOverride h(fake_helper("segv.sh", "kill -SEGV $$"));
            EXPECT_INPUT_ERROR(read_recording(good), "helper_good.h5",
                               "the HDF5 library crashed (SIGSEGV) while starting the HDF5 reader; "
                               "the file is corrupt");
        }
        {
            // A step frame ('S', 8-byte length 23, text), then an abort.
            HelperOverride h(fake_helper(
                "abrt.sh",
                "printf 'S\\027\\0\\0\\0\\0\\0\\0\\0reading dataset /fake/x'; kill -ABRT $$"));
            EXPECT_INPUT_ERROR(
                read_recording(good), "helper_good.h5",
                "crashed (SIGABRT) while reading dataset /fake/x; the file is corrupt");
        }
        {
            HelperOverride h(fake_helper("exit7.sh", "exit 7"));
            EXPECT_INPUT_ERROR(read_recording(good), "helper_good.h5",
                               "stopped without an answer (exit status 7)");
        }
        {
            HelperOverride h(
                fake_helper("junk.sh", "printf 'Q\\001\\0\\0\\0\\0\\0\\0\\0x'; sleep 5"));
            EXPECT_INPUT_ERROR(read_recording(good), "helper_good.h5", "sent a malformed answer");
        }
        {
            HelperOverride h(fake_helper("hang.sh", "exec sleep 60"), "0.3");
            EXPECT_INPUT_ERROR(
                read_recording(good), "helper_good.h5",
                "the HDF5 library did not respond for 0.3 s while starting the HDF5 reader");
        }
        {
            HelperOverride h(path("no-such-helper"));
            EXPECT_INPUT_ERROR(read_recording(good), "helper_good.h5",
                               "cannot start the HDF5 reader");
        }
        QVERIFY(no_children());
        // The real helper afterwards: unaffected.
        QCOMPARE(read_recording(good).channels[1].samples, sample().channels[1].samples);
        QVERIFY(no_children());
    }

    // The corrupt file on which Debian's libhdf5 1.10.8 dereferences NULL:
    // an error naming the file and the step, not a crash of this process.
    void libhdf5CrashIsAnError() {
        const std::string f = GYROPRINT_TEST_DATA "/bad/h5_libhdf5_segv_fuzz.h5";
        // SIGSEGV normally; under AddressSanitizer the helper reports the fault and aborts.
        EXPECT_INPUT_ERROR(read_recording(f), "h5_libhdf5_segv_fuzz.h5",
                           "the HDF5 library crashed (SIG");
        EXPECT_INPUT_ERROR(read_recording(f), "h5_libhdf5_segv_fuzz.h5",
                           ") while looking up /gyroprint");
        ReadOptions o;
        o.dataset = "/recording/rate";
        EXPECT_INPUT_ERROR(read_recording(f, o), "h5_libhdf5_segv_fuzz.h5", "the file is corrupt");
        // The GUI's first probe of any HDF5 file ("a results file?") goes through the helper too.
        EXPECT_INPUT_ERROR(read_hdf5_string_attribute(f, "/gyroprint", "kind"),
                           "h5_libhdf5_segv_fuzz.h5",
                           ") while looking up /gyroprint; the file is corrupt");
        const auto good = path("attr.h5");
        write_hdf5_recording(good, sample());
        QCOMPARE(read_hdf5_string_attribute(good, "/gyroprint", "kind").value_or("?"),
                 std::string("recording"));
        QCOMPARE(read_hdf5_string_attribute(good, "/recording/rate", "label").value_or("?"),
                 std::string("imu-7"));
        QVERIFY(!read_hdf5_string_attribute(good, "/gyroprint", "no_such_attribute"));
        QVERIFY(!read_hdf5_string_attribute(good, "/no/such/group", "kind"));
        QVERIFY(no_children());
    }

    // Cancelling while the helper works (here: a helper that never answers) throws Cancelled
    // at the next 50 ms poll and kills the helper.
    void cancelKillsTheHelper() {
        const auto good = path("helper_cancel.h5");
        write_hdf5_recording(good, sample());
        HelperOverride h(fake_helper("slow.sh", "exec sleep 60"));
        const double ms = iotest::cancel_latency_ms(
            200, [&](const Progress* p) { (void)read_recording(good, {}, p); });
        QVERIFY(ms >= 0);
        qInfo("HDF5 load cancelled %.1f ms after the request", ms);
        QVERIFY(no_children());
    }

    // 1e7 samples (80 MB) through the helper's pipe: bit-identical, with progress reports.
    // Prints the wall time of the read (performance target: well under 0.3 s).
    void largeRecordingThroughTheHelper() {
        const std::size_t n = 10000000;
        Recording in;
        in.sample_rate_hz = 1000;
        in.channels.push_back({"gz", RateUnit::RadPerSec, std::vector<double>(n)});
        for (std::size_t i = 0; i < n; ++i)
            in.channels[0].samples[i] = std::sin(double(i) * 1e-3) * 1e-3 + double(i % 97) * 1e-9;
        const auto p = path("big.h5");
        write_hdf5_recording(p, in);
        int reports = 0;
        double last = -1;
        Progress prog;
        prog.report = [&](std::string_view, double f) {
            QVERIFY(f >= last);
            last = f;
            ++reports;
        };
        double best = 1e9;
        Recording out;
        for (int rep = 0; rep < 3; ++rep) {
            QElapsedTimer t;
            t.start();
            out = read_recording(p, {}, rep == 0 ? &prog : nullptr);
            best = std::min(best, double(t.nsecsElapsed()) / 1e6);
        }
        qInfo("read 1e7 doubles through the HDF5 helper: best of 3 %.0f ms wall", best);
        QVERIFY(out.channels[0].samples == in.channels[0].samples);
        QCOMPARE(out.sample_rate_hz, 1000.0);
        QVERIFY(reports >= 5);
        QCOMPARE(last, 1.0);
        QFile::remove(QString::fromStdString(p));
    }

    void decompositionRoundTrip() {
        const auto p = path("emd.h5");
        std::vector<std::vector<double>> imfs{
            {1, 2, 3, 4}, {0.5, -0.5, 0.25, -0.25}, {1e-300, 0, 0, 1e300}};
        std::vector<double> residue{9, 8, 7, 6};
        write_hdf5_decomposition(p, imfs, residue, 100.0, "rad/s", R"({"sifting":10})");
        auto [ri, rr] = read_hdf5_decomposition(p);
        QCOMPARE(ri, imfs);
        QCOMPARE(rr, residue);
        QCOMPARE(read_hdf5_string_attribute(p, "/emd", "settings").value_or(""),
                 std::string(R"({"sifting":10})"));
        QCOMPARE(read_hdf5_number_attribute(p, "/emd", "sample_rate_hz").value_or(0), 100.0);
        QCOMPARE(read_hdf5_number_attribute(p, "/emd", "imf_count").value_or(0), 3.0);
        // No IMFs at all is still a valid file.
        write_hdf5_decomposition(p, {}, residue, 100.0, "rad/s", "{}");
        auto [ri2, rr2] = read_hdf5_decomposition(p);
        QVERIFY(ri2.empty());
        QCOMPARE(rr2, residue);
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 write_hdf5_decomposition(p, {{1, 2}}, residue, 1, "", "{}"));
        EXPECT_INPUT_ERROR(read_hdf5_decomposition(path("rec-missing.h5")), "rec-missing.h5",
                           "no such file");
    }

    void failedWriteLeavesTargetUntouched() {
        const auto p = path("keep.h5");
        write_hdf5_recording(p, sample());
        Recording bad = sample();
        bad.channels[1].samples.pop_back();
        QVERIFY_THROWS_EXCEPTION(InputError, write_hdf5_recording(p, bad));
        QCOMPARE(read_recording(p).samples(), std::size_t(5));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 write_hdf5_recording(path("no/such/dir/x.h5"), sample()));
    }
};

QTEST_APPLESS_MAIN(TstHdf5Reader)
#include "tst_hdf5_reader.moc"
