// CDR decoding of sensor_msgs/msg/Imu (OMG CDR / XCDR1 as written by ROS 2 rmw layers).
//
// Layout after the 4-byte encapsulation header (alignment is relative to the first byte
// after that header, each primitive aligned to its own size, capped at 8 for XCDR1 and 4
// for XCDR2):
//   std_msgs/Header: int32 stamp.sec, uint32 stamp.nanosec, string frame_id
//                    (uint32 length including the NUL, then the bytes)
//   float64 orientation[4], float64 orientation_covariance[9]
//   float64 angular_velocity[3], float64 angular_velocity_covariance[9]
//   float64 linear_acceleration[3], float64 linear_acceleration_covariance[9]
#include <bit>
#include <cstdio>
#include <cstring>
#include <utility>

#include "bag_internal.hpp"

namespace gp::rosbag {
namespace {

class CdrReader {
public:
    CdrReader(const std::uint8_t* p, std::size_t n, bool little, std::size_t max_align)
        : p_(p), n_(n), little_(little), max_align_(max_align) {}

    template <class T>
    T read(const char* what) {
        align(sizeof(T));
        need(sizeof(T), what);
        unsigned char b[sizeof(T)];
        std::memcpy(b, p_ + pos_, sizeof(T));
        if (little_ != (std::endian::native == std::endian::little))
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        T v;
        std::memcpy(&v, b, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }

    void skip_string(const char* what) {
        const auto len = read<std::uint32_t>(what);
        if (len > n_ - pos_)
            throw DecodeError(std::string("CDR string length ") + std::to_string(len) + " of " +
                              what + " at payload byte " + std::to_string(pos_ - 4) +
                              " exceeds the " + std::to_string(n_ - pos_) +
                              " bytes left in the message");
        pos_ += len;
    }

    std::size_t pos() const { return pos_; }

private:
    void align(std::size_t size) {
        const std::size_t a = size < max_align_ ? size : max_align_;
        const std::size_t np = (pos_ + a - 1) / a * a;
        pos_ = np <= n_ ? np : n_ + 1;   // past the end: the following need() fails
    }
    void need(std::size_t k, const char* what) {
        if (pos_ > n_ || k > n_ - pos_)
            throw DecodeError(std::string("message ends inside ") + what + " (payload is " +
                              std::to_string(n_) + " bytes, field needs " + std::to_string(k) +
                              " bytes at payload byte " + std::to_string(pos_ > n_ ? n_ : pos_) +
                              ")");
    }

    const std::uint8_t* p_;
    std::size_t n_;
    std::size_t pos_ = 0;
    bool little_;
    std::size_t max_align_;
};

}   // namespace

ImuSample decode_imu_cdr(const std::uint8_t* data, std::size_t size) {
    if (size < 4)
        throw DecodeError("message of " + std::to_string(size) +
                          " bytes is shorter than the CDR encapsulation header");
    const unsigned rep = (unsigned(data[0]) << 8) | data[1];
    bool little = false;
    std::size_t max_align = 8;
    switch (rep) {
        case 0x0000:
            little = false;
            break;   // CDR_BE
        case 0x0001:
            little = true;
            break;   // CDR_LE
        case 0x0006:
            little = false;
            max_align = 4;
            break;   // PLAIN_CDR2_BE
        case 0x0007:
            little = true;
            max_align = 4;
            break;   // PLAIN_CDR2_LE
        default: {
            char buf[96];
            std::snprintf(buf, sizeof buf,
                          "unsupported CDR encapsulation 0x%02x 0x%02x (expected 0x00 0x01 CDR "
                          "little-endian)",
                          data[0], data[1]);
            throw DecodeError(buf);
        }
    }
    CdrReader r(data + 4, size - 4, little, max_align);
    ImuSample s;
    s.sec = r.read<std::int32_t>("header.stamp.sec");
    s.nanosec = r.read<std::uint32_t>("header.stamp.nanosec");
    r.skip_string("header.frame_id");
    for (int i = 0; i < 4; ++i) (void)r.read<double>("orientation");
    for (int i = 0; i < 9; ++i) (void)r.read<double>("orientation_covariance");
    s.wx = r.read<double>("angular_velocity.x");
    s.wy = r.read<double>("angular_velocity.y");
    s.wz = r.read<double>("angular_velocity.z");
    for (int i = 0; i < 9; ++i) (void)r.read<double>("angular_velocity_covariance");
    for (int i = 0; i < 3; ++i) (void)r.read<double>("linear_acceleration");
    for (int i = 0; i < 9; ++i) (void)r.read<double>("linear_acceleration_covariance");
    return s;
}

}   // namespace gp::rosbag
