// MCAP reader (https://mcap.dev/spec): magic, then records [opcode u8][length u64][content],
// read sequentially up to the Footer; the summary section is not required. Chunks are
// decompressed (none / zstd / lz4 frame) and their records parsed like top-level ones.
// Every length is checked against what is left of its record or file; problems become
// InputErrors naming the file and the byte offset.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include "bag_internal.hpp"
#include "gyroprint/common/error.hpp"

namespace gp::rosbag {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : std::uint8_t {
    OpHeader = 0x01,
    OpFooter = 0x02,
    OpSchema = 0x03,
    OpChannel = 0x04,
    OpMessage = 0x05,
    OpChunk = 0x06,
    OpMessageIndex = 0x07,
    OpChunkIndex = 0x08,
    OpAttachment = 0x09,
    OpAttachmentIndex = 0x0A,
    OpStatistics = 0x0B,
    OpMetadata = 0x0C,
    OpMetadataIndex = 0x0D,
    OpSummaryOffset = 0x0E,
    OpDataEnd = 0x0F
};

std::string hex(unsigned v) {
    char b[8];
    std::snprintf(b, sizeof b, "0x%02x", v);
    return b;
}

// Bounded little-endian reader over one record's content.
class Cursor {
public:
    Cursor(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
    template <class T>
    T num(const char* field) {
        need(sizeof(T), field);
        T v = 0;
        for (std::size_t i = 0; i < sizeof(T); ++i) v = T(v | (T(p_[pos_ + i]) << (8 * i)));
        pos_ += sizeof(T);
        return v;
    }
    std::string str(const char* field) {
        const auto len = num<std::uint32_t>(field);
        need(len, field);
        std::string s(reinterpret_cast<const char*>(p_ + pos_), len);
        pos_ += len;
        return s;
    }
    void skip_prefixed32(const char* field) {
        const auto len = num<std::uint32_t>(field);
        need(len, field);
        pos_ += len;
    }
    const std::uint8_t* here() const { return p_ + pos_; }
    std::size_t left() const { return n_ - pos_; }
    void need(std::uint64_t k, const char* field) const {
        if (k > n_ - pos_)
            throw DecodeError(std::string("field ") + field + " needs " + std::to_string(k) +
                              " bytes but only " + std::to_string(n_ - pos_) +
                              " are left in the record");
    }
    void advance(std::size_t k) { pos_ += k; }

private:
    const std::uint8_t* p_;
    std::size_t n_;
    std::size_t pos_ = 0;
};

struct McapChannel {
    std::string topic;
};

class Scanner {
public:
    Scanner(const std::string& path, BagSink& sink) : path_(path), sink_(sink) {}

    void run();

private:
    [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
        throw InputError(path_, "byte " + std::to_string(offset) + ": " + what);
    }
    // One record (top level or inside a chunk). `where` names it for errors.
    void record(std::uint8_t op, const std::uint8_t* p, std::size_t n, const MsgLoc& loc,
                bool in_chunk);
    void chunk(const std::uint8_t* p, std::size_t n, std::uint64_t offset);

    const std::string& path_;
    BagSink& sink_;
    std::map<std::uint16_t, std::string> schemas_;   // id -> schema name
    std::map<std::uint16_t, McapChannel> channels_;
    std::map<std::string, std::size_t> counts_;
};

void Scanner::record(std::uint8_t op, const std::uint8_t* p, std::size_t n, const MsgLoc& loc,
                     bool in_chunk) {
    Cursor c(p, n);
    switch (op) {
        case OpSchema: {
            const auto id = c.num<std::uint16_t>("schema.id");
            std::string name = c.str("schema.name");
            (void)c.str("schema.encoding");
            c.skip_prefixed32("schema.data");
            if (id == 0) throw DecodeError("schema id 0 is reserved");
            schemas_[id] = std::move(name);
            break;
        }
        case OpChannel: {
            const auto id = c.num<std::uint16_t>("channel.id");
            const auto schema_id = c.num<std::uint16_t>("channel.schema_id");
            std::string topic = c.str("channel.topic");
            std::string encoding = c.str("channel.message_encoding");
            c.skip_prefixed32("channel.metadata");
            std::string type;
            if (schema_id != 0) {
                auto it = schemas_.find(schema_id);
                if (it == schemas_.end())
                    throw DecodeError("channel " + std::to_string(id) + " (" + topic +
                                      ") refers to schema " + std::to_string(schema_id) +
                                      ", which was not defined before it");
                type = it->second;
            }
            if (channels_.count(id) == 0) {
                sink_.topic(topic, type, encoding);
                channels_[id] = McapChannel{std::move(topic)};
            }
            break;
        }
        case OpMessage: {
            const auto channel_id = c.num<std::uint16_t>("message.channel_id");
            (void)c.num<std::uint32_t>("message.sequence");
            const auto log_time = c.num<std::uint64_t>("message.log_time");
            (void)c.num<std::uint64_t>("message.publish_time");
            auto it = channels_.find(channel_id);
            if (it == channels_.end())
                throw DecodeError("message on channel " + std::to_string(channel_id) +
                                  ", which was not defined before it");
            ++counts_[it->second.topic];
            if (sink_.wants(it->second.topic))
                sink_.message(it->second.topic, static_cast<std::int64_t>(log_time), c.here(),
                              c.left(), loc);
            break;
        }
        case OpHeader:
        case OpFooter:
        case OpChunk:
        case OpDataEnd:
            if (in_chunk) throw DecodeError("record " + hex(op) + " is not allowed inside a chunk");
            break;
        default:
            break;   // indexes, attachments, metadata, statistics, unknown opcodes: skipped
    }
}

void Scanner::chunk(const std::uint8_t* p, std::size_t n, std::uint64_t offset) {
    std::vector<std::uint8_t> buf;
    const std::uint8_t* recs = nullptr;
    std::size_t recs_n = 0;
    try {
        Cursor c(p, n);
        (void)c.num<std::uint64_t>("chunk.message_start_time");
        (void)c.num<std::uint64_t>("chunk.message_end_time");
        const auto usize = c.num<std::uint64_t>("chunk.uncompressed_size");
        const auto ucrc = c.num<std::uint32_t>("chunk.uncompressed_crc");
        const std::string compression = c.str("chunk.compression");
        const auto rlen = c.num<std::uint64_t>("chunk.records");
        c.need(rlen, "chunk.records");
        const auto rl = static_cast<std::size_t>(rlen);
        if (compression.empty()) {
            if (usize != rlen)
                throw DecodeError("uncompressed chunk declares " + std::to_string(usize) +
                                  " bytes but holds " + std::to_string(rlen));
            recs = c.here();
            recs_n = rl;
        } else if (compression == "zstd") {
            buf = zstd_decompress(c.here(), rl, usize);
        } else if (compression == "lz4") {
            buf = lz4_frame_decompress(c.here(), rl, usize);
        } else {
            throw DecodeError("unsupported chunk compression '" + compression +
                              "' (supported: none, zstd, lz4)");
        }
        if (!compression.empty()) {
            recs = buf.data();
            recs_n = buf.size();
        }
        if (ucrc != 0) {
            const std::uint32_t got = crc32(recs, recs_n);
            if (got != ucrc)
                throw DecodeError("chunk CRC mismatch (stored " + std::to_string(ucrc) +
                                  ", computed " + std::to_string(got) + "): the chunk is corrupt");
        }
    } catch (const DecodeError& e) { fail(offset, std::string("chunk: ") + e.what()); }
    std::size_t pos = 0;
    while (pos < recs_n) {
        if (recs_n - pos < 9)
            fail(offset, "chunk: record header at byte " + std::to_string(pos) +
                             " of the decompressed records is cut off");
        const std::uint8_t op = recs[pos];
        std::uint64_t len = 0;
        for (int i = 0; i < 8; ++i) len |= std::uint64_t(recs[pos + 1 + i]) << (8 * i);
        if (len > recs_n - pos - 9)
            fail(offset, "chunk: record " + hex(op) + " at byte " + std::to_string(pos) +
                             " of the decompressed records claims " + std::to_string(len) +
                             " bytes but only " + std::to_string(recs_n - pos - 9) + " are left");
        MsgLoc loc{MsgLoc::ChunkRecord, offset, pos};
        try {
            record(op, recs + pos + 9, static_cast<std::size_t>(len), loc, true);
        } catch (const DecodeError& e) {
            fail(offset, "chunk, record " + hex(op) + " at byte " + std::to_string(pos) +
                             " of its decompressed records: " + e.what());
        }
        pos += 9 + static_cast<std::size_t>(len);
    }
}

void Scanner::run() {
    std::ifstream f(path_, std::ios::binary);
    if (!f) throw InputError(path_, "cannot open the file");
    f.seekg(0, std::ios::end);
    const auto end = static_cast<std::uint64_t>(f.tellg());
    f.seekg(0);
    std::uint8_t magic[8];
    if (end < 8 || !f.read(reinterpret_cast<char*>(magic), 8) || std::memcmp(magic, kMagic, 8) != 0)
        throw InputError(path_, "byte 0: not an MCAP file (missing the MCAP magic)");
    std::uint32_t data_crc = crc32(magic, 8);
    bool in_data = true, have_header = false;
    std::uint64_t pos = 8;
    std::vector<std::uint8_t> buf;
    for (;;) {
        if (pos == end) fail(pos, "the file ends without an MCAP footer (truncated recording?)");
        if (end - pos < 9) fail(pos, "record header cut off: the file is truncated");
        std::uint8_t hdr[9];
        if (!f.read(reinterpret_cast<char*>(hdr), 9)) fail(pos, "read error");
        const std::uint8_t op = hdr[0];
        std::uint64_t len = 0;
        for (int i = 0; i < 8; ++i) len |= std::uint64_t(hdr[1 + i]) << (8 * i);
        if (len > end - pos - 9)
            fail(pos, "record " + hex(op) + " claims " + std::to_string(len) + " bytes but only " +
                          std::to_string(end - pos - 9) +
                          " are left: the file is truncated or corrupt");
        if (!have_header && op != OpHeader)
            fail(pos, "expected the MCAP header record, found " + hex(op));
        have_header = true;
        try {
            buf.resize(static_cast<std::size_t>(len));
        } catch (const std::bad_alloc&) {
            fail(pos, "record of " + std::to_string(len) + " bytes is too large to read");
        }
        if (len && !f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(len)))
            fail(pos, "read error");
        if (op == OpDataEnd && in_data) {
            in_data = false;
            Cursor c(buf.data(), buf.size());
            std::uint32_t stored = 0;
            try {
                stored = c.num<std::uint32_t>("data_end.data_section_crc");
            } catch (const DecodeError& e) { fail(pos, std::string("data end: ") + e.what()); }
            if (stored != 0 && stored != data_crc)
                fail(pos, "data section CRC mismatch (stored " + std::to_string(stored) +
                              ", computed " + std::to_string(data_crc) + "): the file is corrupt");
        } else if (in_data) {
            data_crc = crc32(hdr, 9, data_crc);
            data_crc = crc32(buf.data(), buf.size(), data_crc);
        }
        if (op == OpFooter) {
            std::uint8_t tail[8];
            if (end - pos - 9 - len < 8 || !f.read(reinterpret_cast<char*>(tail), 8) ||
                std::memcmp(tail, kMagic, 8) != 0)
                fail(pos + 9 + len, "missing the closing MCAP magic after the footer");
            break;
        }
        if (op == OpChunk && in_data) {
            chunk(buf.data(), buf.size(), pos);
        } else if (in_data || op == OpSchema || op == OpChannel) {
            // Summary-section schemas/channels repeat the data section's; messages only in data.
            try {
                record(op, buf.data(), buf.size(), MsgLoc{MsgLoc::Record, pos, 0}, false);
            } catch (const DecodeError& e) { fail(pos, "record " + hex(op) + ": " + e.what()); }
        }
        pos += 9 + len;
    }
    for (const auto& [topic, n] : counts_) sink_.count(topic, n);
}

}   // namespace

void scan_mcap(const std::string& path, BagSink& sink) { Scanner(path, sink).run(); }

}   // namespace gp::rosbag
