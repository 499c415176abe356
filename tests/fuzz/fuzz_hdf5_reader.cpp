// libFuzzer: the HDF5 recording reader. Each input is written to a scratch file and opened
// with read_hdf5_recording (default dataset, then /recording/rate with a column) and
// read_hdf5_string_attribute (the GUI's first probe of every HDF5 file it opens): the two
// entry points the application runs on files it did not write. Both run libhdf5 in the
// helper process gyroprint-hdf5-reader, so a libhdf5 crash (F6, the committed seed
// crash-cc3e...) must come back as an InputError; a crash here is a finding in Gyroprint's
// sandbox. (The in-process readers such as read_hdf5_vector are for Gyroprint's own files,
// tests and tools, and are not fuzzed here: F6 would stop every run at its seed.) libhdf5 is
// Debian's uninstrumented build and runs in the child, so coverage is that of the parent side.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include "fuzz_common.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 18)) return -1;
    const std::string& path = gpfuzz::scratch_path(".h5");
    if (!gpfuzz::write_scratch(path, data, size)) return 0;
    for (int variant = 0; variant < 2; ++variant) {
        gp::ReadOptions opts;
        if (variant == 1) {
            opts.dataset = "/recording/rate";
            opts.hdf5_column = 1;
            opts.rate_hz = 50.0;
        }
        try {
            gp::Recording r = gp::read_hdf5_recording(path, opts);
            if (!(r.sample_rate_hz > 0) || !std::isfinite(r.sample_rate_hz)) std::abort();
            for (const auto& c : r.channels)
                for (double v : c.samples)
                    if (!std::isfinite(v)) std::abort();
        } catch (const gp::InputError&) {
        } catch (const std::bad_alloc&) {
        } catch (const std::length_error&) {
        }
    }
    try {
        auto v = gp::read_hdf5_string_attribute(path, "/gyroprint", "kind");
        (void)v;
    } catch (const gp::InputError&) {
    } catch (const std::bad_alloc&) {
    } catch (const std::length_error&) {
    }
    return 0;
}
