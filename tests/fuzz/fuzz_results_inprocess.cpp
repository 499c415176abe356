// libFuzzer: the EMDAV results-file reader (read_emdav_results, what the GUI runs to reopen a
// saved analysis) with libhdf5 in this process (h5sandbox::read_emdav_results_in_process: the
// same parsing, the same batch of ~30 dataset/attribute reads that the helper process answers
// for read_emdav_results). Seeds: small valid results files and corrupt copies
// (tests/data/bad/results/). Run like fuzz_hdf5_inprocess (-fork=1 -ignore_crashes=1, crashes
// inside libhdf5 are known libhdf5 faults; see that file and .ci/sanitizers.sh).
#include <cstdlib>

#include "fuzz_common.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "io/hdf5_internal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 18)) return -1;
    const std::string& path = gpfuzz::scratch_path(".h5");
    if (!gpfuzz::write_scratch(path, data, size)) return 0;
    gpfuzz::input_error_only([&] {
        const gp::SavedResults s = gp::h5sandbox::read_emdav_results_in_process(path);
        // What the reader promises: a positive rate and levels whose curves use the stored taus.
        if (!(s.result.sample_rate_hz > 0)) std::abort();
        for (const auto& l : s.result.levels)
            if (l.curve.size() > s.result.taus.size()) std::abort();
    });
    return 0;
}
