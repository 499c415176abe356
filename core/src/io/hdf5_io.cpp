// HDF5 recordings and result files through the HDF5 C API (docs/hdf5-layout.md).
#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>

#include <unistd.h>

#include "common/huge_pages.hpp"
#include "common/printable_text.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/atomic_write.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/timestamp_check.hpp"
#include "io/hdf5_internal.hpp"

#ifndef GYROPRINT_VERSION
#define GYROPRINT_VERSION "unknown"
#endif

namespace gp {
namespace {

constexpr long long kFormatVersion = kHdf5FormatVersion;

std::recursive_mutex& h5_mutex() {
    static std::recursive_mutex m;
    return m;
}

// Hooks of the current in-process read (the helper's frames); null outside one. Reads are
// serialized by h5_mutex, so one pointer is enough.
const h5sandbox::Hooks* g_hooks = nullptr;

struct HookScope {
    explicit HookScope(const h5sandbox::Hooks* h) { g_hooks = h; }
    ~HookScope() { g_hooks = nullptr; }
    HookScope(const HookScope&) = delete;
    HookScope& operator=(const HookScope&) = delete;
};

void step(const std::string& what) {
    if (g_hooks && g_hooks->step) g_hooks->step(what);
}

// Also the first HDF5 call of the process, so that H5dont_atexit() still takes effect: a file
// whose close failed (the disk full while its metadata was flushed) stays in libhdf5's table,
// and libhdf5 1.10's exit cleanup crashes on it (SIGSEGV in H5F__close_cb). Every file is
// closed explicitly, so that cleanup has nothing else to do.
void silence_hdf5() {
    static const bool once = [] {
        H5dont_atexit();
        return true;
    }();
    (void)once;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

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

std::string ds_where(const std::string& path, const std::string& ds) { return path + ": dataset " + ds; }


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

// True if every component of `p` exists as a link.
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
    if (f < 0) throw InputError(path, "cannot open as HDF5: the file is truncated, corrupt or not HDF5");
    return Handle(f, H5Fclose);
}

// ---- attributes -----------------------------------------------------------------------

std::optional<double> attr_number(hid_t obj, const char* name) {
    if (H5Aexists(obj, name) <= 0) return std::nullopt;
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return std::nullopt;
    Handle t(H5Aget_type(a.get()), H5Tclose);
    H5T_class_t cls = H5Tget_class(t.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) return std::nullopt;
    Handle s(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(s.get()) != 1) return std::nullopt;
    double v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) return std::nullopt;
    return v;
}

std::optional<std::vector<std::string>> attr_strings(hid_t obj, const char* name) {
    if (H5Aexists(obj, name) <= 0) return std::nullopt;
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return std::nullopt;
    Handle t(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(t.get()) != H5T_STRING) return std::nullopt;
    Handle s(H5Aget_space(a.get()), H5Sclose);
    hssize_t n = H5Sget_simple_extent_npoints(s.get());
    if (n < 1) return std::vector<std::string>{};
    std::vector<std::string> out;
    if (H5Tis_variable_str(t.get()) > 0) {
        Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mt.get(), H5T_VARIABLE);
        H5Tset_cset(mt.get(), H5Tget_cset(t.get()));
        std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
        if (H5Aread(a.get(), mt.get(), buf.data()) < 0) return std::nullopt;
        for (char* c : buf) {
            out.emplace_back(c ? c : "");
            if (c) H5free_memory(c);
        }
    } else {
        std::size_t sz = H5Tget_size(t.get());
        Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mt.get(), sz);
        H5Tset_cset(mt.get(), H5Tget_cset(t.get()));
        std::vector<char> buf(sz * static_cast<std::size_t>(n) + 1, '\0');
        if (H5Aread(a.get(), mt.get(), buf.data()) < 0) return std::nullopt;
        for (hssize_t i = 0; i < n; ++i) {
            const char* c = buf.data() + static_cast<std::size_t>(i) * sz;
            out.emplace_back(c, strnlen(c, sz));
        }
    }
    return out;
}

std::optional<std::string> attr_string(hid_t obj, const char* name) {
    auto v = attr_strings(obj, name);
    if (!v || v->empty()) return std::nullopt;
    return v->front();
}

// Looks for an attribute on the object, then on its parent groups up to the root.
template <class F>
auto attr_up(hid_t file, const std::string& obj_path, F&& get) -> decltype(get(hid_t{})) {
    std::string p = obj_path;
    while (true) {
        Handle o(H5Oopen(file, p.c_str(), H5P_DEFAULT), H5Oclose);
        if (o.ok()) {
            auto v = get(o.get());
            if (v) return v;
        }
        if (p == "/") return {};
        p = parent_of(p);
    }
}

// ---- datasets -------------------------------------------------------------------------

struct DatasetInfo {
    Handle ds;
    int rank = 0;
    hsize_t dims[2] = {0, 0};
};

DatasetInfo open_numeric(hid_t file, const std::string& path, const std::string& name) {
    const std::string w = ds_where(path, name);
    step("looking up dataset " + name);
    if (!link_exists(file, name)) throw InputError(w, "no such dataset in the file");
    step("opening dataset " + name);
    DatasetInfo d;
    // A link that leads nowhere or out of the file is said as such, not as corruption; an
    // external link is not followed, so that a file cannot make the reader open another one.
    H5L_info_t link{};
    if (H5Lget_info(file, name.c_str(), &link, H5P_DEFAULT) >= 0 && link.type != H5L_TYPE_HARD) {
        std::string target(link.type == H5L_TYPE_SOFT || link.type == H5L_TYPE_EXTERNAL ? link.u.val_size : 0, '\0');
        if (!target.empty() && H5Lget_val(file, name.c_str(), target.data(), target.size(), H5P_DEFAULT) < 0) target.clear();
        if (link.type == H5L_TYPE_EXTERNAL) {
            const char* efile = nullptr;
            const char* eobj = nullptr;
            unsigned flags = 0;
            std::string to;
            if (!target.empty() && H5Lunpack_elink_val(target.data(), target.size(), &flags, &efile, &eobj) >= 0 && efile && eobj)
                to = " to " + printable_text(efile) + ":" + printable_text(eobj);
            throw InputError(w, "is an external link" + to +
                                    ", which is not followed; copy the dataset into this file");
        }
        if (link.type == H5L_TYPE_SOFT) {
            Handle probe(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
            if (!probe.ok())
                throw InputError(w, "is a soft link to " + printable_text(target.c_str()) + ", which does not exist in the file");
        } else {
            throw InputError(w, "is a user-defined link, expected a dataset of numbers");
        }
    }
    {
        Handle o(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
        if (!o.ok()) throw InputError(w, "cannot open the object (file truncated or corrupt?)");
        const H5I_type_t type = H5Iget_type(o.get());
        if (type == H5I_GROUP) throw InputError(w, "is a group, expected a dataset of numbers");
        if (type == H5I_DATATYPE) throw InputError(w, "is a named datatype, expected a dataset of numbers");
        if (type != H5I_DATASET) throw InputError(w, "is not a dataset, expected a dataset of numbers");
    }
    d.ds = Handle(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ds.ok()) throw InputError(w, "cannot open the dataset (file truncated or corrupt?)");
    Handle t(H5Dget_type(d.ds.get()), H5Tclose);
    H5T_class_t cls = H5Tget_class(t.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) {
        const char* what = cls == H5T_STRING ? "strings" : cls == H5T_COMPOUND ? "a compound type" : "a non-numeric type";
        throw InputError(w, std::string("holds ") + what + ", expected integer or floating-point numbers");
    }
    Handle s(H5Dget_space(d.ds.get()), H5Sclose);
    d.rank = H5Sget_simple_extent_ndims(s.get());
    if (d.rank < 1 || d.rank > 2)
        throw InputError(w, "has rank " + std::to_string(d.rank) + ", expected a 1-D or 2-D dataset");
    H5Sget_simple_extent_dims(s.get(), d.dims, nullptr);
    // The declared extent must be backed by stored data and fit in memory: a chunked dataset
    // can declare 2^40 rows without storing any (reading it would allocate terabytes or fill
    // RAM with fill values), and a compressed one can expand far beyond the file size.
    const hsize_t cols = d.rank == 2 ? d.dims[1] : 1;
    if (cols != 0 && d.dims[0] > std::numeric_limits<hsize_t>::max() / 8 / cols)
        throw InputError(w, "declares more values than can be addressed (corrupt dimensions?)");
    const hsize_t total = d.dims[0] * cols;
    const hsize_t stored = H5Dget_storage_size(d.ds.get());
    if (total > 0 && stored == 0)
        throw InputError(w, "declares " + std::to_string(total) + " values but stores none (never written?)");
    // Uncompressed data occupies its full size in the file; compressed data expands at most
    // ~1032:1 (deflate's limit, the highest of HDF5's standard filters). More declared than that
    // is a corrupt header (the fuzzer's 1.6 GB allocation from a 4 KB file) or a dataset extended
    // but never written (its tail would read as fill values: silently wrong numbers).
    const std::size_t elem = H5Tget_size(t.get());
    Handle dcpl(H5Dget_create_plist(d.ds.get()), H5Pclose);
    const int filters = dcpl.ok() ? H5Pget_nfilters(dcpl.get()) : 0;
    const long double declared = static_cast<long double>(total) * static_cast<long double>(elem);
    const long double backed = static_cast<long double>(stored) * (filters > 0 ? 1100.0L : 1.0L);
    if (total > 0 && declared > backed)
        throw InputError(w, "declares " + std::to_string(total) + " values (" + std::to_string(static_cast<unsigned long long>(declared)) +
                                " bytes) but the file stores " + std::to_string(stored) + " bytes for it" +
                                (filters > 0 ? " compressed" : "") + " (truncated or corrupt?)");
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 && total > static_cast<hsize_t>(pages) / 8 * static_cast<hsize_t>(page) / 2)
        throw InputError(w, "has " + std::to_string(total) + " values (" + std::to_string(total * 8 >> 20) +
                                " MiB as doubles), more than fits in this machine's memory");
    return d;
}

// Rows per H5Dread: big datasets are read in blocks so that the helper can report progress
// (its parent treats a long silence as a hang).
constexpr hsize_t kBlockRows = hsize_t(1) << 20;

// Reads rows [0, dims[0]) of one column (col >= 0) or of every column (col < 0, row-major)
// into out, block by block.
void read_rows(const DatasetInfo& d, const std::string& w, double* out, long long col) {
    const hsize_t rows = d.dims[0];
    const hsize_t cols = d.rank == 2 ? d.dims[1] : 1;
    const hsize_t width = col >= 0 ? 1 : cols;
    if (rows == 0 || cols == 0) return;
    step("reading " + w.substr(w.rfind(": ") + 2));
    Handle fs(H5Dget_space(d.ds.get()), H5Sclose);
    for (hsize_t r0 = 0; r0 < rows; r0 += kBlockRows) {
        const hsize_t rn = std::min(kBlockRows, rows - r0);
        hsize_t start[2] = {r0, col >= 0 ? static_cast<hsize_t>(col) : 0}, count[2] = {rn, width};
        herr_t sel = H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
        hsize_t mdim[1] = {rn * width};
        Handle ms(H5Screate_simple(1, mdim, nullptr), H5Sclose);
        if (sel < 0 || !ms.ok() ||
            H5Dread(d.ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, out + r0 * width) < 0)
            throw InputError(w, "cannot read the data (file truncated or corrupt)");
        if (g_hooks && g_hooks->progress) g_hooks->progress(static_cast<double>(r0 + rn) / static_cast<double>(rows));
    }
}

void read_all(const DatasetInfo& d, const std::string& w, double* out) { read_rows(d, w, out, -1); }

// Every column of a 2-D dataset into cols[k] (each sized to the rows), one block of rows staged
// at a time: the data is held once, not twice (a row-major copy and the columns).
void read_columns(const DatasetInfo& d, const std::string& w, std::vector<std::vector<double>>& cols) {
    const hsize_t rows = d.dims[0], ncol = d.dims[1];
    if (rows == 0 || ncol == 0) return;
    step("reading " + w.substr(w.rfind(": ") + 2));
    Handle fs(H5Dget_space(d.ds.get()), H5Sclose);
    const hsize_t block = std::min(kBlockRows, rows);
    std::vector<double> buf(static_cast<std::size_t>(block * ncol));
    for (hsize_t r0 = 0; r0 < rows; r0 += kBlockRows) {
        const hsize_t rn = std::min(kBlockRows, rows - r0);
        hsize_t start[2] = {r0, 0}, count[2] = {rn, ncol};
        herr_t sel = H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
        hsize_t mdim[1] = {rn * ncol};
        Handle ms(H5Screate_simple(1, mdim, nullptr), H5Sclose);
        if (sel < 0 || !ms.ok() || H5Dread(d.ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, buf.data()) < 0)
            throw InputError(w, "cannot read the data (file truncated or corrupt)");
        for (hsize_t i = 0; i < rn; ++i)
            for (hsize_t k = 0; k < ncol; ++k) cols[k][r0 + i] = buf[i * ncol + k];
        if (g_hooks && g_hooks->progress) g_hooks->progress(static_cast<double>(r0 + rn) / static_cast<double>(rows));
    }
}

std::vector<double> read_column(const DatasetInfo& d, const std::string& w, hsize_t col) {
    std::vector<double> v(static_cast<std::size_t>(d.dims[0]));
    read_rows(d, w, v.data(), static_cast<long long>(col));
    return v;
}

struct VisitState {
    std::vector<std::string> candidates;
};

herr_t visit_cb(hid_t group, const char* name, const H5L_info_t* info, void* data) {
    if (info->type != H5L_TYPE_HARD) return 0;
    Handle o(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
    if (!o.ok() || H5Iget_type(o.get()) != H5I_DATASET) return 0;
    Handle t(H5Dget_type(o.get()), H5Tclose);
    H5T_class_t cls = H5Tget_class(t.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) return 0;
    Handle s(H5Dget_space(o.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(s.get()) != 1) return 0;
    std::string full = "/" + std::string(name);
    std::string b = base_of(full);
    std::string lb;
    for (char c : b) lb += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lb == "time" || lb == "t" || lb == "timestamp" || lb == "timestamps") return 0;
    static_cast<VisitState*>(data)->candidates.push_back(full);
    return 0;
}

std::string default_dataset(hid_t file, const std::string& path) {
    step("looking up dataset /recording/rate");
    if (link_exists(file, "/recording/rate")) return "/recording/rate";
    step("listing the datasets");
    VisitState st;
    if (H5Lvisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, visit_cb, &st) < 0)
        throw InputError(path, "cannot list the datasets (file truncated or corrupt)");
    if (st.candidates.size() == 1) return st.candidates.front();
    if (st.candidates.empty())
        throw InputError(path, "no 1-D numeric dataset found; expected Gyroprint's /recording/rate or name the dataset");
    std::string list;
    for (const auto& c : st.candidates) list += (list.empty() ? "" : ", ") + c;
    throw InputError(path, "several 1-D datasets (" + list + "); choose one with the dataset option");
}

void check_finite(const std::vector<double>& v, const std::string& w, const std::string& col) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw InputError(w, "expected finite numbers, found " + std::string(std::isnan(v[i]) ? "NaN" : "infinity") +
                                    " at row " + std::to_string(i) + col);
}

// CF packing (NetCDF's convention, also h5netcdf and many loggers): the stored values are
// raw counts and value = raw * scale_factor + add_offset. Ignoring it gives numbers off by the
// scale (int16 counts read as deg/s), so it is applied, or the file refused when the
// attributes are not one finite number each.
void apply_cf_packing(hid_t obj, std::vector<std::vector<double>>& cols, const std::string& w) {
    auto factor = [&](const char* name, double fallback) {
        if (H5Aexists(obj, name) <= 0) return fallback;
        const std::optional<double> v = attr_number(obj, name);
        if (!v || !std::isfinite(*v))
            throw InputError(w, std::string("the attribute ") + name +
                                    " must be one finite number (CF packing: value = raw * scale_factor + add_offset)");
        return *v;
    };
    const double scale = factor("scale_factor", 1.0), offset = factor("add_offset", 0.0);
    if (scale == 0) throw InputError(w, "the attribute scale_factor is 0: every value would be add_offset");
    if (scale == 1.0 && offset == 0.0) return;
    for (auto& c : cols)
        for (double& x : c) x = x * scale + offset;
}

// ---- writing --------------------------------------------------------------------------

// libhdf5 reports a failed write without its cause; the cause a user can act on is in errno,
// left by the failed pwrite.
std::string write_failure(const std::string& what) {
    const int err = errno;
    std::string s = "cannot write HDF5 " + what;
    if (err == ENOSPC || err == EDQUOT) s += ": the disk is full";
    else if (err == EFBIG) s += ": the file is too large for this file system or limit";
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
            Handle g(h5check_id(H5Gcreate2(file, part.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), target,
                                "group " + part),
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

void write_attr(hid_t file, const std::string& target, const std::string& object, const std::string& name,
                hid_t type, hid_t memtype, const void* data, hsize_t n, bool scalar) {
    std::string obj = normalize_path(object);
    if (obj != "/" && !link_exists(file, obj)) ensure_groups(file, obj, target);
    Handle o(h5check_id(H5Oopen(file, obj.c_str(), H5P_DEFAULT), target, "object " + obj), H5Oclose);
    if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
    Handle sp(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle a(h5check_id(H5Acreate2(o.get(), name.c_str(), type, sp.get(), H5P_DEFAULT, H5P_DEFAULT), target,
                        "attribute " + obj + "@" + name),
             H5Aclose);
    h5check(H5Awrite(a.get(), memtype, data), target, "attribute " + obj + "@" + name);
}

} // namespace

// ---- Hdf5Builder ------------------------------------------------------------------------

void Hdf5Builder::group(const std::string& g) {
    std::lock_guard lock(h5_mutex());
    ensure_groups(static_cast<hid_t>(file_), normalize_path(g), target_);
}

void Hdf5Builder::matrix(const std::string& dataset, const double* data, std::size_t rows, std::size_t cols) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[2] = {rows, cols};
    Handle sp(H5Screate_simple(2, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (rows * cols > 0)
        h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), target_, "dataset " + ds);
}

// Row by row from each row's own storage (a hyperslab of the file space per row): no staging
// copy of the whole matrix (the IMFs of 1e6 samples are 150 MB).
void Hdf5Builder::matrix(const std::string& dataset, const std::vector<std::vector<double>>& rows) {
    const std::size_t r = rows.size(), c = rows.empty() ? 0 : rows.front().size();
    for (const auto& row : rows)
        if (row.size() != c)
            throw InputError(target_, "cannot write HDF5 dataset " + dataset + ": rows differ in length");
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[2] = {r, c};
    Handle sp(H5Screate_simple(2, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (r * c == 0) return;
    hsize_t row_dims[1] = {c};
    Handle mem(H5Screate_simple(1, row_dims, nullptr), H5Sclose);
    for (std::size_t k = 0; k < r; ++k) {
        const hsize_t start[2] = {k, 0}, count[2] = {1, c};
        h5check(H5Sselect_hyperslab(sp.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), target_,
                "dataset " + ds);
        h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mem.get(), sp.get(), H5P_DEFAULT, rows[k].data()), target_,
                "dataset " + ds);
    }
}

void Hdf5Builder::growing_matrix(const std::string& dataset, std::size_t cols) {
    if (cols == 0) throw InputError(target_, "cannot write HDF5 dataset " + dataset + " without columns");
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
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
}

void Hdf5Builder::append_row(const std::string& dataset, const double* row, std::size_t cols) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    Handle d(h5check_id(H5Dopen2(file, ds.c_str(), H5P_DEFAULT), target_, "dataset " + ds), H5Dclose);
    hsize_t dims[2] = {0, 0};
    {
        Handle sp(H5Dget_space(d.get()), H5Sclose);
        H5Sget_simple_extent_dims(sp.get(), dims, nullptr);
    }
    if (dims[1] != cols) throw InputError(target_, "cannot write HDF5 dataset " + dataset + ": rows differ in length");
    const hsize_t grown[2] = {dims[0] + 1, cols};
    h5check(H5Dset_extent(d.get(), grown), target_, "dataset " + ds);
    Handle sp(H5Dget_space(d.get()), H5Sclose);
    const hsize_t start[2] = {dims[0], 0}, count[2] = {1, cols};
    h5check(H5Sselect_hyperslab(sp.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), target_, "dataset " + ds);
    hsize_t row_dims[1] = {cols};
    Handle mem(H5Screate_simple(1, row_dims, nullptr), H5Sclose);
    h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mem.get(), sp.get(), H5P_DEFAULT, row), target_, "dataset " + ds);
}

void Hdf5Builder::vector(const std::string& dataset, const std::vector<double>& v) {
    std::lock_guard lock(h5_mutex());
    const hid_t file = static_cast<hid_t>(file_);
    std::string ds = normalize_path(dataset);
    ensure_groups(file, parent_of(ds), target_);
    hsize_t dims[1] = {v.size()};
    Handle sp(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Handle d(h5check_id(H5Dcreate2(file, ds.c_str(), H5T_IEEE_F64LE, sp.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        target_, "dataset " + ds),
             H5Dclose);
    if (!v.empty())
        h5check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), target_, "dataset " + ds);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, double v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, long long v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &v, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, const std::vector<double>& v) {
    std::lock_guard lock(h5_mutex());
    write_attr(static_cast<hid_t>(file_), target_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(),
               v.size(), false);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, const std::string& v) {
    std::lock_guard lock(h5_mutex());
    Handle t = utf8_string_type();
    const char* p = v.c_str();
    write_attr(static_cast<hid_t>(file_), target_, object, name, t.get(), t.get(), &p, 1, true);
}

void Hdf5Builder::attribute(const std::string& object, const std::string& name, const std::vector<std::string>& v) {
    std::lock_guard lock(h5_mutex());
    Handle t = utf8_string_type();
    std::vector<const char*> ptrs;
    for (const auto& s : v) ptrs.push_back(s.c_str());
    write_attr(static_cast<hid_t>(file_), target_, object, name, t.get(), t.get(), ptrs.data(), ptrs.size(), false);
}

void write_hdf5_file(const std::string& path, const std::string& kind, const std::function<void(Hdf5Builder&)>& build) {
    write_path_atomically(path, [&](const std::string& tmp) {
        Handle f;
        {
            std::lock_guard lock(h5_mutex());
            silence_hdf5();
            f = Handle(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
            if (!f.ok()) throw InputError(path, "cannot create HDF5 file (folder missing or not writable?)");
        }
        try {
            Hdf5Builder b(static_cast<long long>(f.get()), path);
            b.group("/gyroprint");
            b.attribute("/gyroprint", "format_version", kFormatVersion);
            b.attribute("/gyroprint", "software", std::string("Gyroprint ") + GYROPRINT_VERSION);
            b.attribute("/gyroprint", "kind", kind);
            build(b);
            std::lock_guard lock(h5_mutex());
            errno = 0;
            if (H5Fflush(f.get(), H5F_SCOPE_GLOBAL) < 0) throw InputError(path, write_failure("file"));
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

// ---- recordings ---------------------------------------------------------------------------

void write_hdf5_recording(const std::string& path, const Recording& rec) {
    if (rec.channels.empty()) throw InputError(path, "cannot write a recording without channels");
    const std::size_t n = rec.channels.front().samples.size();
    for (const auto& c : rec.channels)
        if (c.samples.size() != n) throw InputError(path, "cannot write a recording whose channels differ in length");
    if (!(rec.sample_rate_hz > 0)) throw InputError(path, "cannot write a recording without a positive sample rate");
    const std::size_t C = rec.channels.size();
    std::vector<double> buf;
    if (C > 1) {
        buf.resize(n * C);
        for (std::size_t k = 0; k < C; ++k) {
            const auto& s = rec.channels[k].samples;
            for (std::size_t i = 0; i < n; ++i) buf[i * C + k] = s[i];
        }
    }
    const double* rows = C > 1 ? buf.data() : rec.channels.front().samples.data();
    std::vector<std::string> names, units;
    for (const auto& c : rec.channels) {
        names.push_back(c.name);
        units.emplace_back(unit_name(c.unit));
    }
    write_hdf5_file(path, "recording", [&](Hdf5Builder& b) {
        b.matrix("/recording/rate", rows, n, C);
        b.attribute("/recording/rate", "sample_rate_hz", rec.sample_rate_hz);
        b.attribute("/recording/rate", "units", units.front());
        b.attribute("/recording/rate", "channel_units", units);
        b.attribute("/recording/rate", "channel_names", names);
        b.attribute("/recording/rate", "label", rec.label);
        b.attribute("/recording/rate", "source", rec.source);
    });
}

Recording h5sandbox::read_in_process(const std::string& path, const ReadOptions& opts, const Hooks* hooks) {
    std::lock_guard lock(h5_mutex());
    HookScope hook_scope(hooks);
    Handle f = open_file(path);
    const hid_t file = f.get();
    step("looking up /gyroprint");
    if (link_exists(file, "/gyroprint")) {
        Handle g(H5Oopen(file, "/gyroprint", H5P_DEFAULT), H5Oclose);
        if (auto v = g.ok() ? attr_number(g.get(), "format_version") : std::nullopt; v && *v > kFormatVersion)
            throw InputError(path, "written by a newer Gyroprint (format_version " + std::to_string(static_cast<long long>(*v)) +
                                       "); this version reads format_version " + std::to_string(kFormatVersion));
    }
    const std::string ds = opts.dataset.empty() ? default_dataset(file, path) : normalize_path(opts.dataset);
    const std::string w = ds_where(path, ds);
    DatasetInfo d = open_numeric(file, path, ds);
    const std::size_t n = static_cast<std::size_t>(d.dims[0]);
    const std::size_t C = d.rank == 2 ? static_cast<std::size_t>(d.dims[1]) : 1;

    Recording rec;
    rec.source = path;
    std::vector<std::vector<double>> cols;
    std::vector<std::size_t> col_index;
    if (d.rank == 2 && opts.hdf5_column) {
        if (*opts.hdf5_column < 0 || static_cast<std::size_t>(*opts.hdf5_column) >= C)
            throw InputError(w, "column " + std::to_string(*opts.hdf5_column) + " does not exist: the dataset has " +
                                    std::to_string(C) + " columns (numbered from 0)");
        cols.push_back(read_column(d, w, static_cast<hsize_t>(*opts.hdf5_column)));
        col_index.push_back(static_cast<std::size_t>(*opts.hdf5_column));
    } else if (d.rank == 1 || C == 1) {
        if (d.rank == 1 && opts.hdf5_column && *opts.hdf5_column != 0)
            throw InputError(w, "is 1-D; a column index applies only to 2-D datasets");
        cols.emplace_back();
        cols.back().reserve(n);
        advise_huge_pages(cols.back().data(), n * sizeof(double));
        cols.back().resize(n);
        read_all(d, w, cols.back().data());
        col_index.push_back(0);
    } else {
        cols.assign(C, std::vector<double>(n));
        read_columns(d, w, cols);
        for (std::size_t k = 0; k < C; ++k) col_index.push_back(k);
    }
    {
        Handle packed(H5Oopen(file, ds.c_str(), H5P_DEFAULT), H5Oclose);
        if (packed.ok()) apply_cf_packing(packed.get(), cols, w);
    }
    for (std::size_t k = 0; k < cols.size(); ++k)
        check_finite(cols[k], w, d.rank == 2 ? ", column " + std::to_string(col_index[k]) : "");
    if (n < 2) throw InputError(w, "expected at least 2 samples, found " + std::to_string(n));

    // Sample rate: attribute, else a sibling time dataset, else the option.
    step("reading the attributes of dataset " + ds);
    const char* rate_attr = nullptr;
    std::optional<double> rate = attr_up(file, ds, [&rate_attr](hid_t o) -> std::optional<double> {
        for (const char* a : {"sample_rate_hz", "sample_rate", "rate_hz", "rate", "fs"})
            if (auto v = attr_number(o, a)) {
                rate_attr = a;
                return v;
            }
        return std::nullopt;
    });
    if (rate && !(*rate > 0 && std::isfinite(*rate)))
        throw InputError(w, std::string("the sample rate attribute must be a positive number of Hz (") + rate_attr + ")");
    // The range the text reader accepts from a time column: a rate of 1e12 or 1e-9 Hz is a
    // unit or encoding mistake and would give all-zero or infinite averaging times.
    if (rate && (*rate < kMinPlausibleRateHz || *rate > kMaxPlausibleRateHz)) {
        char v[32];
        std::snprintf(v, sizeof v, "%g", *rate);
        throw InputError(w, std::string("the sample rate attribute ") + rate_attr + " = " + v +
                                " Hz is implausible for a gyro recording (expected 0.001 Hz to 1e+07 Hz)");
    }
    if (!rate) {
        const std::string parent = parent_of(ds);
        for (const char* tn : {"time", "t", "timestamp", "timestamps"}) {
            std::string tp = (parent == "/" ? "" : parent) + "/" + tn;
            step("looking up dataset " + tp);
            if (tp == ds || !link_exists(file, tp)) continue;
            DatasetInfo td = open_numeric(file, path, tp);
            const std::string tw = ds_where(path, tp);
            if (td.rank != 1 || td.dims[0] != d.dims[0])
                throw InputError(tw, "expected a 1-D time dataset with " + std::to_string(n) + " values like " + ds);
            std::vector<double> t(n);
            read_all(td, tw, t.data());
            Handle to(H5Oopen(file, tp.c_str(), H5P_DEFAULT), H5Oclose);
            {
                std::vector<std::vector<double>> one{std::move(t)};
                if (to.ok()) apply_cf_packing(to.get(), one, tw);
                t = std::move(one.front());
            }
            check_finite(t, tw, "");
            TimeUnit tu = TimeUnit::Seconds;
            std::optional<std::string> us = attr_string(to.get(), "units");
            if (!us) us = attr_string(to.get(), "unit");
            if (opts.time_unit) tu = *opts.time_unit;
            else if (us) {
                auto pu = parse_time_unit(*us);
                if (!pu) throw InputError(tw, "unknown time unit \"" + printable_text(*us) + "\"; expected s, ms, us or ns");
                tu = *pu;
            }
            const double t0 = t.front(), fct = to_seconds(tu);
            for (double& x : t) x = (x - t0) * fct;
            std::vector<std::vector<double>*> chp;
            for (auto& c : cols) chp.push_back(&c);
            TimestampCheckOptions tco;
            tco.gaps = opts.gaps;
            rec.timing = check_timestamps(t, chp, tco, [&](std::size_t i) {
                return tw + ", sample " + std::to_string(i);
            });
            if (!opts.time_unit && !opts.rate_hz) {
                check_plausible_rate(rec.timing.median_dt_s, tu, tw, "");
                if (!us)
                    check_unitless_time(rec.timing.median_dt_s, tw, "", "");
            }
            rate = 1.0 / rec.timing.median_dt_s;
            break;
        }
    }
    if (!rate) rate = opts.rate_hz;
    if (!rate)
        throw InputError(w, "no sample rate: expected an attribute sample_rate_hz (or rate, fs), a sibling time "
                            "dataset, or a sample rate given with the read options");
    if (!(*rate > 0 && std::isfinite(*rate))) throw InputError(w, "the sample rate must be a positive number of Hz");
    rec.sample_rate_hz = *rate;

    // Units and names.
    step("reading the attributes of dataset " + ds);
    Handle dso(H5Oopen(file, ds.c_str(), H5P_DEFAULT), H5Oclose);
    std::optional<std::vector<std::string>> channel_units = attr_strings(dso.get(), "channel_units");
    std::optional<std::string> units = attr_up(file, ds, [](hid_t o) -> std::optional<std::string> {
        if (auto v = attr_string(o, "units")) return v;
        return attr_string(o, "unit");
    });
    std::optional<std::vector<std::string>> names = attr_strings(dso.get(), "channel_names");
    if (names && names->size() == 1 && C > 1) {
        // "x,y,z" in one string
        std::vector<std::string> split;
        std::string cur;
        for (char ch : names->front()) {
            if (ch == ',') {
                split.push_back(cur);
                cur.clear();
            } else if (ch != ' ') {
                cur += ch;
            }
        }
        split.push_back(cur);
        names = split;
    }
    for (std::size_t k = 0; k < cols.size(); ++k) {
        Channel ch;
        const std::size_t ci = col_index[k];
        if (names && names->size() == C) ch.name = (*names)[ci];
        else ch.name = d.rank == 2 ? base_of(ds) + "[" + std::to_string(ci) + "]" : base_of(ds);
        if (opts.unit) {
            ch.unit = *opts.unit;
        } else {
            std::optional<std::string> u = units;
            if (channel_units && channel_units->size() == C) u = (*channel_units)[ci];
            if (u) {
                auto pu = parse_rate_unit(*u);
                if (!pu) throw InputError(w, "unknown rate unit \"" + printable_text(*u) + "\"; expected deg/s, rad/s or deg/h");
                ch.unit = *pu;
            }
        }
        ch.samples = std::move(cols[k]);
        rec.channels.push_back(std::move(ch));
    }
    if (!opts.label.empty()) rec.label = opts.label;
    else if (auto l = attr_up(file, ds, [](hid_t o) { return attr_string(o, "label"); }); l && !l->empty()) rec.label = *l;
    else rec.label = std::filesystem::path(path).stem().string();
    return rec;
}

// ---- decomposition and generic readers -------------------------------------------------

void write_hdf5_decomposition(const std::string& path, const std::vector<std::vector<double>>& imfs,
                              const std::vector<double>& residue, double sample_rate_hz, const std::string& units,
                              const std::string& settings_json) {
    for (const auto& m : imfs)
        if (m.size() != residue.size())
            throw InputError(path, "cannot write a decomposition whose IMFs and residue differ in length");
    write_hdf5_file(path, "decomposition", [&](Hdf5Builder& b) {
        b.group("/emd");
        b.attribute("/emd", "sample_rate_hz", sample_rate_hz);
        b.attribute("/emd", "units", units);
        b.attribute("/emd", "imf_count", static_cast<long long>(imfs.size()));
        b.attribute("/emd", "settings", settings_json);
        b.matrix("/emd/imfs", imfs);  // from the IMFs' own storage, no staging copy
        b.vector("/emd/residue", residue);
    });
}

Decomposition write_hdf5_decomposition(const std::string& path, std::size_t n, double sample_rate_hz,
                                       const std::string& units,
                                       const std::function<Decomposition(const ImfSink& sink)>& decompose) {
    if (n == 0) throw InputError(path, "cannot write a decomposition of no samples");
    Decomposition d;
    write_hdf5_file(path, "decomposition", [&](Hdf5Builder& b) {
        b.group("/emd");
        b.growing_matrix("/emd/imfs", n);
        d = decompose([&](int, std::span<const double> imf) {
            if (imf.size() != n)
                throw InputError(path, "cannot write a decomposition whose IMFs and residue differ in length");
            b.append_row("/emd/imfs", imf.data(), n);
        });
        if (d.residue.size() != n)
            throw InputError(path, "cannot write a decomposition whose IMFs and residue differ in length");
        b.vector("/emd/residue", d.residue);
        b.attribute("/emd", "sample_rate_hz", sample_rate_hz);
        b.attribute("/emd", "units", units);
        b.attribute("/emd", "imf_count", static_cast<long long>(d.imf_count()));
        b.attribute("/emd", "settings", d.settings_description);
    });
    return d;
}

namespace {

// One dataset of the given rank (1 or 2), row-major; InputError("path: dataset /x", ...).
std::vector<double> dataset_of(hid_t file, const std::string& path, const std::string& dataset, int rank,
                               std::uint64_t& rows, std::uint64_t& cols) {
    const std::string ds = normalize_path(dataset);
    const std::string w = ds_where(path, ds);
    DatasetInfo d = open_numeric(file, path, ds);
    if (d.rank != rank)
        throw InputError(w, "has rank " + std::to_string(d.rank) + ", expected a " + (rank == 1 ? "1-D" : "2-D") + " dataset");
    rows = d.dims[0];
    cols = rank == 2 ? d.dims[1] : 1;
    std::vector<double> v(static_cast<std::size_t>(rows * cols));
    read_all(d, w, v.data());
    return v;
}

// The object of an attribute, or an invalid handle when it does not exist.
Handle attribute_owner(hid_t file, const std::string& object, const std::string& name) {
    const std::string obj = normalize_path(object);
    step("looking up " + obj);
    if (!link_exists(file, obj)) return {};
    step("reading the attribute " + name + " of " + obj);
    return Handle(H5Oopen(file, obj.c_str(), H5P_DEFAULT), H5Oclose);
}

} // namespace

std::vector<h5sandbox::Answer> h5sandbox::queries_in_process(const std::string& path, const std::vector<Query>& queries,
                                                             const Hooks* hooks) {
    std::lock_guard lock(h5_mutex());
    HookScope hook_scope(hooks);
    Handle f = open_file(path);
    std::vector<Answer> out(queries.size());
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const Query& q = queries[i];
        Answer& a = out[i];
        try {
            switch (q.kind) {
            case Query::kStringAttr:
                if (Handle o = attribute_owner(f.get(), q.object, q.name); o.ok())
                    if (auto v = attr_string(o.get(), q.name.c_str())) {
                        a.present = true;
                        a.text = std::move(*v);
                    }
                break;
            case Query::kNumberAttr:
                if (Handle o = attribute_owner(f.get(), q.object, q.name); o.ok())
                    if (auto v = attr_number(o.get(), q.name.c_str())) {
                        a.present = true;
                        a.number = *v;
                    }
                break;
            case Query::kVector:
            case Query::kMatrix:
                a.data = dataset_of(f.get(), path, q.object, q.kind == Query::kVector ? 1 : 2, a.rows, a.cols);
                a.present = true;
                break;
            }
        } catch (const InputError& e) {
            a.failed = true;
            a.error_where = e.where();
            a.error_detail = e.detail();
        }
    }
    return out;
}

std::optional<std::string> h5sandbox::string_attribute_in_process(const std::string& path, const std::string& object,
                                                                  const std::string& name, const Hooks* hooks) {
    std::lock_guard lock(h5_mutex());
    HookScope hook_scope(hooks);
    Handle f = open_file(path);
    Handle o = attribute_owner(f.get(), object, name);
    if (!o.ok()) return std::nullopt;
    return attr_string(o.get(), name.c_str());
}

} // namespace gp
