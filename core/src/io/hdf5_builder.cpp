// Writing Gyroprint HDF5 files: Hdf5Builder and write_hdf5_file (hdf5_writer.hpp).
#include <hdf5.h>

#include <algorithm>
#include <cerrno>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/atomic_write.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "io/hdf5_access.hpp"

#ifndef GYROPRINT_VERSION
#define GYROPRINT_VERSION "unknown"
#endif

namespace gp {
using namespace h5;
namespace {

// libhdf5 reports a failed write without its cause; the cause a user can act on is in errno,
// left by the failed pwrite.
std::string write_failure(const std::string& what) {
    const int err = errno;
    std::string s = "cannot write HDF5 " + what;
    if (err == ENOSPC || err == EDQUOT)
        s += ": the disk is full";
    else if (err == EFBIG)
        s += ": the file is too large for this file system or limit";
    return s;
}

void h5check(herr_t r, const std::string& target, const std::string& what) {
    if (r < 0) throw InputError(target, write_failure(what));
}
hid_t h5check_id(hid_t id, const std::string& target, const std::string& what) {
    if (id < 0) throw InputError(target, write_failure(what));
    return id;
}

void ensure_groups(hid_t file, const std::string& p, const std::string& target) {
    // Creates every group of `p` (p itself included).
    std::size_t pos = 1;
    while (pos <= p.size()) {
        std::size_t next = p.find('/', pos);
        std::string part = p.substr(0, next);
        if (part.size() > 1 && H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0) {
            Handle g(
                h5check_id(H5Gcreate2(file, part.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           target, "group " + part),
                H5Gclose);
        }
        if (next == std::string::npos) break;
        pos = next + 1;
    }
}

Handle utf8_string_type() {
    Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t.get(), H5T_VARIABLE);
    H5Tset_cset(t.get(), H5T_CSET_UTF8);
    return t;
}

void write_attr(hid_t file, const std::string& target, const std::string& object,
                const std::string& name, hid_t type, hid_t memtype, const void* data, hsize_t n,
                bool scalar) {
    std::string obj = normalize_path(object);
    if (obj != "/" && !link_exists(file, obj)) ensure_groups(file, obj, target);
    Handle o(h5check_id(H5Oopen(file, obj.c_str(), H5P_DEFAULT), target, "object " + obj),
             H5Oclose);
    if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
    Handle sp(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle a(h5check_id(H5Acreate2(o.get(), name.c_str(), type, sp.get(), H5P_DEFAULT, H5P_DEFAULT),
                        target, "attribute " + obj + "@" + name),
             H5Aclose);
    h5check(H5Awrite(a.get(), memtype, data), target, "attribute " + obj + "@" + name);
}

}   // namespace

// ---- Hdf5Builder ------------------------------------------------------------------------

void Hdf5Builder::group(const std::string& g) {
    std::lock_guard lock(h5_mutex());
    ensure_groups(static_cast<hid_t>(file_), normalize_path(g), target_);
}

void Hdf5Builder::matrix(const std::string& dataset, const double* data, std::size_t rows,
                         std::size_t cols) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[2] = {rows, cols};
    Handle sp(H5Screate_simple(2, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (rows * cols > 0)
        h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), target_,
                "dataset " + ds);
}

// Row by row from each row's own storage (a hyperslab of the file space per row): no staging
// copy of the whole matrix (the IMFs of 1e6 samples are 150 MB).
void Hdf5Builder::matrix(const std::string& dataset, const std::vector<std::vector<double>>& rows) {
    const std::size_t r = rows.size(), c = rows.empty() ? 0 : rows.front().size();
    for (const auto& row : rows)
        if (row.size() != c)
            throw InputError(target_,
                             "cannot write HDF5 dataset " + dataset + ": rows differ in length");
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[2] = {r, c};
    Handle sp(H5Screate_simple(2, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (r * c == 0) return;
    hsize_t row_dims[1] = {c};
    Handle mem(H5Screate_simple(1, row_dims, nullptr), H5Sclose);
    for (std::size_t k = 0; k < r; ++k) {
        const hsize_t start[2] = {k, 0}, count[2] = {1, c};
        h5check(H5Sselect_hyperslab(sp.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
                target_, "dataset " + ds);
        h5check(
            H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mem.get(), sp.get(), H5P_DEFAULT, rows[k].data()),
            target_, "dataset " + ds);
    }
}

void Hdf5Builder::growing_matrix(const std::string& dataset, std::size_t cols) {
    if (cols == 0)
        throw InputError(target_, "cannot write HDF5 dataset " + dataset + " without columns");
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols};
    // One row per chunk (a chunk holds at most 4 GiB: 2^26 doubles, then rows span chunks).
    hsize_t chunk[2] = {1, std::min<hsize_t>(cols, hsize_t(1) << 26)};
    Handle sp(H5Screate_simple(2, dims, maxdims), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    h5check(H5Pset_chunk(dcpl.get(), 2, chunk), target_, "dataset " + ds);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT,
                                   dcpl.get(), H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
}

void Hdf5Builder::append_row(const std::string& dataset, const double* row, std::size_t cols) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    Handle d(h5check_id(H5Dopen2(file, ds.c_str(), H5P_DEFAULT), target_, "dataset " + ds),
             H5Dclose);
    hsize_t dims[2] = {0, 0};
    {
        Handle sp(H5Dget_space(d.get()), H5Sclose);
        H5Sget_simple_extent_dims(sp.get(), dims, nullptr);
    }
    if (dims[1] != cols)
        throw InputError(target_,
                         "cannot write HDF5 dataset " + dataset + ": rows differ in length");
    const hsize_t grown[2] = {dims[0] + 1, cols};
    h5check(H5Dset_extent(d.get(), grown), target_, "dataset " + ds);
    Handle sp(H5Dget_space(d.get()), H5Sclose);
    const hsize_t start[2] = {dims[0], 0}, count[2] = {1, cols};
    h5check(H5Sselect_hyperslab(sp.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), target_,
            "dataset " + ds);
    hsize_t row_dims[1] = {cols};
    Handle mem(H5Screate_simple(1, row_dims, nullptr), H5Sclose);
    h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mem.get(), sp.get(), H5P_DEFAULT, row), target_,
            "dataset " + ds);
}

void Hdf5Builder::vector(const std::string& dataset, const std::vector<double>& v) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[1] = {v.size()};
    Handle sp(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (!v.empty())
        h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                target_, "dataset " + ds);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, double v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
               &v, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, long long v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_STD_I64LE, H5T_NATIVE_LLONG,
               &v, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name,
                            const std::vector<double>& v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
               v.data(), v.size(), false);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name,
                            const std::string& v) {
    std::lock_guard lock(h5_mutex());
    Handle t = utf8_string_type();
    const char* p = v.c_str();
    write_attr(static_cast<hid_t>(file_), target_, object, name, t.get(), t.get(), &p, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name,
                            const std::vector<std::string>& v) {
    std::lock_guard lock(h5_mutex());
    Handle t = utf8_string_type();
    std::vector<const char*> ptrs;
    for (const auto& s : v) ptrs.push_back(s.c_str());
    write_attr(static_cast<hid_t>(file_), target_, object, name, t.get(), t.get(), ptrs.data(),
               ptrs.size(), false);
}

void write_hdf5_file(const std::string& path, const std::string& kind,
                     const std::function<void(Hdf5Builder&)>& build) {
    write_path_atomically(path, [&](const std::string& tmp) {
        Handle f;
        {
            std::lock_guard lock(h5_mutex());
            silence_hdf5();
            f = Handle(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
            if (!f.ok())
                throw InputError(path, "cannot create HDF5 file (folder missing or not writable?)");
        }
        try {
            Hdf5Builder b(static_cast<long long>(f.get()), path);
            b.group("/gyroprint");
            b.attribute("/gyroprint", "format_version", kHdf5FormatVersion);
            b.attribute("/gyroprint", "software", std::string("Gyroprint ") + GYROPRINT_VERSION);
            b.attribute("/gyroprint", "kind", kind);
            build(b);
            std::lock_guard lock(h5_mutex());
            errno = 0;
            if (H5Fflush(f.get(), H5F_SCOPE_GLOBAL) < 0)
                throw InputError(path, write_failure("file"));
            f = Handle();
        } catch (...) {
            // Closed here, under the lock, whatever failed; a close that fails too (the disk is
            // still full) leaves the file to libhdf5, which silence_hdf5 keeps from its exit
            // cleanup.
            std::lock_guard lock(h5_mutex());
            f = Handle();
            throw;
        }
    });
}

}   // namespace gp
