#pragma once
// What the timestamp check does with a gap in the time column (timestamp_check.hpp). Part of
// the recording model, not of the readers: ReadOptions (io/read_options.hpp) only carries it.

namespace gp {

enum class GapPolicy {
    Error,        // default: a gap (dt > 1.5 * median dt) is an error naming the line
    Interpolate   // fill missing samples by linear interpolation, counted in TimingReport
};

}   // namespace gp
