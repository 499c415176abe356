#include "gyroprint/recording/units.hpp"

#include <algorithm>
#include <cctype>
#include <numbers>

namespace gp {

double to_rad_per_s(RateUnit u) {
    constexpr double deg = std::numbers::pi / 180.0;
    switch (u) {
        case RateUnit::DegPerSec:
            return deg;
        case RateUnit::RadPerSec:
            return 1.0;
        case RateUnit::DegPerHour:
            return deg / 3600.0;
    }
    return 1.0;
}

std::string_view unit_name(RateUnit u) {
    switch (u) {
        case RateUnit::DegPerSec:
            return "deg/s";
        case RateUnit::RadPerSec:
            return "rad/s";
        case RateUnit::DegPerHour:
            return "deg/h";
    }
    return "?";
}

namespace {
// Lower-case, drop spaces, brackets and the degree sign so that "[rad s^-1]", "rad/s",
// "°/s" and "deg/sec" compare equal to a short canonical key.
std::string normalize(std::string_view text) {
    std::string s;
    for (std::size_t i = 0; i < text.size(); ++i) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0xB0) {
            s += "deg";
            ++i;
            continue;   // UTF-8 degree sign
        }
        if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0xB5) {
            s += "u";
            ++i;
            continue;   // UTF-8 micro sign
        }
        if (c == 0xCE && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0xBC) {
            s += "u";
            ++i;
            continue;   // Greek mu
        }
        if (std::isspace(c) || c == '[' || c == ']' || c == '(' || c == ')') {
            if (!s.empty() && s.back() != ' ') s += ' ';
            continue;
        }
        s += static_cast<char>(std::tolower(c));
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    return s;
}
}   // namespace

std::optional<RateUnit> parse_rate_unit(std::string_view text) {
    std::string s = normalize(text);
    auto is = [&](std::initializer_list<const char*> names) {
        return std::any_of(names.begin(), names.end(), [&](const char* n) { return s == n; });
    };
    if (is({"deg/s", "deg/sec", "dps", "degs^-1", "deg s^-1", "deg*s^-1", "deg/second", "degrees/s",
            "degree/s",
            // UDUNITS spellings, as CF-convention files write them
            "deg s-1", "degree s-1", "degrees s-1", "deg.s-1", "degree.s-1"}))
        return RateUnit::DegPerSec;
    if (is({"rad/s", "rad/sec", "rps", "rads^-1", "rad s^-1", "rad*s^-1", "rad/second", "radians/s",
            "radian/s", "rad s-1", "radian s-1", "radians s-1", "rad.s-1"}))
        return RateUnit::RadPerSec;
    if (is({"deg/h", "deg/hr", "deg/hour", "dph", "degh^-1", "deg h^-1", "degrees/h", "degree/h",
            "deg h-1", "degree h-1", "degrees h-1"}))
        return RateUnit::DegPerHour;
    return std::nullopt;
}

double to_seconds(TimeUnit u) {
    switch (u) {
        case TimeUnit::Seconds:
            return 1.0;
        case TimeUnit::Milliseconds:
            return 1e-3;
        case TimeUnit::Microseconds:
            return 1e-6;
        case TimeUnit::Nanoseconds:
            return 1e-9;
    }
    return 1.0;
}

std::string_view unit_name(TimeUnit u) {
    switch (u) {
        case TimeUnit::Seconds:
            return "s";
        case TimeUnit::Milliseconds:
            return "ms";
        case TimeUnit::Microseconds:
            return "us";
        case TimeUnit::Nanoseconds:
            return "ns";
    }
    return "?";
}

std::optional<TimeUnit> parse_time_unit(std::string_view text) {
    std::string s = normalize(text);
    if (s == "s" || s == "sec" || s == "seconds" || s == "second") return TimeUnit::Seconds;
    if (s == "ms" || s == "msec" || s == "milliseconds") return TimeUnit::Milliseconds;
    if (s == "us" || s == "usec" || s == "microseconds") return TimeUnit::Microseconds;
    if (s == "ns" || s == "nsec" || s == "nanoseconds") return TimeUnit::Nanoseconds;
    return std::nullopt;
}

}   // namespace gp
