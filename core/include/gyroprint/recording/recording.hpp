#pragma once
// A static gyro recording: one or more rate channels sampled at a constant rate.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/recording/units.hpp"

namespace gp {

struct Channel {
    std::string name;   // header name or "column N"
    RateUnit unit = RateUnit::DegPerSec;
    std::vector<double> samples;   // in `unit`; an accelerometer channel's in m/s^2
    // Set on an accelerometer channel (ReadOptions::accelerometers): the file's unit, which
    // the samples were converted from; `unit` does not apply.
    std::optional<AccelUnit> accel_unit{};   // {}: Channel{name, unit, samples} stays warning-free
};

// What the timestamp check found (see timestamp_check.hpp).
struct TimingReport {
    bool has_time_column = false;
    double median_dt_s = 0;              // nominal sample interval from the time column
    double jitter_rms_s = 0;             // rms deviation of dt from the median
    std::size_t gaps_filled = 0;         // samples inserted by a gap policy (0 = none)
    std::vector<std::string> warnings;   // jitter and tolerated irregularities, human readable
    // Without a time column and without a rate from the caller: where in the file's comments
    // the sample rate was read, e.g. "line 1: \"100 Hz\"" ("" = not from the comments).
    std::string rate_from_comment;
};

struct Recording {
    std::string source;   // file path the data came from
    std::string label;    // sensor label (file stem unless given)
    double sample_rate_hz = 1.0;
    std::vector<Channel> channels;
    TimingReport timing;
    std::string
        detected_profile;   // text import profile used: generic, euroc, xsens, px4 ("" = not text)

    std::size_t samples() const { return channels.empty() ? 0 : channels.front().samples.size(); }
    double duration_s() const { return sample_rate_hz > 0 ? samples() / sample_rate_hz : 0; }
    double tau0() const { return 1.0 / sample_rate_hz; }
};

}   // namespace gp
