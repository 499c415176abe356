#pragma once
// Private part of the text reader: a sample rate stated in the comment lines before the data
// (docs/input-formats.md, "Sample rate"). Not part of the public API.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gp::textio {

struct CommentLine {
    std::size_t line = 0;   // 1-based line number in the file
    std::string text;       // without the '#' / '//' marker
};

struct CommentRate {
    std::optional<double> hz;   // the one rate the comments state
    std::size_t line = 0;       // where (the first line stating it)
    std::string text;           // the part of that line stating it ("100 Hz", "rate: 100")
    // Several different rates (hz empty): "100 Hz (line 1), 20 Hz (line 3)".
    std::string conflicting;
};

// Key-value statements win over free text: "rate: 100", "sample_rate=100", "fs = 200 Hz",
// "Update Rate: 100.0Hz" (keys rate, sample rate, sampling rate/frequency, fs, odr, output/
// update/data rate, frequency; the value in Hz, or kHz). Without one, a number followed by Hz
// or kHz anywhere ("ADIS16405, static, 100 Hz, ...") counts, except in a clause about a filter
// or a bandwidth ("low-pass 20 Hz"). Different values: none is taken (conflicting).
CommentRate rate_from_comments(const std::vector<CommentLine>& comments);

}   // namespace gp::textio
