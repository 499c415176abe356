// Import profiles (EuRoC/Kalibr, Xsens MT Manager, PX4 sensor_combined, generic): detection,
// columns, units, time bases, labels and the override, on the samples in tests/data/profiles.
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdio>

#include "gyroprint/io/import_profile.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "io_test_util.hpp"

using namespace gp;
using iotest::expect_input_error;
using iotest::write_file;

namespace {
std::string sample(const char* name) {
    return std::string(GYROPRINT_TEST_DATA) + "/profiles/" + name;
}
bool near(double a, double b, double rel) { return std::abs(a / b - 1) < rel; }

// An Xsens export with PacketCounter only (100 Hz) whose counter jumps from `drop_at` on.
std::string xsens_counter_text(int rows, int drop_at, int dropped) {
    std::string t =
        "// General information:\n//  MT Manager version: 2022.0.0\n// Update Rate: 100.0Hz\n"
        "PacketCounter\tGyr_X\tGyr_Y\tGyr_Z\n";
    int pc = 65530;
    for (int i = 0; i < rows; ++i) {
        if (i == drop_at) pc += dropped;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%d\t0.%03d\t-0.%03d\t0.5\n", pc % 65536, i, i);
        t += buf;
        ++pc;
    }
    return t;
}
}   // namespace

class TstImportProfiles : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

private slots:
    void names() {
        QCOMPARE(parse_import_profile("AUTO"), std::optional<ImportProfile>(ImportProfile::Auto));
        QCOMPARE(parse_import_profile("euroc"), std::optional<ImportProfile>(ImportProfile::Euroc));
        QCOMPARE(parse_import_profile("kalibr"),
                 std::optional<ImportProfile>(ImportProfile::Euroc));
        QCOMPARE(parse_import_profile("Xsens"), std::optional<ImportProfile>(ImportProfile::Xsens));
        QCOMPARE(parse_import_profile("px4"), std::optional<ImportProfile>(ImportProfile::Px4));
        QCOMPARE(parse_import_profile("generic"),
                 std::optional<ImportProfile>(ImportProfile::Generic));
        QVERIFY(!parse_import_profile("ulog"));
        for (auto p : {ImportProfile::Auto, ImportProfile::Generic, ImportProfile::Euroc,
                       ImportProfile::Xsens, ImportProfile::Px4})
            QCOMPARE(parse_import_profile(profile_name(p)), std::optional<ImportProfile>(p));
    }

    void detection() {
        QCOMPARE(detect_import_profile(sample("euroc_imu0.csv")), ImportProfile::Euroc);
        QCOMPARE(detect_import_profile(sample("xsens_mtmanager.txt")), ImportProfile::Xsens);
        QCOMPARE(detect_import_profile(sample("xsens_packetcounter_degs.txt")),
                 ImportProfile::Xsens);
        QCOMPARE(detect_import_profile(sample("px4_sensor_combined.csv")), ImportProfile::Px4);
        QCOMPARE(detect_import_profile(std::string(GYROPRINT_TEST_DATA) + "/euroc_imu0_sample.csv"),
                 ImportProfile::Euroc);
        auto g = write_file(dir, "g.csv", "time,gx,gy\n0,1,2\n0.01,3,4\n");
        QCOMPARE(detect_import_profile(g), ImportProfile::Generic);
        QCOMPARE(read_recording(g).detected_profile, std::string("generic"));
        // The preview shows the profile's time column (SampleTimeFine is not a generic time name).
        QCOMPARE(preview_text(sample("xsens_mtmanager.txt")).time_column, 1);
    }

    void euroc() {
        Recording r = read_recording(sample("euroc_imu0.csv"));
        QCOMPARE(r.detected_profile, std::string("euroc"));
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[0].name, std::string("w_RS_S_x"));
        QCOMPARE(r.channels[1].name, std::string("w_RS_S_y"));
        QCOMPARE(r.channels[2].name, std::string("w_RS_S_z"));
        for (const auto& c : r.channels) QCOMPARE(c.unit, RateUnit::RadPerSec);
        QCOMPARE(r.channels[0].samples[0], -0.00237557186942987);
        QCOMPARE(r.channels[2].samples[0], 0.00530506286751097);
        QCOMPARE(r.samples(), std::size_t(160));
        QVERIFY(near(r.sample_rate_hz, 200.0, 1e-3));
        QVERIFY(r.timing.warnings.empty());   // accelerometer columns ignored silently
        QCOMPARE(r.label, std::string("euroc_imu0"));
    }

    void kalibrColumns() {
        auto p = write_file(dir, "imu0.csv",
                            "timestamp,omega_x,omega_y,omega_z,alpha_x,alpha_y,alpha_z\n"
                            "1000000000,0.1,0.2,0.3,9.8,0,0\n1005000000,0.4,0.5,0.6,9.8,0,0\n"
                            "1010000000,0.7,0.8,0.9,9.8,0,0\n");
        Recording r = read_recording(p);
        QCOMPARE(r.detected_profile, std::string("euroc"));
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[1].name, std::string("omega_y"));
        QCOMPARE(r.channels[1].unit, RateUnit::RadPerSec);
        QCOMPARE(r.channels[2].samples, (std::vector<double>{0.3, 0.6, 0.9}));
        QVERIFY(near(r.sample_rate_hz, 200.0, 1e-9));   // ns, not s
        QVERIFY(r.timing.warnings.empty());
    }

    void xsensSampleTimeFine() {
        Recording r = read_recording(sample("xsens_mtmanager.txt"));
        QCOMPARE(r.detected_profile, std::string("xsens"));
        QCOMPARE(r.label, std::string("0123456789"));   // DeviceId
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[0].name, std::string("Gyr_X"));
        QCOMPARE(r.channels[2].name, std::string("Gyr_Z"));
        for (const auto& c : r.channels) QCOMPARE(c.unit, RateUnit::RadPerSec);
        // Both counters wrap in the middle of the file (SampleTimeFine at 2^32, PacketCounter at 2^16).
        QCOMPARE(r.samples(), std::size_t(160));
        QVERIFY(near(r.sample_rate_hz, 100.0, 1e-9));
        QVERIFY(r.timing.jitter_rms_s < 1e-12);
        QVERIFY2(r.timing.warnings.empty(),
                 r.timing.warnings.empty() ? "" : r.timing.warnings[0].c_str());
        QCOMPARE(r.channels[0].samples.back(), 0.0045);
        QCOMPARE(r.channels[1].samples.back(), -0.000982);
        // An explicit label wins over the DeviceId.
        ReadOptions o;
        o.label = "bench A";
        QCOMPARE(read_recording(sample("xsens_mtmanager.txt"), o).label, std::string("bench A"));
    }

    void xsensPacketCounterDegPerSec() {
        Recording r = read_recording(sample("xsens_packetcounter_degs.txt"));
        QCOMPARE(r.detected_profile, std::string("xsens"));
        QCOMPARE(r.label, std::string("03880A2B"));
        QCOMPARE(r.channels.size(), std::size_t(3));
        // Axis order x, y, z whatever the column order; Roll/Pitch/Yaw/StatusWord ignored.
        QCOMPARE(r.channels[0].name, std::string("Gyr_X"));
        QCOMPARE(r.channels[1].name, std::string("Gyr_Y"));
        QCOMPARE(r.channels[2].name, std::string("Gyr_Z"));
        for (const auto& c : r.channels)
            QCOMPARE(c.unit, RateUnit::DegPerSec);   // "Rate of turn unit: deg/s"
        QCOMPARE(r.channels[0].samples[0], -0.10222);
        QCOMPARE(r.channels[1].samples[0], 0.02934);
        QCOMPARE(r.channels[2].samples[0], -0.10449);
        QCOMPARE(r.samples(), std::size_t(160));
        QVERIFY(near(r.sample_rate_hz, 400.0, 1e-9));   // PacketCounter x preamble Update Rate
        QVERIFY(r.timing.warnings.empty());
    }

    void xsensDroppedPackets() {
        auto p = write_file(dir, "drop.txt", xsens_counter_text(40, 20, 3));
        std::string msg =
            expect_input_error([&] { read_recording(p); }, "drop.txt:25", "3 dropped packets");
        QVERIFY2(msg.find("gap of 40 ms") != std::string::npos, msg.c_str());
        ReadOptions o;
        o.gaps = GapPolicy::Interpolate;
        Recording r = read_recording(p, o);
        QCOMPARE(r.samples(), std::size_t(43));
        QCOMPARE(r.timing.gaps_filled, std::size_t(3));
        bool named = false;
        for (const auto& w : r.timing.warnings)
            named = named || w.find("3 dropped packets") != std::string::npos;
        QVERIFY(named);
        QVERIFY(near(r.sample_rate_hz, 100.0, 1e-9));
        // No drops: the counter wraps from 65535 to 0 without a gap.
        auto ok = write_file(dir, "wrap.txt", xsens_counter_text(40, -1, 0));
        QCOMPARE(read_recording(ok).samples(), std::size_t(40));
    }

    void xsensWithoutRate() {
        auto p =
            write_file(dir, "norate.txt",
                       "// MT Manager version: 2022.0.0\nPacketCounter\tGyr_X\n1\t0.1\n2\t0.2\n");
        QVERIFY(
            !expect_input_error([&] { read_recording(p); }, "norate.txt:2", "Update Rate").empty());
        ReadOptions o;
        o.rate_hz = 50;
        QVERIFY(near(read_recording(p, o).sample_rate_hz, 50.0, 1e-12));
        auto nogyr = write_file(dir, "nogyr.txt", "PacketCounter\tAcc_X\n1\t0.1\n2\t0.2\n");
        QVERIFY(
            !expect_input_error([&] { read_recording(nogyr); }, "nogyr.txt:1", "Gyr_X").empty());
    }

    void px4() {
        Recording r = read_recording(sample("px4_sensor_combined.csv"));
        QCOMPARE(r.detected_profile, std::string("px4"));
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[0].name, std::string("x"));
        QCOMPARE(r.channels[1].name, std::string("y"));
        QCOMPARE(r.channels[2].name, std::string("z"));
        for (const auto& c : r.channels) QCOMPARE(c.unit, RateUnit::RadPerSec);
        QCOMPARE(r.channels[0].samples[0], 0.00229248342);
        QCOMPARE(r.channels[2].samples.back(), -0.00290927807);
        QCOMPARE(r.samples(), std::size_t(160));
        QVERIFY(near(r.sample_rate_hz, 250.0, 1e-3));   // timestamp in us
        QVERIFY(r.timing.warnings.empty());
        QCOMPARE(r.label, std::string("px4_sensor_combined"));
    }

    void overrideGeneric() {
        ReadOptions o;
        o.profile = ImportProfile::Generic;
        // The generic rules read "timestamp" as seconds: 4000 s between samples, 0.00025 Hz. That
        // is implausible for a gyro (docs/reliability.md): an error naming the column and the
        // unit that fits (microseconds, 250 Hz), instead of the silent 1/4000 Hz of before.
        QVERIFY(
            !expect_input_error(
                 [&] { read_recording(sample("px4_sensor_combined.csv"), o); },
                 "px4_sensor_combined.csv:1",
                 "the time column 1 (\"timestamp\") shows a median interval of 4000 s (0.00025 Hz)")
                 .empty());
        QVERIFY(!expect_input_error([&] { read_recording(sample("px4_sensor_combined.csv"), o); },
                                    "px4_sensor_combined.csv:1",
                                    "look like microseconds (that would be 250 Hz)")
                     .empty());
        // With the time unit given, the generic rules read it.
        o.time_unit = TimeUnit::Microseconds;
        Recording r = read_recording(sample("px4_sensor_combined.csv"), o);
        o.time_unit.reset();
        QCOMPARE(r.detected_profile, std::string("generic"));
        QVERIFY(near(r.sample_rate_hz, 250.0, 1e-3));
        QVERIFY(r.channels.size() > 3);   // every numeric column, in deg/s
        QCOMPARE(r.channels[0].name, std::string("gyro_rad[0]"));
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerSec);
        // The same file through the forced px4 profile.
        o.profile = ImportProfile::Px4;
        QVERIFY(
            near(read_recording(sample("px4_sensor_combined.csv"), o).sample_rate_hz, 250.0, 1e-3));
        // Forcing a profile the header does not fit names what is missing.
        o.profile = ImportProfile::Xsens;
        QVERIFY(!expect_input_error([&] { read_recording(sample("px4_sensor_combined.csv"), o); },
                                    "px4_sensor_combined.csv:1", "Gyr_X")
                     .empty());
        o.profile = ImportProfile::Px4;
        QVERIFY(!expect_input_error([&] { read_recording(sample("euroc_imu0.csv"), o); },
                                    "euroc_imu0.csv:1", "gyro_rad")
                     .empty());
    }

    void explicitOptionsWinOverTheProfile() {
        ReadOptions o;
        o.columns = {"gyro_rad[2]"};
        o.time_unit = TimeUnit::Milliseconds;
        Recording r = read_recording(sample("px4_sensor_combined.csv"), o);
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].name, std::string("z"));
        QVERIFY(near(r.sample_rate_hz, 0.25, 1e-3));
        ReadOptions u;
        u.unit = RateUnit::DegPerSec;
        for (const auto& c : read_recording(sample("xsens_mtmanager.txt"), u).channels)
            QCOMPARE(c.unit, RateUnit::DegPerSec);
    }
};

QTEST_APPLESS_MAIN(TstImportProfiles)
#include "tst_import_profiles.moc"
