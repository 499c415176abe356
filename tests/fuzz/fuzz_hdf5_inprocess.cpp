// libFuzzer: libhdf5 parsing and Gyroprint's HDF5 code in this process. Each input is written to
// a scratch file and read with the in-process readers that the helper process
// gyroprint-hdf5-reader runs on every HDF5 recording (h5sandbox::read_in_process: default
// dataset, then /recording/rate with a column), the GUI's probe of every HDF5 file
// (string_attribute_in_process) and the generic dataset/attribute batch (queries_in_process).
// Unlike fuzz_hdf5_reader (which goes through the helper: a helper start-up per read, and
// coverage of the parent side only), the coverage here is that of Gyroprint's HDF5 code.
//
// libhdf5 1.10.8 itself crashes on some corrupt files (docs/reliability.md): such an input
// stops an in-process run. .ci/sanitizers.sh therefore runs this target with -fork=1
// -ignore_crashes=1 and classifies every crash by its top frame: inside libhdf5_serial.so is a
// known libhdf5 fault (counted and kept, the application is protected by the helper process),
// anywhere else is a finding that fails the run.
#include <cstdlib>

#include "fuzz_common.hpp"
#include "io/hdf5_internal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 18)) return -1;
    const std::string& path = gpfuzz::scratch_path(".h5");
    if (!gpfuzz::write_scratch(path, data, size)) return 0;
    gpfuzz::read_recording_variants(path, [](const std::string& p, const gp::ReadOptions& o) {
        return gp::h5sandbox::read_in_process(p, o, nullptr);
    });
    gpfuzz::input_error_only(
        [&] { (void)gp::h5sandbox::string_attribute_in_process(path, "/gyroprint", "kind"); });
    using Q = gp::h5sandbox::Query;
    gpfuzz::input_error_only([&] {
        const std::vector<Q> qs{{Q::kVector, "/recording/time", {}},
                                {Q::kMatrix, "/recording/rate", {}},
                                {Q::kNumberAttr, "/recording/rate", "sample_rate_hz"},
                                {Q::kStringAttr, "/recording/rate", "units"}};
        const auto as = gp::h5sandbox::queries_in_process(path, qs);
        for (std::size_t i = 0; i < as.size(); ++i)
            if (as[i].present && (qs[i].kind == Q::kVector || qs[i].kind == Q::kMatrix) &&
                as[i].data.size() != as[i].rows * as[i].cols)
                std::abort();
    });
    return 0;
}
