#include "gyroprint/io/atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "gyroprint/common/error.hpp"

namespace gp {
namespace {

std::string temporary_name(const std::string& path) {
    std::random_device rd;
    return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd() % 1000000);
}

void rename_over(const std::string& tmp, const std::string& path) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp.c_str());
        throw InputError(path, std::string("cannot replace file: ") + std::strerror(err));
    }
}

} // namespace

void write_path_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp)>& writer) {
    const std::string tmp = temporary_name(path);
    try {
        writer(tmp);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
    rename_over(tmp, path);
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& writer) {
    write_path_atomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path, std::string("cannot create file: ") + std::strerror(errno));
        writer(out);
        out.flush();
        if (!out) throw InputError(path, "write failed (disk full or I/O error)");
        out.close();
        if (out.fail()) throw InputError(path, "write failed while closing the file");
    });
}

} // namespace gp
