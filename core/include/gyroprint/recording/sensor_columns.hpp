#pragma once
// Columns of an IMU recording that are not gyro axes: accelerometer columns, recognised by
// their name or their unit (docs/input-formats.md, "Rate columns and units").
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/recording/units.hpp"

namespace gp {

// A unit of acceleration: g, mg, ug, m/s^2, m/s2, m/s², m s^-2, m.s^-2, m/s/s, m/sec^2
// (case-insensitive, blanks and brackets ignored).
bool is_acceleration_unit(std::string_view unit);

// One flag per name: an accelerometer channel. `names` are column or channel names without
// their unit, case-insensitive. A name is split into words at '_', '.', '-', '[', ']', '/',
// blanks and digits; it is an accelerometer when a word is "acc", "accx"/"accy"/"accz" or
// contains "accel" (acc, Acc_X, accel_x, Accel_X, accelerometer_m_s2[0],
// linear_acceleration.x), or when the first word is "a" followed by others (a_x, a_RS_S_x).
// "ax", "ay", "az" count only when at least two of the three are among `names` (alone, "az"
// may be an azimuth).
std::vector<bool> accelerometer_names(const std::vector<std::string>& names);

}   // namespace gp
