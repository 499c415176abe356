#pragma once
// Private part of the text reader: which columns of a text file are read as what (time,
// gyro or accelerometer channels, their names and units), from the header, an import
// profile and the read options.
#include <cstddef>
#include <string>
#include <vector>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/units.hpp"
#include "import_profile_rules.hpp"
#include "text_layout.hpp"

namespace gp::textio {

struct Plan {
    int time = -1;
    std::vector<std::size_t> channels;
    std::vector<std::string> names;
    std::vector<RateUnit> units;
    std::vector<AccelUnit> accel_units;   // per channel, when reading accelerometers
    TimeUnit time_unit = TimeUnit::Seconds;
    bool time_unit_stated =
        false;                 // by the header, a profile or the options (else seconds by default)
    double time_scale_s = 0;   // seconds per time unit set by a profile (0 = to_seconds(time_unit))
    double wrap = 0;           // counter modulus of the profile's time column (0 = none)
    std::vector<std::string> skipped;
};

// "column 3" or "column 3 ("gyro_x [deg/s]")" for messages.
std::string column_label(const Layout& L, std::size_t c);

// The plan for a file of layout L; `prof` is the import profile's plan (null = generic).
// InputError for a chosen column that does not exist or is the time column, for units that
// are unknown or of the wrong kind, and when no channel is found.
Plan make_plan(const Layout& L, const std::string& path, const ReadOptions& opts,
               const ProfilePlan* prof);

}   // namespace gp::textio
