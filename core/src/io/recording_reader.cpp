#include "gyroprint/io/recording_reader.hpp"

#include <cstring>
#include <fstream>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"

namespace gp {

namespace {
bool has_hdf5_signature(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    char sig[8] = {};
    in.read(sig, 8);
    return in.gcount() == 8 && std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0;
}
} // namespace

Recording read_recording(const std::string& path, const ReadOptions& opts, const Progress* progress) {
    check_input_file_type(path);
    if (has_hdf5_signature(path)) {
        if (opts.accelerometers)
            throw InputError(path, "accelerometer columns are read from text recordings (CSV, EuRoC, ...) only");
        return read_hdf5_recording(path, opts, progress);
    }
    return read_text_recording(path, opts, progress);
}

Recording read_recording_bytes(std::string bytes, const std::string& name, const ReadOptions& opts,
                               const Progress* progress) {
    const auto starts = [&](std::string_view magic) { return std::string_view(bytes).substr(0, magic.size()) == magic; };
    if (starts("\x89HDF\r\n\x1a\n"))
        throw InputError(name, "HDF5 data cannot be read from a stream; save it to a file and give its name");
    if (starts("\x89MCAP") || starts(std::string_view("SQLite format 3\0", 16)))
        throw InputError(name, "a ROS 2 bag cannot be read from a stream; save it to a file and give its name");
    return read_text_recording_bytes(std::move(bytes), name, opts, progress);
}

} // namespace gp
