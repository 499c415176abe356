#pragma once
// Private to the core's HDF5 readers: attributes and numeric datasets of an open file, read
// defensively (a corrupt or hostile file gives an InputError naming the dataset, never a huge
// allocation or silently wrong numbers). Callers hold h5_mutex().
#include <optional>
#include <string>
#include <vector>

#include "io/hdf5_access.hpp"

namespace gp::h5 {

// A numeric attribute holding one value, a string attribute (every string of it, or the
// first); nullopt when absent or of another type.
std::optional<double> attr_number(hid_t obj, const char* name);
std::optional<std::vector<std::string>> attr_strings(hid_t obj, const char* name);
std::optional<std::string> attr_string(hid_t obj, const char* name);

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

struct DatasetInfo {
    Handle ds;
    int rank = 0;
    hsize_t dims[2] = {0, 0};
};

// Opens the numeric 1-D or 2-D dataset `name` of `file` (`path` for messages), after checking
// what the link is, the type, the rank and that the declared extent is backed by stored data
// and fits in memory.
DatasetInfo open_numeric(hid_t file, const std::string& path, const std::string& name);

// Every value (row-major), block by block; `w` is the dataset's ds_where.
void read_all(const DatasetInfo& d, const std::string& w, double* out);
// Every column of a 2-D dataset into cols[k] (each sized to the rows), one block of rows staged
// at a time: the data is held once, not twice (a row-major copy and the columns).
void read_columns(const DatasetInfo& d, const std::string& w,
                  std::vector<std::vector<double>>& cols);
// One column of a 2-D dataset.
std::vector<double> read_column(const DatasetInfo& d, const std::string& w, hsize_t col);

}   // namespace gp::h5
