#include "gyroprint/io/input_source.hpp"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "gyroprint/common/error.hpp"

namespace gp {

void check_input_file_type(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR)
            throw InputError(path, "cannot open file: no such file or folder");
        throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
    }
    if (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) return;
    const char* kind = S_ISFIFO(st.st_mode)   ? "a named pipe (FIFO)"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw InputError(
        path,
        std::string("is ") + kind + ", expected a recording file or a ROS 2 bag folder" +
            (S_ISFIFO(st.st_mode) ? " (to read a pipe, give - and send the data to standard input)"
                                  : ""));
}

std::string read_standard_input(std::size_t max_bytes) {
    std::string data;
    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw InputError(kStandardInputLabel,
                             std::string("cannot read: ") + std::strerror(errno));
        }
        if (n == 0) break;
        if (data.size() + static_cast<std::size_t>(n) > max_bytes)
            throw InputError(kStandardInputLabel,
                             "more than " + std::to_string(max_bytes >> 20) +
                                 " MiB; save the data to a file and give its name");
        data.append(chunk, static_cast<std::size_t>(n));
    }
    return data;
}

void refuse_compressed_file(const std::string& path, std::string_view head) {
    const auto starts = [&](std::string_view magic) {
        return head.substr(0, magic.size()) == magic;
    };
    const char* kind = starts("\x28\xb5\x2f\xfd")   ? "zstd"
                       : starts("\x04\x22\x4d\x18") ? "LZ4"
                                                    : nullptr;
    if (!kind) return;
    throw InputError(
        path,
        std::string("a ") + kind +
            "-compressed file (a bag written with compression mode FILE?); decompress it first "
            "(ros2 bag decompress for a bag, or " +
            (kind[0] == 'z' ? "zstd -d" : "lz4 -d") + ") and read the result");
}

}   // namespace gp
