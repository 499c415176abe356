// Accelerometer columns by name or unit (sensor_columns.hpp).
#include "gyroprint/recording/sensor_columns.hpp"

#include <algorithm>

namespace gp {
namespace {

char lower_ascii(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

std::string lowered(std::string_view s) {
    std::string r;
    r.reserve(s.size());
    for (char c : s) r += lower_ascii(c);
    return r;
}

std::vector<std::string> words(std::string_view name) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : name) {
        const char l = lower_ascii(c);
        if (l >= 'a' && l <= 'z') {
            cur += l;
        } else if (!cur.empty()) {
            out.push_back(std::move(cur));
            cur.clear();
        }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
    return out;
}

bool accelerometer_words(const std::vector<std::string>& w) {
    for (const auto& x : w)
        if (x == "acc" || x == "accx" || x == "accy" || x == "accz" ||
            x.find("accel") != std::string::npos)
            return true;
    return w.size() >= 2 && w.front() == "a";
}

}   // namespace

std::optional<AccelUnit> parse_accel_unit(std::string_view unit) {
    std::string s;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(unit[i]);
        if (c == ' ' || c == '\t' || c == '[' || c == ']' || c == '(' || c == ')' || c == '*')
            continue;
        if (c == 0xC2 && i + 1 < unit.size() && static_cast<unsigned char>(unit[i + 1]) == 0xB2) {
            s += "^2";   // UTF-8 superscript two
            ++i;
            continue;
        }
        if (c == 0xC2 && i + 1 < unit.size() && static_cast<unsigned char>(unit[i + 1]) == 0xB5) {
            s += 'u';   // micro sign
            ++i;
            continue;
        }
        s += lower_ascii(static_cast<char>(c));
    }
    if (s == "g") return AccelUnit::G;
    if (s == "mg") return AccelUnit::MilliG;
    if (s == "ug") return AccelUnit::MicroG;
    static const char* const si[] = {"m/s^2", "m/s2",    "ms^-2",  "ms-2", "m.s^-2",
                                     "m/s/s", "m/sec^2", "m/sec2", "mps2"};
    if (std::any_of(std::begin(si), std::end(si), [&](const char* u) { return s == u; }))
        return AccelUnit::MetrePerSec2;
    return std::nullopt;
}

bool is_acceleration_unit(std::string_view unit) { return parse_accel_unit(unit).has_value(); }

double to_m_per_s2(AccelUnit u) {
    switch (u) {
        case AccelUnit::G:
            return kStandardGravity;
        case AccelUnit::MilliG:
            return kStandardGravity * 1e-3;
        case AccelUnit::MicroG:
            return kStandardGravity * 1e-6;
        default:
            return 1.0;
    }
}

std::string_view unit_name(AccelUnit u) {
    switch (u) {
        case AccelUnit::G:
            return "g";
        case AccelUnit::MilliG:
            return "mg";
        case AccelUnit::MicroG:
            return "ug";
        default:
            return "m/s^2";
    }
}

std::vector<bool> accelerometer_names(const std::vector<std::string>& names) {
    int triad = 0;
    for (const char* n : {"ax", "ay", "az"})
        if (std::any_of(names.begin(), names.end(),
                        [&](const std::string& s) { return lowered(s) == n; }))
            ++triad;
    std::vector<bool> out;
    out.reserve(names.size());
    for (const auto& name : names) {
        const std::string l = lowered(name);
        out.push_back(accelerometer_words(words(name)) ||
                      (triad >= 2 && (l == "ax" || l == "ay" || l == "az")));
    }
    return out;
}

}   // namespace gp
