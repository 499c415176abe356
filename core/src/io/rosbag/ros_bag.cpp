// ROS 2 bag front end: finds the storage files of a bag, lists topics, reads the
// angular velocity of a sensor_msgs/msg/Imu topic into a Recording.
#include "gyroprint/io/ros_bag.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "bag_internal.hpp"
#include "common/printable_text.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"
#include "gyroprint/recording/timestamp_check.hpp"

namespace gp {
namespace fs = std::filesystem;
using namespace rosbag;

namespace {

enum class Storage { Db3, Mcap };
struct BagFile {
    std::string path;
    Storage storage;
};

constexpr char kSqliteMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                   'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};
constexpr unsigned char kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

std::optional<Storage> sniff(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    char head[16] = {};
    if (!f.read(head, 8)) return std::nullopt;
    if (std::memcmp(head, kMcapMagic, 8) == 0) return Storage::Mcap;
    if (f.read(head + 8, 8) && std::memcmp(head, kSqliteMagic, 16) == 0) return Storage::Db3;
    return std::nullopt;
}

std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

std::string unquote(std::string s) {
    s = trim(std::move(s));
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
        s = s.substr(1, s.size() - 2);
    return s;
}

// relative_file_paths of rosbag2's metadata.yaml, by a line scan (block or flow list).
std::vector<std::string> metadata_files(const std::string& meta) {
    std::ifstream f(meta);
    if (!f) throw InputError(meta, "cannot open the file");
    std::vector<std::string> out;
    std::string line;
    bool in_list = false;
    while (std::getline(f, line)) {
        const std::string t = trim(line);
        if (!in_list) {
            static constexpr std::string_view key = "relative_file_paths:";
            if (t.compare(0, key.size(), key) != 0) continue;
            const std::string rest = trim(t.substr(key.size()));
            if (!rest.empty() && rest.front() == '[') {
                const auto close = rest.find(']');
                std::string body =
                    rest.substr(1, close == std::string::npos ? std::string::npos : close - 1);
                std::size_t start = 0;
                while (start <= body.size()) {
                    auto comma = body.find(',', start);
                    if (comma == std::string::npos) comma = body.size();
                    std::string item = unquote(body.substr(start, comma - start));
                    if (!item.empty()) out.push_back(item);
                    start = comma + 1;
                }
                return out;
            }
            in_list = true;
            continue;
        }
        if (t.empty() || t.front() == '#') continue;
        if (t.front() != '-') break;
        std::string item = unquote(t.substr(1));
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

// Split bags are named <bag>_0, <bag>_1, ... <bag>_10: in name order _10 would come before _2
// and the messages out of order. Runs of digits compare by value.
bool natural_less(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    while (i < a.size() && j < b.size()) {
        if (digit(a[i]) && digit(b[j])) {
            std::size_t ie = i, je = j;
            while (ie < a.size() && digit(a[ie])) ++ie;
            while (je < b.size() && digit(b[je])) ++je;
            std::size_t is = i, js = j;   // without leading zeros
            while (is + 1 < ie && a[is] == '0') ++is;
            while (js + 1 < je && b[js] == '0') ++js;
            if (ie - is != je - js) return ie - is < je - js;
            if (const int c = a.compare(is, ie - is, b, js, je - js); c != 0) return c < 0;
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j])
                return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
            ++i;
            ++j;
        }
    }
    if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
    return a < b;   // equal by value ("_01" and "_1"): a stable, total order
}

std::vector<BagFile> bag_files(const std::string& path) {
    std::error_code ec;
    fs::path p(path);
    if (p.filename() == "metadata.yaml" && fs::is_regular_file(p, ec)) p = p.parent_path();
    if (!fs::is_directory(p, ec)) {
        if (!fs::exists(p, ec)) throw InputError(path, "no such file or folder");
        check_input_file_type(path);
        auto s = sniff(path);
        if (!s)
            throw InputError(
                path,
                "not a ROS 2 bag (expected a bag folder with metadata.yaml, a rosbag2 .db3 "
                "SQLite file or an MCAP file)");
        return {{path, *s}};
    }
    std::vector<std::string> names;
    const fs::path meta = p / "metadata.yaml";
    if (fs::is_regular_file(meta, ec)) names = metadata_files(meta.string());
    if (names.empty()) {
        for (const auto& e : fs::directory_iterator(p, ec)) {
            const auto ext = e.path().extension();
            if (e.is_regular_file() && (ext == ".db3" || ext == ".mcap"))
                names.push_back(e.path().filename().string());
        }
        std::sort(names.begin(), names.end(), natural_less);
    }
    if (names.empty())
        throw InputError(
            path,
            "not a ROS 2 bag folder (no metadata.yaml listing files, no .db3 or .mcap files)");
    std::vector<BagFile> out;
    for (const auto& n : names) {
        fs::path f = p / n;
        if (!fs::exists(f, ec)) f = p / fs::path(n).filename();   // old bags list "<bag>/<file>"
        const std::string where = meta.string();
        if (fs::path(n).extension() == ".zstd" || fs::path(n).extension() == ".lz4")
            throw InputError(where,
                             "'" + printable_text(n) +
                                 "' is a file-compressed bag (compression mode FILE), which is not "
                                 "supported; run `ros2 bag decompress` first");
        if (!fs::exists(f, ec))
            throw InputError(where, "lists '" + printable_text(n) + "', which does not exist");
        auto s = sniff(f.string());
        if (!s) throw InputError(f.string(), "neither a rosbag2 SQLite file nor an MCAP file");
        out.push_back({f.string(), *s});
    }
    return out;
}

struct TopicEntry {
    std::string name, type, encoding;
    std::size_t messages = 0;
};

struct Series {
    std::vector<std::int64_t> stamp_ns, recv_ns;
    std::vector<double> x, y, z;
    std::vector<MsgLoc> loc;
    std::vector<std::uint32_t> file;
    std::optional<InputError> error;
};

class Collector : public BagSink {
public:
    // wanted: "" and imu_only = no payloads; name = that topic; imu_all = every Imu topic.
    enum class Want { None, Named, AllImu };
    Collector(Want w, std::string name) : want_(w), name_(std::move(name)) {}

    std::vector<BagFile> files;
    std::uint32_t current = 0;
    std::vector<TopicEntry> topics;
    std::map<std::string, Series> series;

    void topic(const std::string& name, const std::string& type,
               const std::string& encoding) override {
        if (index_.count(name)) return;
        index_[name] = topics.size();
        topics.push_back({name, type, encoding, 0});
    }
    void count(const std::string& name, std::size_t n) override {
        auto it = index_.find(name);
        if (it != index_.end()) topics[it->second].messages += n;
    }
    bool wants(const std::string& name) const override {
        switch (want_) {
            case Want::None:
                return false;
            case Want::Named:
            case Want::AllImu: {
                if (want_ == Want::Named && name != name_) return false;
                auto it = index_.find(name);
                return it != index_.end() && topics[it->second].type == kImuType;
            }
        }
        return false;
    }
    void message(const std::string& name, std::int64_t recv, const std::uint8_t* data,
                 std::size_t size, const MsgLoc& loc) override {
        Series& s = series[name];
        if (s.error) return;
        const std::size_t k = s.loc.size();
        try {
            ImuSample m;
            if (is_zstd_frame(data, size)) {   // rosbag2 per-message compression
                const auto raw = zstd_decompress_frame(data, size);
                m = decode_imu_cdr(raw.data(), raw.size());
            } else {
                m = decode_imu_cdr(data, size);
            }
            s.stamp_ns.push_back(std::int64_t(m.sec) * 1000000000 + std::int64_t(m.nanosec));
            s.recv_ns.push_back(recv);
            s.x.push_back(m.wx);
            s.y.push_back(m.wy);
            s.z.push_back(m.wz);
            s.loc.push_back(loc);
            s.file.push_back(current);
        } catch (const DecodeError& e) {
            s.error.emplace(where(name, k, current, loc),
                            std::string("cannot decode sensor_msgs/msg/Imu: ") + e.what());
        }
    }

    std::string where(const std::string& topic_name, std::size_t k, std::uint32_t file,
                      const MsgLoc& loc) const {
        return files[file].path + ": message index " + std::to_string(k) + " of " + topic_name +
               " (" + describe(loc) + ")";
    }

    void scan_all() {
        for (current = 0; current < files.size(); ++current) {
            if (files[current].storage == Storage::Db3)
                scan_db3(files[current].path, *this);
            else
                scan_mcap(files[current].path, *this);
        }
    }

private:
    Want want_;
    std::string name_;
    std::map<std::string, std::size_t> index_;
};

std::string topic_list(const std::vector<TopicEntry>& topics, bool imu_only) {
    std::string s;
    for (const auto& t : topics) {
        if (imu_only && t.type != kImuType) continue;
        if (!s.empty()) s += ", ";
        s += printable_text(t.name) + " (" +
             (t.type.empty() ? std::string("no schema") : printable_text(t.type)) + ", " +
             std::to_string(t.messages) + (t.messages == 1 ? " message)" : " messages)");
    }
    return s.empty() ? std::string("none") : s;
}

std::string label_of(const std::string& path) {
    fs::path p = fs::path(path).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    if (p.filename() == "metadata.yaml") p = p.parent_path();
    std::error_code ec;
    return fs::is_directory(p, ec) ? p.filename().string() : p.stem().string();
}

}   // namespace

std::vector<BagTopic> list_bag_topics(const std::string& path) {
    Collector c(Collector::Want::None, {});
    c.files = bag_files(path);
    c.scan_all();
    std::vector<BagTopic> out;
    for (const auto& t : c.topics) out.push_back({t.name, t.type, t.messages});
    return out;
}

Recording read_bag_recording(const std::string& path, const std::string& topic,
                             const ReadOptions& opts) {
    Collector c(topic.empty() ? Collector::Want::AllImu : Collector::Want::Named, topic);
    c.files = bag_files(path);
    c.scan_all();

    const TopicEntry* sel = nullptr;
    if (!topic.empty()) {
        for (const auto& t : c.topics)
            if (t.name == topic) sel = &t;
        if (!sel)
            throw InputError(path,
                             "no topic '" + printable_text(topic) +
                                 "' in the bag; available topics: " + topic_list(c.topics, false));
        if (sel->type != kImuType)
            throw InputError(
                path,
                "topic " + printable_text(topic) + " has type " +
                    (sel->type.empty() ? "(no schema)" : printable_text(sel->type)) +
                    ", expected sensor_msgs/msg/Imu; Imu topics: " + topic_list(c.topics, true));
    } else {
        std::vector<const TopicEntry*> imu;
        for (const auto& t : c.topics)
            if (t.type == kImuType) imu.push_back(&t);
        if (imu.empty())
            throw InputError(path, "no sensor_msgs/msg/Imu topic in the bag; topics: " +
                                       topic_list(c.topics, false));
        if (imu.size() > 1)
            throw InputError(path, "several sensor_msgs/msg/Imu topics: " +
                                       topic_list(c.topics, true) + "; choose one with --topic");
        sel = imu.front();
    }
    if (sel->encoding != "cdr")
        throw InputError(path, "topic " + printable_text(sel->name) + " is serialized as '" +
                                   printable_text(sel->encoding) + "', only 'cdr' is supported");

    Series& s = c.series[sel->name];
    if (s.error) throw *s.error;
    const std::size_t n = s.loc.size();
    if (n < 2)
        throw InputError(path, "topic " + printable_text(sel->name) + " has " + std::to_string(n) +
                                   (n == 1 ? " message" : " messages") + "; expected at least 2");

    Recording rec;
    rec.source = path;
    rec.label = opts.label.empty() ? label_of(path) : opts.label;

    const bool no_stamps =
        std::all_of(s.stamp_ns.begin(), s.stamp_ns.end(), [](std::int64_t v) { return v == 0; });
    const auto& ns = no_stamps ? s.recv_ns : s.stamp_ns;
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i)
        t[i] = static_cast<double>(ns[i] - ns[0]) * 1e-9;   // exact offsets first

    // Channel selection.
    static const char* const kNames[3] = {"angular_velocity.x", "angular_velocity.y",
                                          "angular_velocity.z"};
    std::vector<int> axes;
    if (opts.columns.empty()) axes = {0, 1, 2};
    for (const auto& col : opts.columns) {
        int a = -1;
        for (int k = 0; k < 3; ++k) {
            const std::string letter(1, char('x' + k));
            if (col == kNames[k] || col == letter || col == std::to_string(k + 1)) a = k;
        }
        if (a < 0)
            throw InputError(
                path, "no channel '" + col +
                          "' in an Imu topic; expected angular_velocity.x/.y/.z, x/y/z or 1-3");
        if (std::find(axes.begin(), axes.end(), a) == axes.end()) axes.push_back(a);
    }
    std::vector<double>* src[3] = {&s.x, &s.y, &s.z};
    std::vector<std::vector<double>> data;
    for (int a : axes) data.push_back(std::move(*src[a]));
    for (std::size_t ch = 0; ch < data.size(); ++ch)
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(data[ch][i]))
                throw InputError(c.where(sel->name, i, s.file[i], s.loc[i]),
                                 std::string("non-finite ") + kNames[axes[ch]] + " value");

    std::vector<std::vector<double>*> ptrs;
    for (auto& d : data) ptrs.push_back(&d);
    TimestampCheckOptions tco;
    tco.gaps = opts.gaps;
    const std::string name = sel->name;
    rec.timing = check_timestamps(t, ptrs, tco, [&](std::size_t i) {
        i = std::min(i, n - 1);
        return c.where(name, i, s.file[i], s.loc[i]);
    });
    if (no_stamps)
        rec.timing.warnings.insert(
            rec.timing.warnings.begin(),
            "every header.stamp of " + name + " is zero; used the bag's recording timestamps");
    rec.sample_rate_hz = 1.0 / rec.timing.median_dt_s;
    const RateUnit unit = opts.unit.value_or(RateUnit::RadPerSec);
    for (std::size_t ch = 0; ch < data.size(); ++ch)
        rec.channels.push_back(Channel{kNames[axes[ch]], unit, std::move(data[ch])});
    return rec;
}

bool looks_like_bag(const std::string& path) {
    try {
        std::error_code ec;
        fs::path p(path);
        if (fs::is_directory(p, ec)) return fs::is_regular_file(p / "metadata.yaml", ec);
        if (!fs::is_regular_file(p, ec)) return false;
        if (p.filename() == "metadata.yaml") return true;
        const auto s = sniff(path);
        if (!s) return false;
        return *s == Storage::Mcap || p.extension() == ".db3";
    } catch (...) { return false; }
}

}   // namespace gp
