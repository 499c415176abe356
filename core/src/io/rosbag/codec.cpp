// CRC32 (the zlib / MCAP polynomial), zstd and lz4-frame decompression, message locations.
#include <array>
#include <new>

#include <lz4frame.h>
#include <zstd.h>

#include "bag_internal.hpp"

namespace gp::rosbag {
namespace {

constexpr std::uint64_t kMaxDecompressed = std::uint64_t(4) << 30; // 4 GiB per chunk/message

std::array<std::uint32_t, 256> make_crc_table() {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[i] = c;
    }
    return t;
}

std::vector<std::uint8_t> allocate(std::uint64_t out_size, const char* codec) {
    if (out_size > kMaxDecompressed)
        throw DecodeError(std::string(codec) + ": declared uncompressed size " + std::to_string(out_size) +
                          " bytes is implausibly large");
    try {
        return std::vector<std::uint8_t>(static_cast<std::size_t>(out_size));
    } catch (const std::bad_alloc&) {
        throw DecodeError(std::string(codec) + ": cannot allocate " + std::to_string(out_size) +
                          " bytes for the decompressed data");
    }
}

} // namespace

std::string describe(const MsgLoc& loc) {
    switch (loc.kind) {
    case MsgLoc::Row: return "row id " + std::to_string(loc.a);
    case MsgLoc::Record: return "record at byte " + std::to_string(loc.a);
    case MsgLoc::ChunkRecord:
        return "chunk at byte " + std::to_string(loc.a) + ", byte " + std::to_string(loc.b) +
               " of its decompressed records";
    }
    return {};
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
    static const auto table = make_crc_table();
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

std::vector<std::uint8_t> zstd_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t out_size) {
    const unsigned long long fcs = ZSTD_getFrameContentSize(data, size);
    if (fcs == ZSTD_CONTENTSIZE_ERROR) throw DecodeError("zstd: not a zstd frame");
    if (fcs != ZSTD_CONTENTSIZE_UNKNOWN && fcs != out_size)
        throw DecodeError("zstd: frame content size " + std::to_string(fcs) + " differs from the declared " +
                          std::to_string(out_size) + " bytes");
    auto out = allocate(out_size, "zstd");
    const std::size_t r = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(r)) throw DecodeError(std::string("zstd: ") + ZSTD_getErrorName(r));
    if (r != out_size)
        throw DecodeError("zstd: decompressed " + std::to_string(r) + " bytes, expected " + std::to_string(out_size));
    return out;
}

bool is_zstd_frame(const std::uint8_t* data, std::size_t size) {
    return size >= 4 && data[0] == 0x28 && data[1] == 0xB5 && data[2] == 0x2F && data[3] == 0xFD;
}

std::vector<std::uint8_t> zstd_decompress_frame(const std::uint8_t* data, std::size_t size) {
    const unsigned long long fcs = ZSTD_getFrameContentSize(data, size);
    if (fcs == ZSTD_CONTENTSIZE_ERROR) throw DecodeError("zstd: not a zstd frame");
    if (fcs == ZSTD_CONTENTSIZE_UNKNOWN) {
        // Streaming decompression into a growing buffer.
        std::vector<std::uint8_t> out;
        ZSTD_DStream* ds = ZSTD_createDStream();
        if (!ds) throw DecodeError("zstd: out of memory");
        ZSTD_inBuffer in{data, size, 0};
        std::vector<std::uint8_t> buf(ZSTD_DStreamOutSize());
        std::size_t ret = 1;
        while (ret != 0) {
            ZSTD_outBuffer ob{buf.data(), buf.size(), 0};
            ret = ZSTD_decompressStream(ds, &ob, &in);
            if (ZSTD_isError(ret)) {
                ZSTD_freeDStream(ds);
                throw DecodeError(std::string("zstd: ") + ZSTD_getErrorName(ret));
            }
            out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(ob.pos));
            if (out.size() > kMaxDecompressed) {
                ZSTD_freeDStream(ds);
                throw DecodeError("zstd: decompressed data is implausibly large");
            }
            if (ret != 0 && in.pos == in.size && ob.pos < ob.size) {
                ZSTD_freeDStream(ds);
                throw DecodeError("zstd: frame is truncated");
            }
        }
        ZSTD_freeDStream(ds);
        return out;
    }
    return zstd_decompress(data, size, fcs);
}

std::vector<std::uint8_t> lz4_frame_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t out_size) {
    // LZ4 cannot compress better than about 255:1, so a larger claim is corrupt.
    if (out_size > std::uint64_t(size) * 256 + 1024)
        throw DecodeError("lz4: declared uncompressed size " + std::to_string(out_size) + " bytes is impossible for " +
                          std::to_string(size) + " compressed bytes");
    auto out = allocate(out_size, "lz4");
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
        throw DecodeError("lz4: cannot create a decompression context");
    std::size_t in_pos = 0, out_pos = 0;
    std::string err;
    for (;;) {
        std::size_t dst = out.size() - out_pos;
        std::size_t src = size - in_pos;
        const std::size_t ret = LZ4F_decompress(ctx, out.data() + out_pos, &dst, data + in_pos, &src, nullptr);
        if (LZ4F_isError(ret)) {
            err = std::string("lz4: ") + LZ4F_getErrorName(ret);
            break;
        }
        in_pos += src;
        out_pos += dst;
        if (ret == 0) break; // frame complete
        if (in_pos == size) {
            err = "lz4: frame is truncated";
            break;
        }
        if (src == 0 && dst == 0) {
            err = "lz4: decompressed data is larger than the declared " + std::to_string(out_size) + " bytes";
            break;
        }
    }
    LZ4F_freeDecompressionContext(ctx);
    if (!err.empty()) throw DecodeError(err);
    if (out_pos != out_size)
        throw DecodeError("lz4: decompressed " + std::to_string(out_pos) + " bytes, expected " +
                          std::to_string(out_size));
    return out;
}

} // namespace gp::rosbag
