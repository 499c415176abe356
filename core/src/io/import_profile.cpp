// Import profiles: EuRoC/Kalibr, Xsens MT Manager, PX4 sensor_combined (docs/input-formats.md).
#include <cmath>

#include "gyroprint/common/error.hpp"
#include "import_profile_rules.hpp"
#include "text_format.hpp"

namespace gp {

std::string_view profile_name(ImportProfile p) {
    switch (p) {
        case ImportProfile::Auto:
            return "auto";
        case ImportProfile::Generic:
            return "generic";
        case ImportProfile::Euroc:
            return "euroc";
        case ImportProfile::Xsens:
            return "xsens";
        case ImportProfile::Px4:
            return "px4";
    }
    return "generic";
}

std::optional<ImportProfile> parse_import_profile(std::string_view text) {
    const std::string s = textio::lower(textio::trim(text));
    if (s == "auto" || s.empty()) return ImportProfile::Auto;
    if (s == "generic") return ImportProfile::Generic;
    if (s == "euroc" || s == "kalibr") return ImportProfile::Euroc;
    if (s == "xsens" || s == "mtmanager" || s == "mt-manager") return ImportProfile::Xsens;
    if (s == "px4") return ImportProfile::Px4;
    return std::nullopt;
}

namespace textio {
namespace {

std::string lname(const std::string& cell) { return lower(analyze_header(cell).name); }

int find(const std::vector<std::string>& header, std::string_view lowered_name) {
    for (std::size_t c = 0; c < header.size(); ++c)
        if (lname(header[c]) == lowered_name) return static_cast<int>(c);
    return -1;
}

bool contains(std::string_view hay, std::string_view needle) {
    return hay.find(needle) != std::string_view::npos;
}

std::string listing(const std::vector<std::string>& header) {
    std::string s;
    for (std::size_t c = 0; c < header.size(); ++c) s += (c ? ", \"" : "\"") + header[c] + "\"";
    return s.empty() ? "(no header)" : s;
}

// Text after the first ':' of a preamble line "Key: value", trimmed.
std::string value_after_colon(const std::string& line) {
    auto p = line.find(':');
    return p == std::string::npos ? std::string()
                                  : std::string(trim(std::string_view(line).substr(p + 1)));
}

std::string squeeze(const std::string& s) {
    std::string r;
    for (char c : lower(s))
        if (c != ' ' && c != '\t' && c != '_') r += c;
    return r;
}

// Unit of a gyro column from its header cell, else `fallback`.
RateUnit cell_unit(const std::string& cell, RateUnit fallback, const std::string& where) {
    HeaderName h = analyze_header(cell);
    if (h.unit.empty()) return fallback;
    auto u = parse_rate_unit(h.unit);
    if (!u)
        throw InputError(where, "unknown rate unit \"" + h.unit + "\" in the header cell \"" +
                                    cell + "\"; expected deg/s, rad/s or deg/h (or set the unit)");
    return *u;
}

ProfilePlan euroc(const std::vector<std::string>& header, const std::string& where) {
    ProfilePlan P;
    P.profile = ImportProfile::Euroc;
    P.columns.resize(header.size());
    P.time = find(header, "timestamp");
    if (P.time < 0)
        throw InputError(where, "EuRoC/Kalibr profile: no \"timestamp\" column; the columns are " +
                                    listing(header));
    HeaderName th = analyze_header(header[static_cast<std::size_t>(P.time)]);
    P.time_scale_s = 1e-9;   // EuRoC and Kalibr write nanoseconds
    if (!th.unit.empty()) {
        auto u = parse_time_unit(th.unit);
        if (!u)
            throw InputError(where, "unknown time unit \"" + th.unit + "\" in the header cell \"" +
                                        header[static_cast<std::size_t>(P.time)] +
                                        "\"; expected s, ms, us or ns");
        P.time_scale_s = to_seconds(*u);
    }
    P.time_name = "timestamp";
    for (const char* prefix : {"w_rs_s_", "omega_"}) {
        for (char axis : {'x', 'y', 'z'}) {
            int c = find(header, std::string(prefix) + axis);
            if (c < 0) continue;
            auto& col = P.columns[static_cast<std::size_t>(c)];
            col.gyro = true;
            col.name = analyze_header(header[static_cast<std::size_t>(c)]).name;
            col.unit = cell_unit(header[static_cast<std::size_t>(c)], RateUnit::RadPerSec, where);
            P.gyro.push_back(static_cast<std::size_t>(c));
        }
        if (!P.gyro.empty()) break;
    }
    if (P.gyro.empty())
        throw InputError(where,
                         "EuRoC/Kalibr profile: no gyro columns (w_RS_S_x/y/z or omega_x/y/z); the "
                         "columns are " +
                             listing(header));
    return P;
}

ProfilePlan px4(const std::vector<std::string>& header, const std::string& where) {
    ProfilePlan P;
    P.profile = ImportProfile::Px4;
    P.columns.resize(header.size());
    P.time = find(header, "timestamp");
    if (P.time < 0)
        throw InputError(
            where, "PX4 profile: no \"timestamp\" column; the columns are " + listing(header));
    P.time_scale_s = 1e-6;   // PX4 hrt_absolute_time: microseconds since boot
    P.time_name = "timestamp";
    for (int k = 0; k < 3; ++k) {
        const std::string want = "gyro_rad[" + std::to_string(k) + "]";
        for (std::size_t c = 0; c < header.size(); ++c) {
            if (lower(trim(header[c])) != want) continue;
            P.columns[c] = {true, std::string(1, static_cast<char>('x' + k)), RateUnit::RadPerSec};
            P.gyro.push_back(c);
            break;
        }
    }
    if (P.gyro.empty())
        throw InputError(where,
                         "PX4 profile: no gyro_rad[0..2] columns (expected a sensor_combined CSV); "
                         "the columns are " +
                             listing(header));
    return P;
}

ProfilePlan xsens(const std::vector<std::string>& header, const std::vector<std::string>& preamble,
                  const std::string& where, std::optional<double> rate_hz) {
    ProfilePlan P;
    P.profile = ImportProfile::Xsens;
    P.columns.resize(header.size());
    // Preamble: update rate, device id, and a rate-of-turn unit other than MT Manager's default rad/s.
    RateUnit unit = RateUnit::RadPerSec;
    for (const auto& line : preamble) {
        const std::string key = squeeze(line.substr(0, line.find(':')));
        const std::string low = lower(line);
        if (key == "updaterate" || key == "outputrate" || key == "samplerate") {
            std::string v = value_after_colon(line);
            double hz = 0;
            std::size_t n = 0;
            while (n < v.size() && (std::isdigit(static_cast<unsigned char>(v[n])) || v[n] == '.'))
                ++n;
            if (n > 0 && parse_number(std::string_view(v).substr(0, n), hz) == NumberStatus::Ok &&
                hz > 0)
                P.rate_hz = hz;
        } else if (key == "deviceid") {
            P.label = value_after_colon(line);
        }
        if (contains(low, "deg/s") || contains(low, "\xc2\xb0/s") || contains(low, "dps") ||
            contains(low, "degrees per second"))
            unit = RateUnit::DegPerSec;
    }
    for (char axis : {'x', 'y', 'z'}) {
        int c = find(header, std::string("gyr_") + axis);
        if (c < 0) continue;
        auto& col = P.columns[static_cast<std::size_t>(c)];
        col.gyro = true;
        col.name = analyze_header(header[static_cast<std::size_t>(c)]).name;
        col.unit = cell_unit(header[static_cast<std::size_t>(c)], unit, where);
        P.gyro.push_back(static_cast<std::size_t>(c));
    }
    if (P.gyro.empty())
        throw InputError(
            where,
            "Xsens MT Manager export without gyroscope columns (Gyr_X, Gyr_Y, Gyr_Z): export "
            "the rate of turn; the columns are " +
                listing(header));
    P.counter = find(header, "packetcounter");
    if (int fine = find(header, "sampletimefine"); fine >= 0) {
        P.time = fine;
        P.time_scale_s = 1e-4;   // 10 kHz ticks
        P.wrap = 4294967296.0;   // uint32
        P.time_name = "SampleTimeFine";
    } else if (P.counter >= 0) {
        std::optional<double> r = rate_hz ? rate_hz : P.rate_hz;
        if (!r)
            throw InputError(where,
                             "Xsens export with a PacketCounter but neither SampleTimeFine nor an "
                             "\"Update Rate\" line in the preamble: give the sample rate");
        P.time = P.counter;
        P.time_scale_s = 1.0 / *r;
        P.wrap = 65536.0;   // uint16
        P.time_name = "PacketCounter";
    }
    return P;
}

}   // namespace

ImportProfile detect_profile(const std::vector<std::string>& header,
                             const std::vector<std::string>& preamble) {
    bool xsens_time = false, gyr = false, gyro_rad = false, w_rs = false, omega = false,
         timestamp = false;
    for (const auto& cell : header) {
        const std::string n = lname(cell);
        if (n == "packetcounter" || n == "sampletimefine") xsens_time = true;
        if (n == "gyr_x" || n == "gyr_y" || n == "gyr_z") gyr = true;
        if (lower(trim(cell)).rfind("gyro_rad[", 0) == 0) gyro_rad = true;
        if (n.rfind("w_rs_s_", 0) == 0) w_rs = true;
        if (n == "omega_x" || n == "omega_y" || n == "omega_z") omega = true;
        if (n == "timestamp") timestamp = true;
    }
    bool mt_manager = false;
    for (const auto& line : preamble) {
        const std::string low = lower(line);
        if (contains(low, "mt manager") || contains(low, "xsens")) mt_manager = true;
    }
    if (xsens_time || (gyr && mt_manager)) return ImportProfile::Xsens;
    if (gyro_rad && timestamp) return ImportProfile::Px4;
    if (w_rs || (omega && timestamp)) return ImportProfile::Euroc;
    return ImportProfile::Generic;
}

ProfilePlan plan_profile(ImportProfile p, const std::vector<std::string>& header,
                         const std::vector<std::string>& preamble, const std::string& where,
                         std::optional<double> rate_hz) {
    if (header.empty())
        throw InputError(where,
                         std::string("the ") + std::string(profile_name(p)) +
                             " profile needs a header line naming the columns; this file has none");
    switch (p) {
        case ImportProfile::Euroc:
            return euroc(header, where);
        case ImportProfile::Px4:
            return px4(header, where);
        case ImportProfile::Xsens:
            return xsens(header, preamble, where, rate_hz);
        default:
            break;
    }
    throw InputError(where, "internal error: no plan for the generic profile");
}

void unwrap_counter(std::vector<double>& v, double modulus) {
    double offset = 0, prev = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        double x = v[i] + offset;
        if (i > 0 && x < prev - modulus / 2) {
            offset += modulus;
            x += modulus;
        }
        v[i] = x;
        prev = x;
    }
}

}   // namespace textio
}   // namespace gp
