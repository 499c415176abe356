// libFuzzer: the text recording reader (CSV/TSV/whitespace, headers, comments, time column).
// The reader has no from-memory entry point, so each input is written to a scratch file.
// Anything but gp::InputError (or a clean bad_alloc) escaping, a crash, a sanitizer report or
// a non-finite sample / rate in an accepted recording is a finding.
#include <cmath>
#include <cstdlib>
#include <new>

#include "fuzz_common.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/recording_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 20)) return -1;
    const std::string& path = gpfuzz::scratch_path(".csv");
    if (!gpfuzz::write_scratch(path, data, size)) return 0;
    // Vary the options from the first byte so column/rate/gap paths are reached too.
    gp::ReadOptions opts;
    const unsigned sel = size ? data[0] : 0;
    if (sel & 1) opts.gaps = gp::GapPolicy::Interpolate;
    if (sel & 2) opts.columns = {"2"};
    if (sel & 4) opts.rate_hz = 100.0;
    if (sel & 8) opts.time_column = "none";
    if (sel & 16) opts.columns = {"gyro_x"};
    try {
        gp::Recording r = gp::read_text_recording(path, opts);
        if (!(r.sample_rate_hz > 0) || !std::isfinite(r.sample_rate_hz)) std::abort();
        if (r.channels.empty()) std::abort();
        for (const auto& c : r.channels) {
            if (c.samples.size() != r.samples() || c.samples.size() < 2) std::abort();
            for (double v : c.samples)
                if (!std::isfinite(v)) std::abort();
        }
    } catch (const gp::InputError&) {
    } catch (const std::bad_alloc&) {}
    try {
        auto pv = gp::preview_text(path, 5);
        (void)pv;
    } catch (const gp::InputError&) {}
    return 0;
}
