#pragma once
// Angular-rate units of a recording and their conversion to SI (rad/s).
#include <optional>
#include <string>
#include <string_view>

namespace gp {

enum class RateUnit { DegPerSec, RadPerSec, DegPerHour };

// Factor that turns a value in `u` into rad/s.
double to_rad_per_s(RateUnit u);
// Canonical spelling: "deg/s", "rad/s", "deg/h".
std::string_view unit_name(RateUnit u);
// Accepts deg/s, dps, °/s, rad/s, rad s^-1, deg/h, °/h, dph (case-insensitive, spaces ignored).
std::optional<RateUnit> parse_rate_unit(std::string_view text);

// Units of an accelerometer column; accelerometer channels are analysed in m/s^2.
enum class AccelUnit { MetrePerSec2, G, MilliG, MicroG };
inline constexpr double kStandardGravity = 9.80665;   // m/s^2 per g (CGPM 1901)
double to_m_per_s2(AccelUnit u);
std::string_view unit_name(AccelUnit u);   // "m/s^2", "g", "mg", "ug"
// g, mg, ug/µg and m/s^2 in its spellings (sensor_columns.hpp, is_acceleration_unit).
std::optional<AccelUnit> parse_accel_unit(std::string_view text);

// Time units of a time column; factor to seconds.
enum class TimeUnit { Seconds, Milliseconds, Microseconds, Nanoseconds };
double to_seconds(TimeUnit u);
std::string_view unit_name(TimeUnit u);
std::optional<TimeUnit> parse_time_unit(std::string_view text);   // s, ms, us, µs, ns

}   // namespace gp
