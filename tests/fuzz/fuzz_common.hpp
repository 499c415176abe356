#pragma once
// Shared by the file-based fuzz targets: one scratch file per process, rewritten per input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace gpfuzz {

inline const std::string& scratch_path(const char* ext) {
    static const std::string p = [ext] {
        const char* dir = std::getenv("TMPDIR");
        return std::string(dir && *dir ? dir : "/tmp") + "/gyroprint-fuzz-" + std::to_string(::getpid()) + ext;
    }();
    return p;
}

inline bool write_scratch(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

} // namespace gpfuzz
