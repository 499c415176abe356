#pragma once
// Private to the core: HDF5 recordings are read by a short-lived helper process
// (gyroprint-hdf5-reader, hdf5_helper.cpp) so that a crash or hang inside libhdf5 on a
// corrupt file cannot take the application down (docs/reliability.md, F6). This header is
// the contract between the in-process reader (hdf5_io.cpp), the helper's main and the
// parent side (hdf5_sandbox.cpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"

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
// pairs (see hdf5_helper.cpp), or [3] "string-attribute", [4] object, [5] name. Writes
// frames to standard output.
int helper_main(int argc, char** argv);

inline constexpr const char* kMagic = "--gyroprint-hdf5-helper-1";
inline constexpr const char* kHelperName = "gyroprint-hdf5-reader";

// Frames on the helper's standard output: 1 byte type, 8 bytes payload length (native
// byte order: parent and helper are the same build on the same machine), payload.
enum Frame : char {
    kStep = 'S',      // text: what the helper is about to do
    kProgress = 'P',  // double in [0, 1]
    kError = 'E',     // string where, string detail: an InputError
    kFailure = 'X',   // text: any other exception
    kMeta = 'M',      // the recording without its samples
    kSamples = 'D',   // the samples of the next channel, doubles
    kAttribute = 'A', // u64 present, string value: answer of "string-attribute"
    kEnd = 'Z',       // empty: complete
};

// A string attribute of an object, in this process (read_hdf5_string_attribute runs it in the
// helper: it is the first thing the GUI asks of every HDF5 file it opens).
std::optional<std::string> string_attribute_in_process(const std::string& path, const std::string& object,
                                                       const std::string& name, const Hooks* hooks = nullptr);

} // namespace gp::h5sandbox
