#pragma once
// What this build of Gyroprint is: the project version and the versions of the libraries the
// core engine uses, for `gyroprint-cli --version` and the GUI's About box.
//
// Versions are taken at run time wherever the library can tell (HDF5 H5get_libversion, oneTBB
// TBB_runtime_version, sqlite3_libversion, ZSTD_versionString, LZ4_versionString), so they name
// the shared libraries actually loaded, not only the headers compiled against. Header-only
// libraries (Eigen, nlohmann_json) and the compiler report their compile-time versions.
// The commit is not here: it is a define on app/cli/main.cpp (and the GUI's about code) only, so
// the core is not rebuilt for every commit.
#include <string>
#include <string_view>
#include <vector>

namespace gp {

// One library and its version, e.g. {"HDF5", "1.10.8"}.
struct LibraryVersion {
    std::string name;
    std::string version;
};

// The project version, CMake's PROJECT_VERSION (e.g. "0.1.0").
std::string_view version();

// In this order: Eigen, HDF5, oneTBB, nlohmann_json, SQLite, zstd, lz4, compiler.
// Names are exactly these strings; the compiler's version is e.g. "GCC 12.2.0".
// Never empty; a library that cannot report its version gives "unknown".
std::vector<LibraryVersion> core_library_versions();

}   // namespace gp

// The same API under the project's long name: gyroprint::version() == gp::version().
namespace gyroprint {
using gp::core_library_versions;
using gp::LibraryVersion;
using gp::version;
}   // namespace gyroprint
