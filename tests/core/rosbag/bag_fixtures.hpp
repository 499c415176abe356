#pragma once
// Test-only writers for tiny ROS 2 bags: a CDR encoder for sensor_msgs/msg/Imu and
// std_msgs/msg/String, a rosbag2 sqlite3 writer and an MCAP writer (chunks uncompressed,
// zstd or lz4 frame; messages inside or outside chunks; CRCs). Written from the specs,
// independently of the reader under test.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <lz4frame.h>
#include <sqlite3.h>
#include <zstd.h>

namespace bagfx {

using Bytes = std::vector<std::uint8_t>;

// ---- CDR -------------------------------------------------------------------------------
class CdrWriter {
public:
    explicit CdrWriter(bool big_endian = false) : be_(big_endian) {
        out_ = {0x00, std::uint8_t(big_endian ? 0x00 : 0x01), 0x00, 0x00};
    }
    template <class T>
    void put(T v) {
        align(sizeof(T));
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));   // host is little-endian (x86-64/arm64)
        if (be_)
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        out_.insert(out_.end(), b, b + sizeof(T));
    }
    void str(const std::string& s) {
        put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
        out_.insert(out_.end(), s.begin(), s.end());
        out_.push_back(0);
    }
    Bytes& bytes() { return out_; }

private:
    void align(std::size_t a) {
        while ((out_.size() - 4) % a) out_.push_back(0);
    }
    bool be_;
    Bytes out_;
};

struct Imu {
    std::int32_t sec = 0;
    std::uint32_t nanosec = 0;
    double wx = 0, wy = 0, wz = 0;
};

inline Bytes imu_cdr(const Imu& m, const std::string& frame = "imu_link", bool big_endian = false) {
    CdrWriter w(big_endian);
    w.put<std::int32_t>(m.sec);
    w.put<std::uint32_t>(m.nanosec);
    w.str(frame);
    const double q[4] = {0, 0, 0, 1};
    for (double v : q) w.put(v);
    for (int i = 0; i < 9; ++i) w.put(0.01 * i);
    w.put(m.wx);
    w.put(m.wy);
    w.put(m.wz);
    for (int i = 0; i < 9; ++i) w.put(-0.5 * i);
    w.put(0.1);
    w.put(0.2);
    w.put(9.81);
    for (int i = 0; i < 9; ++i) w.put(1.5 * i);
    return w.bytes();
}

inline Bytes string_cdr(const std::string& s) {
    CdrWriter w;
    w.str(s);
    return w.bytes();
}

// Samples at `rate_hz` from stamp `t0_sec` with angular velocities that identify the sample.
inline std::vector<Imu> imu_series(std::size_t n, double rate_hz = 200,
                                   std::int32_t t0_sec = 1700000000,
                                   std::uint32_t t0_ns = 123456789) {
    std::vector<Imu> v;
    const auto dt_ns = static_cast<std::int64_t>(1e9 / rate_hz + 0.5);
    for (std::size_t i = 0; i < n; ++i) {
        const std::int64_t t = std::int64_t(t0_sec) * 1000000000 + t0_ns + std::int64_t(i) * dt_ns;
        Imu m;
        m.sec = static_cast<std::int32_t>(t / 1000000000);
        m.nanosec = static_cast<std::uint32_t>(t % 1000000000);
        m.wx = 0.001 * double(i) + 1e-7;
        m.wy = -0.25 + 1.0 / double(i + 3);
        m.wz = 1e-5 * double(i * i) - 3.0;
        v.push_back(m);
    }
    return v;
}

inline std::int64_t stamp_ns(const Imu& m) { return std::int64_t(m.sec) * 1000000000 + m.nanosec; }

// ---- rosbag2 sqlite3 ---------------------------------------------------------------------
struct Topic {
    std::string name, type, format = "cdr";
};
struct Message {
    std::string topic;
    std::int64_t time_ns;
    Bytes data;
};

inline void write_db3(const std::string& path, const std::vector<Topic>& topics,
                      const std::vector<Message>& msgs) {
    std::remove(path.c_str());
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error("sqlite open");
    auto exec = [&](const char* sql) {
        char* err = nullptr;
        if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
            std::string e = err ? err : "?";
            sqlite3_free(err);
            throw std::runtime_error(e);
        }
    };
    exec(
        "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
        "INSERT INTO schema VALUES(4, 'humble');"
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
        " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
        "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,"
        " timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
        "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
        "BEGIN;");
    std::map<std::string, int> ids;
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(
        db,
        "INSERT INTO topics(id, name, type, serialization_format, offered_qos_profiles)"
        " VALUES(?, ?, ?, ?, '')",
        -1, &st, nullptr);
    int id = 1;
    for (const auto& t : topics) {
        sqlite3_bind_int(st, 1, id);
        sqlite3_bind_text(st, 2, t.name.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(st, 3, t.type.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(st, 4, t.format.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_step(st);
        sqlite3_reset(st);
        ids[t.name] = id++;
    }
    sqlite3_finalize(st);
    sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1,
                       &st, nullptr);
    for (const auto& m : msgs) {
        sqlite3_bind_int(st, 1, ids.at(m.topic));
        sqlite3_bind_int64(st, 2, m.time_ns);
        sqlite3_bind_blob(st, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
        sqlite3_step(st);
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    exec("COMMIT;");
    sqlite3_close(db);
}

inline void write_metadata(const std::string& dir, const std::vector<std::string>& files,
                           const std::string& storage = "sqlite3") {
    std::ofstream f(dir + "/metadata.yaml");
    f << "rosbag2_bagfile_information:\n"
         "  version: 5\n"
         "  storage_identifier: "
      << storage
      << "\n"
         "  duration:\n    nanoseconds: 1000000000\n"
         "  starting_time:\n    nanoseconds_since_epoch: 1700000000123456789\n"
         "  message_count: 0\n"
         "  topics_with_message_count:\n"
         "    - topic_metadata:\n        name: /imu\n        type: sensor_msgs/msg/Imu\n"
         "        serialization_format: cdr\n        offered_qos_profiles: \"\"\n"
         "      message_count: 0\n"
         "  compression_format: \"\"\n"
         "  compression_mode: \"\"\n"
         "  relative_file_paths:\n";
    for (const auto& n : files) f << "    - " << n << "\n";
    f << "  files:\n";
    for (const auto& n : files) f << "    - path: " << n << "\n      message_count: 0\n";
}

// ---- MCAP --------------------------------------------------------------------------------
inline std::uint32_t crc32(const Bytes& b, std::uint32_t crc = 0) {
    crc = ~crc;
    for (auto byte : b) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc & 1) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return ~crc;
}

class McapWriter {
public:
    enum class Compression { None, Zstd, Lz4 };
    explicit McapWriter(bool crcs = true) : crcs_(crcs) {
        out_ = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
        Bytes h;
        str(h, "ros2");
        str(h, "gyroprint-test");
        record(out_, 0x01, h);
    }

    // Schema + channel (written at top level, or into the open chunk).
    std::uint16_t channel(const std::string& topic, const std::string& type,
                          const std::string& encoding = "cdr") {
        Bytes s;
        const std::uint16_t sid = ++schemas_;
        u16(s, sid);
        str(s, type);
        str(s, "ros2msg");
        const std::string def = "# definition of " + type;
        u32(s, static_cast<std::uint32_t>(def.size()));
        s.insert(s.end(), def.begin(), def.end());
        record(target(), 0x03, s);
        record(summary_, 0x03, s);
        Bytes c;
        const std::uint16_t cid = ++channels_;
        u16(c, cid);
        u16(c, sid);
        str(c, topic);
        str(c, encoding);
        Bytes meta;
        str(meta, "offered_qos_profiles");
        str(meta, "");
        u32(c, static_cast<std::uint32_t>(meta.size()));
        c.insert(c.end(), meta.begin(), meta.end());
        record(target(), 0x04, c);
        record(summary_, 0x04, c);
        return cid;
    }

    void message(std::uint16_t channel_id, std::uint64_t log_time, const Bytes& data) {
        Bytes m;
        u16(m, channel_id);
        u32(m, seq_++);
        u64(m, log_time);
        u64(m, log_time);
        m.insert(m.end(), data.begin(), data.end());
        record(target(), 0x05, m);
    }

    void begin_chunk(Compression c) {
        in_chunk_ = true;
        comp_ = c;
        chunk_.clear();
    }
    void end_chunk() {
        in_chunk_ = false;
        Bytes compressed;
        std::string name;
        if (comp_ == Compression::None) {
            compressed = chunk_;
        } else if (comp_ == Compression::Zstd && zstd_encoder) {
            name = "zstd";
            compressed = zstd_encoder(chunk_);
        } else if (comp_ == Compression::Zstd) {
            name = "zstd";
            compressed.resize(ZSTD_compressBound(chunk_.size()));
            compressed.resize(ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(),
                                            chunk_.size(), 3));
        } else {
            name = "lz4";
            compressed.resize(LZ4F_compressFrameBound(chunk_.size(), nullptr));
            compressed.resize(LZ4F_compressFrame(compressed.data(), compressed.size(),
                                                 chunk_.data(), chunk_.size(), nullptr));
        }
        Bytes c;
        u64(c, 0);
        u64(c, 0);
        u64(c, declared_uncompressed_size ? declared_uncompressed_size : chunk_.size());
        u32(c, crcs_ ? crc32(chunk_) : 0);
        str(c, name);
        u64(c, compressed.size());
        c.insert(c.end(), compressed.begin(), compressed.end());
        last_chunk_offset = out_.size();
        record(out_, 0x06, c);
        // A Message Index record after the chunk (entries: log_time, offset), as writers do.
        Bytes mi;
        u16(mi, 1);
        u32(mi, 16);
        u64(mi, 0);
        u64(mi, 0);
        record(out_, 0x07, mi);
    }

    // Records a reader must skip: an Attachment and a Metadata record in the data section.
    void extras() {
        Bytes a;
        u64(a, 1);
        u64(a, 2);
        str(a, "calibration.yaml");
        str(a, "text/yaml");
        const std::string body = "bias: [0, 0, 0]\n";
        u64(a, body.size());
        a.insert(a.end(), body.begin(), body.end());
        u32(a, crc32(a));
        record(out_, 0x09, a);
        Bytes m;
        str(m, "rosbag2");
        Bytes map;
        str(map, "serialized_metadata");
        str(map, "{}");
        u32(m, static_cast<std::uint32_t>(map.size()));
        m.insert(m.end(), map.begin(), map.end());
        record(out_, 0x0C, m);
    }

    Bytes finish() {
        Bytes d;
        u32(d, crcs_ ? crc32(out_) : 0);
        record(out_, 0x0F, d);
        // Summary section: repeated schemas and channels plus a Statistics record.
        const std::size_t summary_start = out_.size();
        out_.insert(out_.end(), summary_.begin(), summary_.end());
        Bytes st;
        u64(st, seq_);
        u16(st, schemas_);
        u32(st, channels_);
        u32(st, 0);
        u32(st, 0);
        u32(st, 0);
        u64(st, 0);
        u64(st, 0);
        u32(st, 0);
        record(out_, 0x0B, st);
        Bytes f;
        u64(f, summary_start);
        u64(f, 0);
        out_.push_back(0x02);
        u64(out_, f.size() + 4);
        out_.insert(out_.end(), f.begin(), f.end());
        Bytes summary_bytes(out_.begin() + static_cast<std::ptrdiff_t>(summary_start), out_.end());
        u32(out_, crcs_ ? crc32(summary_bytes) : 0);
        const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
        out_.insert(out_.end(), magic, magic + 8);
        return out_;
    }

    std::size_t last_chunk_offset = 0;
    // Other encoders of zstd chunks (streaming without a content size, several frames), and a
    // chunk record's uncompressed_size other than the truth (0 = the truth).
    std::function<Bytes(const Bytes&)> zstd_encoder;
    std::uint64_t declared_uncompressed_size = 0;

    static void u16(Bytes& b, std::uint16_t v) { put(b, v, 2); }
    static void u32(Bytes& b, std::uint32_t v) { put(b, v, 4); }
    static void u64(Bytes& b, std::uint64_t v) { put(b, v, 8); }
    static void str(Bytes& b, const std::string& s) {
        u32(b, static_cast<std::uint32_t>(s.size()));
        b.insert(b.end(), s.begin(), s.end());
    }

private:
    static void put(Bytes& b, std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) b.push_back(std::uint8_t(v >> (8 * i)));
    }
    static void record(Bytes& b, std::uint8_t op, const Bytes& content) {
        b.push_back(op);
        u64(b, content.size());
        b.insert(b.end(), content.begin(), content.end());
    }
    Bytes& target() { return in_chunk_ ? chunk_ : out_; }

    bool crcs_;
    Bytes out_, chunk_, summary_;
    bool in_chunk_ = false;
    Compression comp_ = Compression::None;
    std::uint16_t schemas_ = 0, channels_ = 0;
    std::uint32_t seq_ = 0;
};

inline void write_file(const std::string& path, const Bytes& b) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}   // namespace bagfx
