#pragma once
// Private to the core: HDF5 recordings are read by a short-lived helper process
// (gyroprint-hdf5-reader, hdf5_helper.cpp) so that a crash or hang inside libhdf5 on a
// corrupt file cannot take the application down (docs/reliability.md). This header is
// the contract between the in-process readers (hdf5_recording_reader.cpp, hdf5_queries.cpp),
// the helper's main and the parent side (hdf5_sandbox.cpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gp {
struct SavedResults;   // gyroprint/io/emdav_results_file.hpp
}

namespace gp::h5sandbox {

// What the in-process reader tells its caller while it works: the step it is about to
// take inside libhdf5 ("looking up dataset /recording/rate", "reading dataset /x") and the
// fraction of the sample data read so far.
struct Hooks {
    std::function<void(const std::string& step)> step;
    std::function<void(double fraction)> progress;
};

// The reader itself, in this process, without crash isolation (libhdf5 runs here).
Recording read_in_process(const std::string& path, const ReadOptions& opts, const Hooks* hooks);

// main() of the helper executable. argv: [0] program, [1] kMagic, [2] file, then option
// pairs (see hdf5_helper.cpp), or [3] "string-attribute", [4] object, [5] name, or
// [3] "queries" then one (kind, object, name) triple per Query. Writes frames to standard output.
int helper_main(int argc, char** argv);

inline constexpr const char* kMagic = "--gyroprint-hdf5-helper-1";
inline constexpr const char* kHelperName = "gyroprint-hdf5-reader";

// Frames on the helper's standard output: 1 byte type, 8 bytes payload length (native
// byte order: parent and helper are the same build on the same machine), payload.
enum Frame : char {
    kStep = 'S',        // text: what the helper is about to do
    kProgress = 'P',    // double in [0, 1]
    kError = 'E',       // string where, string detail: an InputError
    kFailure = 'X',     // text: any other exception
    kMeta = 'M',        // the recording without its samples
    kSamples = 'D',     // the samples of the next channel, doubles
    kAttribute = 'A',   // u64 present, string value: answer of "string-attribute"
    kAnswer = 'Q',      // u64 index, u64 status (0 absent, 1 value, 2 InputError), then the value
                        // (string / double / u64 rows, u64 cols + a kSamples frame) or the error
    kEnd = 'Z',         // empty: complete
};

// A string attribute of an object, in this process (read_hdf5_string_attribute runs it in the
// helper: it is the first thing the GUI asks of every HDF5 file it opens).
std::optional<std::string> string_attribute_in_process(const std::string& path,
                                                       const std::string& object,
                                                       const std::string& name,
                                                       const Hooks* hooks = nullptr);

// A batch of reads of one file, answered by one helper run: the results file (read_emdav_results,
// some 30 datasets and attributes) and the generic readers of hdf5_writer.hpp. Each query gets
// a value, "absent" (an attribute that does not exist or is not of the asked type) or the
// InputError that the in-process reader throws for it, so that the caller throws exactly what
// it would have thrown reading in this process, in its own order.
struct Query {
    enum Kind : char { kStringAttr = 's', kNumberAttr = 'n', kVector = 'v', kMatrix = 'm' };
    Kind kind;
    std::string object;   // the dataset, or the object of the attribute
    std::string name;     // the attribute's name; empty for datasets
};
struct Answer {
    bool present = false;
    bool failed = false;   // then error_where / error_detail hold the InputError
    std::string error_where, error_detail;
    std::string text;           // kStringAttr
    double number = 0;          // kNumberAttr
    std::vector<double> data;   // kVector, kMatrix (row-major rows x cols)
    std::uint64_t rows = 0, cols = 0;
};

// In this process (the helper, the fuzz targets). A file that cannot be opened as HDF5 throws
// the InputError of the whole batch, as the first query would.
std::vector<Answer> queries_in_process(const std::string& path, const std::vector<Query>& queries,
                                       const Hooks* hooks = nullptr);
// Through the helper (hdf5_sandbox.cpp): a crash, hang or garbage of the helper is an
// InputError naming the file and the step libhdf5 was at.
// progress: its cancel token is polled every 50 ms; cancelling kills the helper and throws Cancelled.
std::vector<Answer> run_queries(const std::string& path, const std::vector<Query>& queries,
                                const Progress* progress = nullptr);
// A kMatrix answer as rows (hdf5_sandbox.cpp).
std::vector<std::vector<double>> rows_of(const Answer& a);

// read_emdav_results (emdav_results_file.hpp) with libhdf5 in this process: for the fuzz target.
SavedResults read_emdav_results_in_process(const std::string& path);

}   // namespace gp::h5sandbox
