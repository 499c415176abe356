// The core's use of the libhdf5 C API (hdf5_access.hpp): the lock, the hooks of the current
// read, error printing off, object paths, opening a file.
#include "io/hdf5_access.hpp"

#include <filesystem>

#include "gyroprint/common/error.hpp"

namespace gp::h5 {
namespace {

// Hooks of the current in-process read; null outside one.
const h5sandbox::Hooks* g_hooks = nullptr;

}   // namespace

std::recursive_mutex& h5_mutex() {
    static std::recursive_mutex m;
    return m;
}

HookScope::HookScope(const h5sandbox::Hooks* h) { g_hooks = h; }
HookScope::~HookScope() { g_hooks = nullptr; }

void step(const std::string& what) {
    if (g_hooks && g_hooks->step) g_hooks->step(what);
}

void read_progress(double fraction) {
    if (g_hooks && g_hooks->progress) g_hooks->progress(fraction);
}

void silence_hdf5() {
    static const bool once = [] {
        H5dont_atexit();
        return true;
    }();
    (void)once;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string ds_where(const std::string& path, const std::string& ds) {
    return path + ": dataset " + ds;
}

std::string normalize_path(std::string p) {
    if (p.empty() || p.front() != '/') p = "/" + p;
    while (p.size() > 1 && p.back() == '/') p.pop_back();
    return p;
}

std::string parent_of(const std::string& p) {
    auto i = p.rfind('/');
    return (i == 0 || i == std::string::npos) ? "/" : p.substr(0, i);
}

std::string base_of(const std::string& p) {
    auto i = p.rfind('/');
    return i == std::string::npos ? p : p.substr(i + 1);
}

bool link_exists(hid_t file, const std::string& p) {
    if (p == "/") return true;
    std::size_t pos = 1;
    while (true) {
        std::size_t next = p.find('/', pos);
        std::string part = p.substr(0, next);
        if (H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0) return false;
        if (next == std::string::npos) return true;
        pos = next + 1;
    }
}

Handle open_file(const std::string& path) {
    silence_hdf5();
    if (!std::filesystem::exists(path)) throw InputError(path, "cannot open file: no such file");
    step("opening the file");
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
        throw InputError(path, "cannot open as HDF5: the file is truncated, corrupt or not HDF5");
    return Handle(f, H5Fclose);
}

}   // namespace gp::h5
