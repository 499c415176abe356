// libFuzzer: the HDF5 recording reader. Each input is written to a scratch file and opened
// with read_hdf5_recording (default dataset, then /recording/rate with a column) and
// read_hdf5_string_attribute (the GUI's first probe of every HDF5 file it opens): the two
// entry points the application runs on files it did not write. Both run libhdf5 in the
// helper process gyroprint-hdf5-reader, so a libhdf5 crash (the committed seed
// crash-cc3e..., and the later libhdf5 findings in the corpus) must come back as an InputError;
// a crash here is a finding in Gyroprint's sandbox. libhdf5 runs in the child, so coverage is
// that of the parent side and each input costs helper start-ups (a few executions per second):
// the in-process targets fuzz_hdf5_inprocess / fuzz_results_inprocess cover libhdf5 parsing and
// Gyroprint's HDF5 code.
#include <cstdlib>

#include "fuzz_common.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"

// libhdf5 loops on some inputs (the seed results_libhdf5_hang_fuzz.h5): the helper's
// silence timeout must end such an input well within libFuzzer's -timeout (20 s in CI).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    ::setenv("GYROPRINT_HDF5_TIMEOUT_S", "3", 0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 18)) return -1;
    const std::string& path = gpfuzz::scratch_path(".h5");
    if (!gpfuzz::write_scratch(path, data, size)) return 0;
    gpfuzz::read_recording_variants(path, [](const std::string& p, const gp::ReadOptions& o) {
        return gp::read_hdf5_recording(p, o);
    });
    gpfuzz::input_error_only(
        [&] { (void)gp::read_hdf5_string_attribute(path, "/gyroprint", "kind"); });
    return 0;
}
