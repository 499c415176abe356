// Project and library versions (build_info.hpp).
#include "gyroprint/common/build_info.hpp"

#include <Eigen/Core>
#include <H5public.h>
#include <lz4.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <tbb/version.h>
#include <zstd.h>

#ifndef GYROPRINT_VERSION
#define GYROPRINT_VERSION "unknown"
#endif

namespace gp {
namespace {

std::string dotted(long a, long b, long c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

std::string or_unknown(const char* s) {
    return (s && *s) ? std::string(s) : std::string("unknown");
}

std::string hdf5_runtime() {
    unsigned maj = 0, min = 0, rel = 0;
    if (H5get_libversion(&maj, &min, &rel) < 0) return "unknown";
    return dotted(maj, min, rel);
}

std::string compiler() {
#if defined(__clang__)
    return "Clang " + dotted(__clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
    return "GCC " + dotted(__GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
    return "unknown";
#endif
}

}   // namespace

std::string_view version() { return GYROPRINT_VERSION; }

std::vector<LibraryVersion> core_library_versions() {
    return {
        {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
        {"HDF5", hdf5_runtime()},
        {"oneTBB", or_unknown(TBB_runtime_version())},
        {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                 NLOHMANN_JSON_VERSION_PATCH)},
        {"SQLite", or_unknown(sqlite3_libversion())},
        {"zstd", or_unknown(ZSTD_versionString())},
        {"lz4", or_unknown(LZ4_versionString())},
        {"compiler", compiler()},
    };
}

}   // namespace gp
