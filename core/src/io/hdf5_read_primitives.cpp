// Reading attributes and numeric datasets of an HDF5 file (hdf5_read_primitives.hpp).
#include "io/hdf5_read_primitives.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <unistd.h>

#include "common/printable_text.hpp"
#include "gyroprint/common/error.hpp"

namespace gp::h5 {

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
        std::string target(
            link.type == H5L_TYPE_SOFT || link.type == H5L_TYPE_EXTERNAL ? link.u.val_size : 0,
            '\0');
        if (!target.empty() &&
            H5Lget_val(file, name.c_str(), target.data(), target.size(), H5P_DEFAULT) < 0)
            target.clear();
        if (link.type == H5L_TYPE_EXTERNAL) {
            const char* efile = nullptr;
            const char* eobj = nullptr;
            unsigned flags = 0;
            std::string to;
            if (!target.empty() &&
                H5Lunpack_elink_val(target.data(), target.size(), &flags, &efile, &eobj) >= 0 &&
                efile && eobj)
                to = " to " + printable_text(efile) + ":" + printable_text(eobj);
            throw InputError(w, "is an external link" + to +
                                    ", which is not followed; copy the dataset into this file");
        }
        if (link.type == H5L_TYPE_SOFT) {
            Handle probe(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
            if (!probe.ok())
                throw InputError(w, "is a soft link to " + printable_text(target.c_str()) +
                                        ", which does not exist in the file");
        } else {
            throw InputError(w, "is a user-defined link, expected a dataset of numbers");
        }
    }
    {
        Handle o(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
        if (!o.ok()) throw InputError(w, "cannot open the object (file truncated or corrupt?)");
        const H5I_type_t type = H5Iget_type(o.get());
        if (type == H5I_GROUP) throw InputError(w, "is a group, expected a dataset of numbers");
        if (type == H5I_DATATYPE)
            throw InputError(w, "is a named datatype, expected a dataset of numbers");
        if (type != H5I_DATASET)
            throw InputError(w, "is not a dataset, expected a dataset of numbers");
    }
    d.ds = Handle(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ds.ok()) throw InputError(w, "cannot open the dataset (file truncated or corrupt?)");
    Handle t(H5Dget_type(d.ds.get()), H5Tclose);
    H5T_class_t cls = H5Tget_class(t.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) {
        const char* what = cls == H5T_STRING     ? "strings"
                           : cls == H5T_COMPOUND ? "a compound type"
                                                 : "a non-numeric type";
        throw InputError(
            w, std::string("holds ") + what + ", expected integer or floating-point numbers");
    }
    Handle s(H5Dget_space(d.ds.get()), H5Sclose);
    d.rank = H5Sget_simple_extent_ndims(s.get());
    if (d.rank < 1 || d.rank > 2)
        throw InputError(w,
                         "has rank " + std::to_string(d.rank) + ", expected a 1-D or 2-D dataset");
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
        throw InputError(
            w, "declares " + std::to_string(total) + " values but stores none (never written?)");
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
        throw InputError(w, "declares " + std::to_string(total) + " values (" +
                                std::to_string(static_cast<unsigned long long>(declared)) +
                                " bytes) but the file stores " + std::to_string(stored) +
                                " bytes for it" + (filters > 0 ? " compressed" : "") +
                                " (truncated or corrupt?)");
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 &&
        total > static_cast<hsize_t>(pages) / 8 * static_cast<hsize_t>(page) / 2)
        throw InputError(w, "has " + std::to_string(total) + " values (" +
                                std::to_string(total * 8 >> 20) +
                                " MiB as doubles), more than fits in this machine's memory");
    return d;
}

namespace {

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
            H5Dread(d.ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT,
                    out + r0 * width) < 0)
            throw InputError(w, "cannot read the data (file truncated or corrupt)");
        read_progress(static_cast<double>(r0 + rn) / static_cast<double>(rows));
    }
}

}   // namespace

void read_all(const DatasetInfo& d, const std::string& w, double* out) { read_rows(d, w, out, -1); }

void read_columns(const DatasetInfo& d, const std::string& w,
                  std::vector<std::vector<double>>& cols) {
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
        if (sel < 0 || !ms.ok() ||
            H5Dread(d.ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, buf.data()) < 0)
            throw InputError(w, "cannot read the data (file truncated or corrupt)");
        for (hsize_t i = 0; i < rn; ++i)
            for (hsize_t k = 0; k < ncol; ++k) cols[k][r0 + i] = buf[i * ncol + k];
        read_progress(static_cast<double>(r0 + rn) / static_cast<double>(rows));
    }
}

std::vector<double> read_column(const DatasetInfo& d, const std::string& w, hsize_t col) {
    std::vector<double> v(static_cast<std::size_t>(d.dims[0]));
    read_rows(d, w, v.data(), static_cast<long long>(col));
    return v;
}

}   // namespace gp::h5
