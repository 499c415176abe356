#pragma once
// Shared by the file-based fuzz targets: one scratch file per process, rewritten per input.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gpfuzz {

inline const std::string& scratch_path(const char* ext) {
    static const std::string p = [ext] {
        const char* dir = std::getenv("TMPDIR");
        return std::string(dir && *dir ? dir : "/tmp") + "/gyroprint-fuzz-" +
               std::to_string(::getpid()) + ext;
    }();
    return p;
}

inline bool write_scratch(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

// Runs f; an InputError (or an allocation refused under -malloc_limit_mb) is the expected
// outcome for a bad input, anything else propagates to libFuzzer.
template <class F>
void input_error_only(F&& f) {
    try {
        f();
    } catch (const gp::InputError&) {
    } catch (const std::bad_alloc&) {
    } catch (const std::length_error&) {}
}

// The two ways the HDF5 targets read a recording (default dataset; /recording/rate, column 1,
// rate given) with `read(path, opts)`; a recording read must have a positive rate and finite
// samples.
template <class Read>
void read_recording_variants(const std::string& path, Read&& read) {
    for (int variant = 0; variant < 2; ++variant) {
        gp::ReadOptions opts;
        if (variant == 1) {
            opts.dataset = "/recording/rate";
            opts.hdf5_column = 1;
            opts.rate_hz = 50.0;
        }
        input_error_only([&] {
            const gp::Recording r = read(path, opts);
            if (!(r.sample_rate_hz > 0) || !std::isfinite(r.sample_rate_hz)) std::abort();
            for (const auto& c : r.channels)
                for (double v : c.samples)
                    if (!std::isfinite(v)) std::abort();
        });
    }
}

}   // namespace gpfuzz
