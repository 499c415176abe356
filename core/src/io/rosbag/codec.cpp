// CRC32 (the zlib / MCAP polynomial), zstd and lz4-frame decompression, message locations.
#include <array>
#include <memory>
#include <new>
#include <string>

#include <lz4frame.h>
#include <zstd.h>

#include "bag_internal.hpp"

namespace gp::rosbag {
namespace {

constexpr std::uint64_t kMaxDecompressed = std::uint64_t(4) << 30;   // 4 GiB per chunk/message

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
        throw DecodeError(std::string(codec) + ": declared uncompressed size " +
                          std::to_string(out_size) + " bytes is implausibly large");
    try {
        return std::vector<std::uint8_t>(static_cast<std::size_t>(out_size));
    } catch (const std::bad_alloc&) {
        throw DecodeError(std::string(codec) + ": cannot allocate " + std::to_string(out_size) +
                          " bytes for the decompressed data");
    }
}

}   // namespace

std::string describe(const MsgLoc& loc) {
    switch (loc.kind) {
        case MsgLoc::Row:
            return "row id " + std::to_string(loc.a);
        case MsgLoc::Record:
            return "record at byte " + std::to_string(loc.a);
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

namespace {

// Every frame of data[0, size) (concatenated frames are valid zstd, as streaming and parallel
// encoders write them), decompressed by streaming: the output grows only as data is actually
// produced, so a record that declares 4 GiB for a few bytes of input costs what those bytes
// expand to, not 4 GiB of zeros. More than `limit` bytes is an error.
std::vector<std::uint8_t> zstd_stream(const std::uint8_t* data, std::size_t size,
                                      std::uint64_t limit, const std::string& too_large) {
    if (ZSTD_getFrameContentSize(data, size) == ZSTD_CONTENTSIZE_ERROR)
        throw DecodeError("zstd: not a zstd frame");
    std::unique_ptr<ZSTD_DStream, std::size_t (*)(ZSTD_DStream*)> ds(ZSTD_createDStream(),
                                                                     ZSTD_freeDStream);
    if (!ds) throw DecodeError("zstd: out of memory");
    std::vector<std::uint8_t> out, buf(ZSTD_DStreamOutSize());
    ZSTD_inBuffer in{data, size, 0};
    for (;;) {
        ZSTD_outBuffer ob{buf.data(), buf.size(), 0};
        const std::size_t ret = ZSTD_decompressStream(ds.get(), &ob, &in);
        if (ZSTD_isError(ret)) throw DecodeError(std::string("zstd: ") + ZSTD_getErrorName(ret));
        if (out.size() + ob.pos > limit) throw DecodeError(too_large);
        try {
            out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(ob.pos));
        } catch (const std::bad_alloc&) {
            throw DecodeError("zstd: cannot allocate " + std::to_string(out.size() + ob.pos) +
                              " bytes for the decompressed data");
        }
        if (in.pos == in.size && ret == 0) return out;   // every frame complete
        if (in.pos == in.size && ob.pos < ob.size) throw DecodeError("zstd: frame is truncated");
    }
}

// The sum of the frames' content sizes; ZSTD_CONTENTSIZE_UNKNOWN when a frame states none or
// the frames cannot be walked (the decompression then says what is wrong).
unsigned long long stated_size(const std::uint8_t* data, std::size_t size) {
    unsigned long long total = 0;
    while (size > 0) {
        const unsigned long long fcs = ZSTD_getFrameContentSize(data, size);
        const std::size_t frame = ZSTD_findFrameCompressedSize(data, size);
        if (fcs == ZSTD_CONTENTSIZE_UNKNOWN || fcs == ZSTD_CONTENTSIZE_ERROR ||
            ZSTD_isError(frame) || frame == 0)
            return ZSTD_CONTENTSIZE_UNKNOWN;
        total += fcs;
        data += frame;
        size -= frame;
    }
    return total;
}

}   // namespace

std::vector<std::uint8_t> zstd_decompress(const std::uint8_t* data, std::size_t size,
                                          std::uint64_t out_size) {
    if (out_size > kMaxDecompressed)
        throw DecodeError("zstd: declared uncompressed size " + std::to_string(out_size) +
                          " bytes is implausibly large");
    // The frames' own sizes, when they all state one, must add up to the declared size.
    const unsigned long long stated = stated_size(data, size);
    if (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated != out_size)
        throw DecodeError("zstd: frame content size " + std::to_string(stated) +
                          " differs from the declared " + std::to_string(out_size) + " bytes");
    auto out = zstd_stream(data, size, out_size,
                           "zstd: decompressed data is larger than the declared " +
                               std::to_string(out_size) + " bytes");
    if (out.size() != out_size)
        throw DecodeError("zstd: decompressed " + std::to_string(out.size()) +
                          " bytes, expected the declared " + std::to_string(out_size));
    return out;
}

bool is_zstd_frame(const std::uint8_t* data, std::size_t size) {
    return size >= 4 && data[0] == 0x28 && data[1] == 0xB5 && data[2] == 0x2F && data[3] == 0xFD;
}

std::vector<std::uint8_t> zstd_decompress_frame(const std::uint8_t* data, std::size_t size) {
    return zstd_stream(data, size, kMaxDecompressed,
                       "zstd: decompressed data is implausibly large");
}

std::vector<std::uint8_t> lz4_frame_decompress(const std::uint8_t* data, std::size_t size,
                                               std::uint64_t out_size) {
    // LZ4 cannot compress better than about 255:1, so a larger claim is corrupt.
    if (out_size > std::uint64_t(size) * 256 + 1024)
        throw DecodeError("lz4: declared uncompressed size " + std::to_string(out_size) +
                          " bytes is impossible for " + std::to_string(size) + " compressed bytes");
    auto out = allocate(out_size, "lz4");
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
        throw DecodeError("lz4: cannot create a decompression context");
    std::size_t in_pos = 0, out_pos = 0;
    std::string err;
    for (;;) {
        std::size_t dst = out.size() - out_pos;
        std::size_t src = size - in_pos;
        const std::size_t ret =
            LZ4F_decompress(ctx, out.data() + out_pos, &dst, data + in_pos, &src, nullptr);
        if (LZ4F_isError(ret)) {
            err = std::string("lz4: ") + LZ4F_getErrorName(ret);
            break;
        }
        in_pos += src;
        out_pos += dst;
        if (ret == 0) break;   // frame complete
        if (in_pos == size) {
            err = "lz4: frame is truncated";
            break;
        }
        if (src == 0 && dst == 0) {
            err = "lz4: decompressed data is larger than the declared " + std::to_string(out_size) +
                  " bytes";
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

}   // namespace gp::rosbag
