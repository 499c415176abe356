#pragma once
// What a reader may open as a recording, and standard input.
#include <cstddef>
#include <string>
#include <string_view>

namespace gp {

// The INPUT name that means standard input.
inline constexpr const char* kStandardInputName = "-";
// How messages name it.
inline constexpr const char* kStandardInputLabel = "standard input";
// Standard input is held in memory whole: beyond this it must be saved to a file first.
inline constexpr std::size_t kMaxStandardInputBytes = std::size_t(1) << 30;

// Throws InputError naming `path` unless it is a regular file or a folder (a ROS 2 bag), as
// stat() says: a FIFO, a character or block device or a socket would block in open() or be
// read forever, so it is never opened. A missing file is "no such file or folder".
void check_input_file_type(const std::string& path);

// All of standard input, read once (the format is probed in the same buffer, nothing is read
// twice). Throws InputError when it is larger than kMaxStandardInputBytes or cannot be read.
std::string read_standard_input(std::size_t max_bytes = kMaxStandardInputBytes);

// Throws InputError naming `path` when `head` (the file's first bytes) starts with a zstd or LZ4
// frame: a file-compressed bag or recording (rosbag2's compression mode FILE writes *.mcap.zstd)
// that would otherwise be read as text; the message says how to decompress it.
void refuse_compressed_file(const std::string& path, std::string_view head);

}   // namespace gp
