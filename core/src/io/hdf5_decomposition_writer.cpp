// An EMD decomposition as a Gyroprint HDF5 file (/emd, docs/hdf5-layout.md).
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

namespace gp {

void write_hdf5_decomposition(const std::string& path, const std::vector<std::vector<double>>& imfs,
                              const std::vector<double>& residue, double sample_rate_hz,
                              const std::string& units, const std::string& settings_json) {
    for (const auto& m : imfs)
        if (m.size() != residue.size())
            throw InputError(
                path, "cannot write a decomposition whose IMFs and residue differ in length");
    write_hdf5_file(path, "decomposition", [&](Hdf5Builder& b) {
        b.group("/emd");
        b.attribute("/emd", "sample_rate_hz", sample_rate_hz);
        b.attribute("/emd", "units", units);
        b.attribute("/emd", "imf_count", static_cast<long long>(imfs.size()));
        b.attribute("/emd", "settings", settings_json);
        b.matrix("/emd/imfs", imfs);   // from the IMFs' own storage, no staging copy
        b.vector("/emd/residue", residue);
    });
}

Decomposition write_hdf5_decomposition(
    const std::string& path, std::size_t n, double sample_rate_hz, const std::string& units,
    const std::function<Decomposition(const ImfSink& sink)>& decompose) {
    if (n == 0) throw InputError(path, "cannot write a decomposition of no samples");
    Decomposition d;
    write_hdf5_file(path, "decomposition", [&](Hdf5Builder& b) {
        b.group("/emd");
        b.growing_matrix("/emd/imfs", n);
        d = decompose([&](int, std::span<const double> imf) {
            if (imf.size() != n)
                throw InputError(
                    path, "cannot write a decomposition whose IMFs and residue differ in length");
            b.append_row("/emd/imfs", imf.data(), n);
        });
        if (d.residue.size() != n)
            throw InputError(
                path, "cannot write a decomposition whose IMFs and residue differ in length");
        b.vector("/emd/residue", d.residue);
        b.attribute("/emd", "sample_rate_hz", sample_rate_hz);
        b.attribute("/emd", "units", units);
        b.attribute("/emd", "imf_count", static_cast<long long>(d.imf_count()));
        b.attribute("/emd", "settings", d.settings_description);
    });
    return d;
}

}   // namespace gp
