// ROS 2 bag reading: rosbag2 sqlite3 folders and files, MCAP with uncompressed / zstd / lz4
// chunks and un-chunked messages, exact values and stamps, topic listing, error cases.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

#include "bag_fixtures.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/ros_bag.hpp"

using namespace gp;
using bagfx::Bytes;
using bagfx::Imu;
using bagfx::McapWriter;

namespace {

const std::string kImu = "sensor_msgs/msg/Imu";
const std::string kString = "std_msgs/msg/String";

// Values must match exactly; timestamps relative to the first stamp, rate from the stamps.
void check_values(const Recording& r, const std::vector<Imu>& want, double rate_hz) {
    QCOMPARE(r.channels.size(), std::size_t(3));
    QCOMPARE(r.channels[0].name, std::string("angular_velocity.x"));
    QCOMPARE(r.channels[1].name, std::string("angular_velocity.y"));
    QCOMPARE(r.channels[2].name, std::string("angular_velocity.z"));
    for (const auto& c : r.channels) QCOMPARE(c.unit, RateUnit::RadPerSec);
    QCOMPARE(r.samples(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        QCOMPARE(r.channels[0].samples[i], want[i].wx);
        QCOMPARE(r.channels[1].samples[i], want[i].wy);
        QCOMPARE(r.channels[2].samples[i], want[i].wz);
    }
    QVERIFY(std::fabs(r.sample_rate_hz - rate_hz) < 1e-9 * rate_hz);
    QVERIFY(r.timing.has_time_column);
    QCOMPARE(r.timing.gaps_filled, std::size_t(0));
}

std::vector<bagfx::Message> imu_messages(const std::string& topic, const std::vector<Imu>& v,
                                         bool big_endian = false) {
    std::vector<bagfx::Message> out;
    for (const auto& m : v)
        out.push_back(
            {topic, bagfx::stamp_ns(m) + 1000, bagfx::imu_cdr(m, "imu_link", big_endian)});
    return out;
}

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) { return e.what(); }
    return "(no InputError)";
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

// A standard MCAP: /chatter channel and /imu channel; Imu messages split over the given chunk kinds
// (index -1 = outside any chunk). Returns the bytes.
Bytes mcap_with(const std::vector<Imu>& v, const std::vector<int>& layout, bool crcs = true) {
    McapWriter w(crcs);
    const auto chatter = w.channel("/chatter", kString);
    const auto imu = w.channel("/imu", kImu);
    w.extras();
    const std::size_t per = (v.size() + layout.size() - 1) / layout.size();
    std::size_t i = 0;
    for (int kind : layout) {
        if (kind >= 0) w.begin_chunk(static_cast<McapWriter::Compression>(kind));
        for (std::size_t k = 0; k < per && i < v.size(); ++k, ++i) {
            w.message(imu, std::uint64_t(bagfx::stamp_ns(v[i])), bagfx::imu_cdr(v[i]));
            if (i % 10 == 0)
                w.message(chatter, std::uint64_t(bagfx::stamp_ns(v[i])),
                          bagfx::string_cdr("hello"));
        }
        if (kind >= 0) w.end_chunk();
    }
    return w.finish();
}

}   // namespace

class TstRosBag : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void db3_folder() {
        const std::string bag = path("bag_db3");
        QDir().mkpath(QString::fromStdString(bag));
        const auto v = bagfx::imu_series(100, 200);
        auto msgs = imu_messages("/imu", v);
        for (int i = 0; i < 7; ++i)
            msgs.push_back({"/chatter", 1700000000000000000 + i, bagfx::string_cdr("hi")});
        bagfx::write_db3(bag + "/bag_db3_0.db3", {{"/chatter", kString}, {"/imu", kImu}}, msgs);
        bagfx::write_metadata(bag, {"bag_db3_0.db3"});

        QVERIFY(looks_like_bag(bag));
        QVERIFY(looks_like_bag(bag + "/metadata.yaml"));
        QVERIFY(looks_like_bag(bag + "/bag_db3_0.db3"));

        const auto topics = list_bag_topics(bag);
        QCOMPARE(topics.size(), std::size_t(2));
        QCOMPARE(topics[0].name, std::string("/chatter"));
        QCOMPARE(topics[0].type, kString);
        QCOMPARE(topics[0].messages, std::size_t(7));
        QCOMPARE(topics[1].name, std::string("/imu"));
        QCOMPARE(topics[1].type, kImu);
        QCOMPARE(topics[1].messages, std::size_t(100));

        const auto r = read_bag_recording(bag, "/imu", {});
        check_values(r, v, 200);
        QCOMPARE(r.label, std::string("bag_db3"));
        QCOMPARE(r.source, bag);
        // "" picks the only Imu topic; the .db3 file alone works too.
        check_values(read_bag_recording(bag, "", {}), v, 200);
        const auto f = read_bag_recording(bag + "/bag_db3_0.db3", "", {});
        check_values(f, v, 200);
        QCOMPARE(f.label, std::string("bag_db3_0"));
    }

    void db3_split_and_big_endian() {
        // Two files listed in metadata.yaml are read in order; the second is big-endian CDR.
        const std::string bag = path("split");
        QDir().mkpath(QString::fromStdString(bag));
        const auto v =
            bagfx::imu_series(60, 400, 12, 999000000);   // stamps cross a second boundary
        std::vector<Imu> a(v.begin(), v.begin() + 25), b(v.begin() + 25, v.end());
        bagfx::write_db3(bag + "/split_0.db3", {{"/imu", kImu}}, imu_messages("/imu", a));
        bagfx::write_db3(bag + "/split_1.db3", {{"/imu", kImu}, {"/other", kString}},
                         imu_messages("/imu", b, true));
        bagfx::write_metadata(bag, {"split_0.db3", "split_1.db3"});
        check_values(read_bag_recording(bag, "/imu", {}), v, 400);
        const auto topics = list_bag_topics(bag);
        QCOMPARE(topics.size(), std::size_t(2));
        QCOMPARE(topics[0].messages, std::size_t(60));
        QCOMPARE(topics[1].messages, std::size_t(0));
    }

    void db3_message_compression() {
        // rosbag2 compression_mode MESSAGE: every blob is a zstd frame.
        const std::string db = path("msgzstd.db3");
        const auto v = bagfx::imu_series(20, 100);
        auto msgs = imu_messages("/imu", v);
        for (auto& m : msgs) {
            Bytes c(ZSTD_compressBound(m.data.size()));
            c.resize(ZSTD_compress(c.data(), c.size(), m.data.data(), m.data.size(), 1));
            m.data = c;
        }
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        check_values(read_bag_recording(db, "/imu", {}), v, 100);
    }

    void mcap_layouts_data() {
        QTest::addColumn<std::vector<int>>("layout");
        QTest::newRow("uncompressed chunk") << std::vector<int>{0};
        QTest::newRow("zstd chunk") << std::vector<int>{1};
        QTest::newRow("lz4 chunk") << std::vector<int>{2};
        QTest::newRow("no chunks") << std::vector<int>{-1};
        QTest::newRow("mixed") << std::vector<int>{-1, 0, 1, 2, -1, 2};
    }
    void mcap_layouts() {
        QFETCH(std::vector<int>, layout);
        const auto v = bagfx::imu_series(120, 250);
        const std::string file = path("layout.mcap");
        bagfx::write_file(file, mcap_with(v, layout));
        QVERIFY(looks_like_bag(file));
        const auto topics = list_bag_topics(file);
        QCOMPARE(topics.size(), std::size_t(2));
        QCOMPARE(topics[0].name, std::string("/chatter"));
        QCOMPARE(topics[0].messages, std::size_t(12));
        QCOMPARE(topics[1].name, std::string("/imu"));
        QCOMPARE(topics[1].type, kImu);
        QCOMPARE(topics[1].messages, std::size_t(120));
        check_values(read_bag_recording(file, "/imu", {}), v, 250);
        check_values(read_bag_recording(file, "", {}), v, 250);
    }

    void mcap_without_crcs_in_folder() {
        const std::string bag = path("mcap_bag");
        QDir().mkpath(QString::fromStdString(bag));
        const auto v = bagfx::imu_series(50, 100);
        bagfx::write_file(bag + "/mcap_bag_0.mcap", mcap_with(v, {1, 2}, false));
        bagfx::write_metadata(bag, {"mcap_bag_0.mcap"}, "mcap");
        const auto r = read_bag_recording(bag, "", {});
        check_values(r, v, 100);
        QCOMPARE(r.label, std::string("mcap_bag"));
    }

    void column_selection_and_unit() {
        const std::string file = path("cols.mcap");
        const auto v = bagfx::imu_series(30, 100);
        bagfx::write_file(file, mcap_with(v, {0}));
        ReadOptions o;
        o.columns = {"z", "angular_velocity.x"};
        o.unit = RateUnit::DegPerSec;
        const auto r = read_bag_recording(file, "/imu", o);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].name, std::string("angular_velocity.z"));
        QCOMPARE(r.channels[0].samples[7], v[7].wz);
        QCOMPARE(r.channels[1].samples[7], v[7].wx);
        QCOMPARE(r.channels[0].unit, RateUnit::DegPerSec);
        o.columns = {"w"};
        QVERIFY(contains(error_of([&] { read_bag_recording(file, "/imu", o); }), "no channel 'w'"));
    }

    void topic_errors() {
        const std::string file = path("topics.mcap");
        const auto v = bagfx::imu_series(10, 100);
        McapWriter w;
        const auto a = w.channel("/imu_a", kImu);
        const auto b = w.channel("/imu_b", kImu);
        const auto s = w.channel("/chatter", kString);
        for (const auto& m : v) {
            w.message(a, std::uint64_t(bagfx::stamp_ns(m)), bagfx::imu_cdr(m));
            w.message(b, std::uint64_t(bagfx::stamp_ns(m)), bagfx::imu_cdr(m));
        }
        w.message(s, 1, bagfx::string_cdr("x"));
        bagfx::write_file(file, w.finish());

        auto e = error_of([&] { read_bag_recording(file, "/nope", {}); });
        QVERIFY2(contains(e, "no topic '/nope'") &&
                     contains(e, "/imu_a (sensor_msgs/msg/Imu, 10 messages)") &&
                     contains(e, "/chatter (std_msgs/msg/String, 1 message)"),
                 e.c_str());
        e = error_of([&] { read_bag_recording(file, "", {}); });
        QVERIFY2(contains(e, "several sensor_msgs/msg/Imu topics") && contains(e, "/imu_b") &&
                     !contains(e, "/chatter"),
                 e.c_str());
        e = error_of([&] { read_bag_recording(file, "/chatter", {}); });
        QVERIFY2(contains(e, "has type std_msgs/msg/String"), e.c_str());
        check_values(read_bag_recording(file, "/imu_b", {}), v, 100);

        const std::string db = path("noimu.db3");
        bagfx::write_db3(db, {{"/chatter", kString}}, {{"/chatter", 5, bagfx::string_cdr("x")}});
        e = error_of([&] { read_bag_recording(db, "", {}); });
        QVERIFY2(contains(e, "no sensor_msgs/msg/Imu topic") && contains(e, "/chatter"), e.c_str());
    }

    void truncated_mcap_never_crashes() {
        // Every prefix of small files (chunked uncompressed + loose messages, zstd, lz4).
        const auto v = bagfx::imu_series(12, 100);
        for (const auto& layout :
             {std::vector<int>{0, -1}, std::vector<int>{1}, std::vector<int>{2}}) {
            const Bytes full = mcap_with(v, layout);
            // All short prefixes and the tail; a prime stride in between hits every field kind.
            for (std::size_t n = 0; n < full.size();
                 n += (n < 64 || n + 64 > full.size()) ? 1 : 7) {
                // A fresh name per prefix: truncating an existing file is slow on some file systems.
                const std::string file =
                    path("cut_" + std::to_string(full.size()) + "_" + std::to_string(n) + ".mcap");
                bagfx::write_file(
                    file, Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n)));
                const auto e = error_of([&] { list_bag_topics(file); });
                QVERIFY2(contains(e, file), e.c_str());
                if (n >= 8) QVERIFY2(contains(e, "byte "), e.c_str());
                QFile::remove(QString::fromStdString(file));
            }
        }
        // A record length pointing past the end names the offset.
        Bytes full = mcap_with(v, {0});
        full[8 + 1 + 7] = 0x7F;   // top byte of the Header record's length
        bagfx::write_file(path("len.mcap"), full);
        const auto e = error_of([&] { list_bag_topics(path("len.mcap")); });
        QVERIFY2(contains(e, "byte 8: record 0x01 claims"), e.c_str());
    }

    void random_corruption_is_an_input_error() {
        // Deterministic byte flips over files without CRCs (so the parsers, not the CRC
        // checks, meet the damage): only InputError may come out, never a crash.
        const auto v = bagfx::imu_series(8, 100);
        std::uint64_t rng = 0x9E3779B97F4A7C15ull;
        auto next = [&] {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            return rng;
        };
        int n = 0;
        for (const auto& layout :
             {std::vector<int>{0, -1}, std::vector<int>{1}, std::vector<int>{2}}) {
            const Bytes full = mcap_with(v, layout, false);
            for (int k = 0; k < 150; ++k) {
                Bytes b = full;
                const int flips = 1 + int(next() % 4);
                for (int f = 0; f < flips; ++f)
                    b[next() % b.size()] ^= std::uint8_t(1u << (next() % 8));
                const std::string file = path("fuzz_" + std::to_string(n++) + ".mcap");
                bagfx::write_file(file, b);
                try {
                    (void)read_bag_recording(file, "/imu", {});
                } catch (const InputError&) {}
                try {
                    (void)list_bag_topics(file);
                } catch (const InputError&) {}
                QFile::remove(QString::fromStdString(file));
            }
        }
    }

    void corrupt_chunk_crc() {
        const auto v = bagfx::imu_series(20, 100);
        McapWriter w;
        const auto imu = w.channel("/imu", kImu);
        w.begin_chunk(McapWriter::Compression::None);
        for (const auto& m : v) w.message(imu, 1, bagfx::imu_cdr(m));
        w.end_chunk();
        const std::size_t chunk_at = w.last_chunk_offset;
        Bytes b = w.finish();
        b[chunk_at + 49 + 200] ^= 0x40;   // inside the first message of the chunk (a double)
        const std::string file = path("crc.mcap");
        bagfx::write_file(file, b);
        const auto e = error_of([&] { read_bag_recording(file, "/imu", {}); });
        QVERIFY2(contains(e, "byte " + std::to_string(chunk_at) + ": chunk: chunk CRC mismatch"),
                 e.c_str());

        // Outside chunks the data section CRC catches it; without CRCs the file still reads.
        for (bool crcs : {true, false}) {
            Bytes loose = mcap_with(v, {-1}, crcs);
            const std::size_t at = loose.size() / 3;
            loose[at] ^= 0x01;
            bagfx::write_file(file, loose);
            const auto el = error_of([&] { list_bag_topics(file); });
            if (crcs)
                QVERIFY2(contains(el, "data section CRC mismatch"), el.c_str());
            else
                QVERIFY2(contains(el, "(no InputError)"), el.c_str());
        }

        // Corrupt compressed data is an error too.
        McapWriter z;
        const auto zi = z.channel("/imu", kImu);
        z.begin_chunk(McapWriter::Compression::Zstd);
        for (const auto& m : v) z.message(zi, 1, bagfx::imu_cdr(m));
        z.end_chunk();
        Bytes zb = z.finish();
        zb[z.last_chunk_offset + 9 + 8 + 8 + 8 + 4 + 4 + 4 + 8 + 6] ^= 0xFF;
        bagfx::write_file(file, zb);
        const auto ez = error_of([&] { read_bag_recording(file, "/imu", {}); });
        QVERIFY2(contains(ez, "chunk: ") && contains(ez, file), ez.c_str());
    }

    void corrupt_cdr() {
        auto v = bagfx::imu_series(10, 100);
        auto msgs = imu_messages("/imu", v);
        // frame_id length far beyond the message (bytes 12..15 = string length)
        msgs[3].data[12] = 0xFF;
        msgs[3].data[13] = 0xFF;
        msgs[5].data.resize(60);   // cut inside orientation_covariance
        const std::string db = path("cdr.db3");
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        auto e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(
            contains(e, "message index 3 of /imu (row id 4)") && contains(e, "CDR string length"),
            e.c_str());
        // Listing topics does not decode payloads.
        QCOMPARE(list_bag_topics(db).at(0).messages, std::size_t(10));

        msgs = imu_messages("/imu", v);
        msgs[5].data.resize(60);
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(contains(e, "message index 5") && contains(e, "orientation_covariance"),
                 e.c_str());

        msgs = imu_messages("/imu", v);
        msgs[2].data[0] = 0x00;
        msgs[2].data[1] = 0x03;   // PL_CDR_LE: not a plain struct encoding
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(contains(e, "message index 2") && contains(e, "unsupported CDR encapsulation"),
                 e.c_str());

        // In MCAP the error names the chunk offset.
        McapWriter w;
        const auto imu = w.channel("/imu", kImu);
        w.begin_chunk(McapWriter::Compression::Lz4);
        for (std::size_t i = 0; i < v.size(); ++i) {
            auto d = bagfx::imu_cdr(v[i]);
            if (i == 4) d.resize(20);
            w.message(imu, 1, d);
        }
        w.end_chunk();
        const std::size_t at = w.last_chunk_offset;
        const std::string file = path("cdr.mcap");
        bagfx::write_file(file, w.finish());
        e = error_of([&] { read_bag_recording(file, "/imu", {}); });
        QVERIFY2(
            contains(e, "message index 4 of /imu (chunk at byte " + std::to_string(at) + ", byte "),
            e.c_str());
    }

    void timestamp_errors() {
        auto v = bagfx::imu_series(50, 100);
        auto dup = v;
        dup[17] = dup[16];
        dup[17].wx = 5;
        const std::string db = path("ts.db3");
        bagfx::write_db3(db, {{"/imu", kImu}}, imu_messages("/imu", dup));
        auto e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(contains(e, "message index 17 of /imu") && contains(e, "duplicated timestamp"),
                 e.c_str());

        // Backwards header stamp (received in order).
        auto back = v;
        std::swap(back[30].sec, back[29].sec);
        std::swap(back[30].nanosec, back[29].nanosec);
        auto msgs = imu_messages("/imu", back);
        for (std::size_t i = 0; i < msgs.size(); ++i) msgs[i].time_ns = std::int64_t(i) * 1000;
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(contains(e, "message index 30 of /imu") && contains(e, "backwards"), e.c_str());

        // Gap: error by default, interpolated on request.
        std::vector<Imu> gap;   // v without samples 20..22
        for (std::size_t i = 0; i < v.size(); ++i)
            if (i < 20 || i > 22) gap.push_back(v[i]);
        bagfx::write_file(path("gap.mcap"), mcap_with(gap, {1}));
        e = error_of([&] { read_bag_recording(path("gap.mcap"), "/imu", {}); });
        QVERIFY2(contains(e, "message index 20 of /imu") && contains(e, "gap"), e.c_str());
        ReadOptions o;
        o.gaps = GapPolicy::Interpolate;
        const auto r = read_bag_recording(path("gap.mcap"), "/imu", o);
        QCOMPARE(r.samples(), std::size_t(50));
        QCOMPARE(r.timing.gaps_filled, std::size_t(3));
        QCOMPARE(r.channels[0].samples[23], v[23].wx);

        // Too few messages.
        bagfx::write_db3(db, {{"/imu", kImu}}, imu_messages("/imu", {v[0]}));
        e = error_of([&] { read_bag_recording(db, "/imu", {}); });
        QVERIFY2(contains(e, "has 1 message"), e.c_str());
    }

    void zero_stamps_use_recording_time() {
        auto v = bagfx::imu_series(40, 100);
        auto msgs = imu_messages("/imu", v);
        for (std::size_t i = 0; i < v.size(); ++i) {
            Imu z = v[i];
            z.sec = 0;
            z.nanosec = 0;
            msgs[i].data = bagfx::imu_cdr(z);
            msgs[i].time_ns = 5000000000 + std::int64_t(i) * 2000000;   // 500 Hz receive times
        }
        const std::string db = path("zero.db3");
        bagfx::write_db3(db, {{"/imu", kImu}}, msgs);
        const auto r = read_bag_recording(db, "/imu", {});
        QVERIFY(std::fabs(r.sample_rate_hz - 500) < 1e-6);
        QVERIFY(!r.timing.warnings.empty() && contains(r.timing.warnings.front(), "header.stamp"));
    }

    void not_a_bag() {
        const std::string txt = path("plain.csv");
        bagfx::write_file(txt, Bytes{'t', ',', 'x', '\n'});
        QVERIFY(!looks_like_bag(txt));
        QVERIFY(!looks_like_bag(path("missing.mcap")));
        QVERIFY(!looks_like_bag(path("")));   // temp dir itself: no metadata.yaml
        QVERIFY(contains(error_of([&] { list_bag_topics(txt); }), "not a ROS 2 bag"));
        QVERIFY(contains(error_of([&] { list_bag_topics(path("missing.mcap")); }), "no such file"));
        const std::string empty = path("emptydir");
        QDir().mkpath(QString::fromStdString(empty));
        QVERIFY(contains(error_of([&] { list_bag_topics(empty); }), "not a ROS 2 bag folder"));
        // metadata.yaml naming a missing file
        bagfx::write_metadata(empty, {"gone.db3"});
        QVERIFY(contains(error_of([&] { list_bag_topics(empty); }), "lists 'gone.db3'"));
        // A SQLite file without rosbag2 tables
        const std::string db = path("other.db3");
        {
            sqlite3* d = nullptr;
            sqlite3_open(db.c_str(), &d);
            sqlite3_exec(d, "CREATE TABLE t(x);", nullptr, nullptr, nullptr);
            sqlite3_close(d);
        }
        QVERIFY(contains(error_of([&] { list_bag_topics(db); }), "not a rosbag2 SQLite bag"));
    }

private:
    std::string path(const std::string& name) const {
        return (dir_.path() + "/" + QString::fromStdString(name)).toStdString();
    }
    QTemporaryDir dir_;
};

QTEST_APPLESS_MAIN(TstRosBag)
#include "tst_ros_bag.moc"
