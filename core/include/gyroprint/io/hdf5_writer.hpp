#pragma once
// Writing (and, for tests and round trips, reading back) Gyroprint HDF5 files.
// The layouts are described in docs/hdf5-layout.md. HDF5 headers stay out of this header.
// Every writer creates a temporary file next to the target and renames it on success
// (write_path_atomically), so a failed write never leaves a half-written file.
// All HDF5 calls of the core are serialized by one mutex (the serial HDF5 build is not
// thread-safe).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/emd/emd.hpp"

namespace gp {

// Incremental builder for one HDF5 file. Groups in a dataset path ("/results/av") are
// created as needed. Objects are addressed by absolute path ("/" = the root group).
class Hdf5Builder {
public:
    Hdf5Builder(long long file_id, std::string target)
        : file_(file_id), target_(std::move(target)) {}

    void vector(const std::string& dataset, const std::vector<double>& v);
    // rows x cols matrix; every row must have the same length.
    void matrix(const std::string& dataset, const std::vector<std::vector<double>>& rows);
    // Row-major rows x cols block.
    void matrix(const std::string& dataset, const double* data, std::size_t rows, std::size_t cols);
    void group(const std::string& group);
    // A matrix of `cols` columns (>= 1) that grows by append_row, each row written from the
    // caller's buffer (chunked by rows, no filters).
    void growing_matrix(const std::string& dataset, std::size_t cols);
    void append_row(const std::string& dataset, const double* row, std::size_t cols);

    void attribute(const std::string& object, const std::string& name, double v);
    void attribute(const std::string& object, const std::string& name, long long v);
    void attribute(const std::string& object, const std::string& name, int v) {
        attribute(object, name, static_cast<long long>(v));
    }
    void attribute(const std::string& object, const std::string& name, const std::string& v);
    void attribute(const std::string& object, const std::string& name, const char* v) {
        attribute(object, name, std::string(v));
    }
    void attribute(const std::string& object, const std::string& name,
                   const std::vector<std::string>& v);
    void attribute(const std::string& object, const std::string& name,
                   const std::vector<double>& v);

private:
    long long file_;
    std::string target_;
};

// The /gyroprint@format_version this build writes and reads (docs/hdf5-layout.md).
inline constexpr long long kHdf5FormatVersion = 1;

// Creates `path` atomically: /gyroprint (format_version, software, kind = `kind`) is written
// first, then `build` adds the content.
void write_hdf5_file(const std::string& path, const std::string& kind,
                     const std::function<void(Hdf5Builder&)>& build);

// EMD result: /emd/imfs [K x N] double, /emd/residue [N] double; /emd attrs sample_rate_hz,
// units, imf_count, settings (JSON text).
void write_hdf5_decomposition(const std::string& path, const std::vector<std::vector<double>>& imfs,
                              const std::vector<double>& residue, double sample_rate_hz,
                              const std::string& units, const std::string& settings_json);
// The same file written while the decomposition runs: `decompose(sink)` must call the sink with
// each IMF (as emd() does), which appends it to /emd/imfs straight from the sink's span, and
// return the decomposition (its residue and info; its imfs are not written). For n samples,
// n >= 1. Returns what `decompose` returned. No IMF is held or staged: the output of EMD on
// 1e6 samples is written from the sift buffer.
Decomposition write_hdf5_decomposition(
    const std::string& path, std::size_t n, double sample_rate_hz, const std::string& units,
    const std::function<Decomposition(const ImfSink& sink)>& decompose);
// Reads /emd/imfs and /emd/residue back. Throws InputError naming the dataset.
std::pair<std::vector<std::vector<double>>, std::vector<double>> read_hdf5_decomposition(
    const std::string& path);

// Small generic readers (for tests and tools). Throw InputError("path: dataset /x", ...).
// Every reader here (and read_hdf5_decomposition above) runs libhdf5 in the helper process
// gyroprint-hdf5-reader like read_hdf5_recording, one helper run per call, so a corrupt file
// gives an InputError, not a crash (docs/hdf5-layout.md). read_hdf5_string_attribute is the
// first probe of every HDF5 file the GUI opens ("is it a results file?"); its optional
// progress carries the cancel token (cancelling kills the helper: a file on which libhdf5
// loops does not hold a load for the helper's 30 s timeout).
std::vector<double> read_hdf5_vector(const std::string& path, const std::string& dataset);
std::vector<std::vector<double>> read_hdf5_matrix(const std::string& path,
                                                  const std::string& dataset);
std::optional<std::string> read_hdf5_string_attribute(const std::string& path,
                                                      const std::string& object,
                                                      const std::string& name,
                                                      const Progress* progress = nullptr);
std::optional<double> read_hdf5_number_attribute(const std::string& path, const std::string& object,
                                                 const std::string& name);

}   // namespace gp
