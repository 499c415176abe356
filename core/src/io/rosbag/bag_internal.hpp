#pragma once
// Internal pieces of the ROS 2 bag reader (not installed): message locations, the sink that
// file readers feed, CDR decoding of sensor_msgs/msg/Imu, CRC32 and chunk decompression.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gp::rosbag {

inline constexpr std::string_view kImuType = "sensor_msgs/msg/Imu";

// Where a message sits in its file, for error messages.
struct MsgLoc {
    enum Kind : std::uint8_t { Row, Record, ChunkRecord };
    Kind kind = Row;
    std::uint64_t a = 0;   // Row: row id; Record: byte offset; ChunkRecord: chunk byte offset
    std::uint64_t b = 0;   // ChunkRecord: byte offset inside the decompressed chunk records
};
std::string describe(const MsgLoc& loc);

// What a file reader reports. Topics may be reported more than once (MCAP: one call per
// channel); counts are added up by the sink.
class BagSink {
public:
    virtual ~BagSink() = default;
    virtual void topic(const std::string& name, const std::string& type,
                       const std::string& encoding) = 0;
    virtual void count(const std::string& name, std::size_t n) = 0;
    // Whether message payloads of `name` are needed at all.
    virtual bool wants(const std::string& name) const = 0;
    virtual void message(const std::string& name, std::int64_t recv_time_ns,
                         const std::uint8_t* data, std::size_t size, const MsgLoc& loc) = 0;
};

// rosbag2 sqlite3 storage (one .db3 file).
void scan_db3(const std::string& path, BagSink& sink);
// MCAP file; every record is bounds-checked, CRCs are verified when present.
void scan_mcap(const std::string& path, BagSink& sink);

// Decoding failure inside one message payload; the caller adds the file and message.
class DecodeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImuSample {
    std::int32_t sec = 0;
    std::uint32_t nanosec = 0;
    double wx = 0, wy = 0, wz = 0;
};
// Decodes a CDR (XCDR1, or plain XCDR2) serialized sensor_msgs/msg/Imu including its
// 4-byte encapsulation header. Throws DecodeError.
ImuSample decode_imu_cdr(const std::uint8_t* data, std::size_t size);

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

// Decompress a whole buffer whose uncompressed size is known. Throws DecodeError.
std::vector<std::uint8_t> zstd_decompress(const std::uint8_t* data, std::size_t size,
                                          std::uint64_t out_size);
std::vector<std::uint8_t> lz4_frame_decompress(const std::uint8_t* data, std::size_t size,
                                               std::uint64_t out_size);
// Zstd frame (rosbag2 message compression) of unknown size: uses the frame content size.
bool is_zstd_frame(const std::uint8_t* data, std::size_t size);
std::vector<std::uint8_t> zstd_decompress_frame(const std::uint8_t* data, std::size_t size);

}   // namespace gp::rosbag
