// Batches of attribute and dataset reads of one file, answered in this process
// (h5sandbox::queries_in_process, string_attribute_in_process; hdf5_internal.hpp).
#include "gyroprint/common/error.hpp"
#include "io/hdf5_read_primitives.hpp"

namespace gp {
using namespace h5;

namespace {

// One dataset of the given rank (1 or 2), row-major; InputError("path: dataset /x", ...).
std::vector<double> dataset_of(hid_t file, const std::string& path, const std::string& dataset,
                               int rank, std::uint64_t& rows, std::uint64_t& cols) {
    const std::string ds = normalize_path(dataset);
    const std::string w = ds_where(path, ds);
    DatasetInfo d = open_numeric(file, path, ds);
    if (d.rank != rank)
        throw InputError(w, "has rank " + std::to_string(d.rank) + ", expected a " +
                                (rank == 1 ? "1-D" : "2-D") + " dataset");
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

}   // namespace

std::vector<h5sandbox::Answer> h5sandbox::queries_in_process(const std::string& path,
                                                             const std::vector<Query>& queries,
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
                    a.data = dataset_of(f.get(), path, q.object, q.kind == Query::kVector ? 1 : 2,
                                        a.rows, a.cols);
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

std::optional<std::string> h5sandbox::string_attribute_in_process(const std::string& path,
                                                                  const std::string& object,
                                                                  const std::string& name,
                                                                  const Hooks* hooks) {
    std::lock_guard lock(h5_mutex());
    HookScope hook_scope(hooks);
    Handle f = open_file(path);
    Handle o = attribute_owner(f.get(), object, name);
    if (!o.ok()) return std::nullopt;
    return attr_string(o.get(), name.c_str());
}

}   // namespace gp
