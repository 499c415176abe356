#pragma once
// Checks the time column of a recording: strictly increasing timestamps, no gaps (or gaps
// filled by linear interpolation), and the jitter of the sample interval.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gyroprint/recording/gap_policy.hpp"
#include "gyroprint/recording/recording.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct TimestampCheckOptions {
    GapPolicy gaps = GapPolicy::Error;
    double gap_factor = 1.5;        // dt > gap_factor * median dt is a gap
    double jitter_warning = 0.01;   // warn when rms(dt - median) / median exceeds this
};

// `times_s`: timestamps in seconds (any offset), one per sample. `channels`: the sample
// vectors that belong to those timestamps (all of the same length as `times_s`).
// `where_of_sample(i)` names sample i for error messages (e.g. "data.csv:17").
//
// Throws InputError (where = where_of_sample(i)) for a timestamp that does not increase
// (backwards or duplicated), for a gap under GapPolicy::Error, and for fewer than 2 samples.
// Under GapPolicy::Interpolate, missing samples are inserted into `times_s` and every
// channel by linear interpolation and counted in TimingReport::gaps_filled.
// The sample rate of the result is 1 / TimingReport::median_dt_s.
TimingReport check_timestamps(std::vector<double>& times_s,
                              const std::vector<std::vector<double>*>& channels,
                              const TimestampCheckOptions& opts,
                              const std::function<std::string(std::size_t)>& where_of_sample);

// A time column in the wrong unit (epoch nanoseconds under a "time [s]" header) gives a
// plausible-looking but absurd recording (1e-7 Hz). Throws InputError(where, ...) when the
// median interval implies a sample rate outside [kMinPlausibleRateHz, kMaxPlausibleRateHz];
// the message names `column` ("column 1 (\"time [s]\")"; "" for the values of a time
// dataset), the interval in the declared unit and, when another time unit
// would give a usual gyro rate (1 Hz .. 100 kHz), that unit.
inline constexpr double kMinPlausibleRateHz = 1e-3;
inline constexpr double kMaxPlausibleRateHz = 1e7;
void check_plausible_rate(double median_dt_s, TimeUnit declared, const std::string& where,
                          const std::string& column);

// A time column without any unit (no header unit, no option, no profile) is read in seconds.
// With a median interval of 1 or more (1 Hz or slower) that guess is as likely to be 1000
// times wrong: integer milliseconds (10, 20, ...) read as seconds give 0.1 Hz instead of
// 100 Hz. Throws NeedsOptionError(where, TimeUnit) naming `column`, the interval, the rate in
// seconds and in the unit that gives a usual gyro rate (1 Hz .. 100 kHz, closest to 200 Hz,
// also NeedsOptionError::likely()); the fix names the header cell `header_name` with a unit
// ("t [ms]"), or for "" (an HDF5 time dataset) a "units" attribute. Intervals under 1 s, or
// implausible ones (check_plausible_rate), pass.
void check_unitless_time(double median_dt_s, const std::string& where, const std::string& column,
                         const std::string& header_name);

// Median of the sample intervals of increasing timestamps (0 for fewer than 2 samples).
double median_interval(const std::vector<double>& times_s);

}   // namespace gp
