#include "gyroprint/io/recording_reader.hpp"

#include <fstream>
#include <string_view>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"

namespace gp {

namespace {
std::string first_bytes(const std::string& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string head(n, '\0');
    if (!in) return {};
    in.read(head.data(), static_cast<std::streamsize>(n));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
}

}   // namespace

Recording read_recording(const std::string& path, const ReadOptions& opts,
                         const Progress* progress) {
    check_input_file_type(path);
    const std::string head = first_bytes(path, 8);
    if (head == std::string_view("\x89HDF\r\n\x1a\n", 8)) {
        if (opts.accelerometers)
            throw InputError(
                path, "accelerometer columns are read from text recordings (CSV, EuRoC, ...) only");
        return read_hdf5_recording(path, opts, progress);
    }
    refuse_compressed_file(path, head);
    return read_text_recording(path, opts, progress);
}

Recording read_recording_bytes(std::string bytes, const std::string& name, const ReadOptions& opts,
                               const Progress* progress) {
    const auto starts = [&](std::string_view magic) {
        return std::string_view(bytes).substr(0, magic.size()) == magic;
    };
    if (starts("\x89HDF\r\n\x1a\n"))
        throw InputError(
            name, "HDF5 data cannot be read from a stream; save it to a file and give its name");
    if (starts("\x89MCAP") || starts(std::string_view("SQLite format 3\0", 16)))
        throw InputError(
            name, "a ROS 2 bag cannot be read from a stream; save it to a file and give its name");
    refuse_compressed_file(name, std::string_view(bytes).substr(0, 8));
    return read_text_recording_bytes(std::move(bytes), name, opts, progress);
}

}   // namespace gp
