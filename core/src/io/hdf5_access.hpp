#pragma once
// Private to the core's HDF5 code (io/hdf5_*.cpp): how it calls the libhdf5 C API. Every call
// is made under h5_mutex(), through owning handles, with libhdf5's own error printing off; a
// read announces its steps through the hooks of the current read (hdf5_internal.hpp), so that
// the helper process can tell where libhdf5 was when it crashed or hung.
#include <hdf5.h>

#include <mutex>
#include <string>

#include "io/hdf5_internal.hpp"

namespace gp::h5 {

// The serial HDF5 build is not thread-safe: one lock for every HDF5 call of the core.
std::recursive_mutex& h5_mutex();

// Sets the hooks of the current in-process read (the helper's frames) for its lifetime; null
// outside one. Reads are serialized by h5_mutex, so one pointer is enough.
struct HookScope {
    explicit HookScope(const h5sandbox::Hooks* h);
    ~HookScope();
    HookScope(const HookScope&) = delete;
    HookScope& operator=(const HookScope&) = delete;
};

// The step the current read is about to take, and the fraction of its sample data read.
void step(const std::string& what);
void read_progress(double fraction);

// Also the first HDF5 call of the process, so that H5dont_atexit() still takes effect: a file
// whose close failed (the disk full while its metadata was flushed) stays in libhdf5's table,
// and libhdf5 1.10's exit cleanup crashes on it (SIGSEGV in H5F__close_cb). Every file is
// closed explicitly, so that cleanup has nothing else to do.
void silence_hdf5();

// Owning hid_t.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer c) : id_(id), close_(c) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = o.id_;
            close_ = o.close_;
            o.id_ = -1;
        }
        return *this;
    }
    ~Handle() { reset(); }
    void reset() {
        if (id_ >= 0 && close_) close_(id_);
        id_ = -1;
    }
    hid_t get() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

// "path: dataset /x", the `where` of an InputError about a dataset.
std::string ds_where(const std::string& path, const std::string& ds);

// Absolute object paths: a leading '/', no trailing one ("/" = the root group).
std::string normalize_path(std::string p);
std::string parent_of(const std::string& p);
std::string base_of(const std::string& p);

// True if every component of `p` exists as a link.
bool link_exists(hid_t file, const std::string& p);

// Opens `path` read-only; InputError when it does not exist or is not HDF5.
Handle open_file(const std::string& path);

}   // namespace gp::h5
