#include "gyroprint/io/recording_reader.hpp"

#include <cstring>
#include <fstream>

#include "gyroprint/common/error.hpp"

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
    if (has_hdf5_signature(path)) {
        return read_hdf5_recording(path, opts, progress);
    }
    return read_text_recording(path, opts, progress);
}

} // namespace gp
