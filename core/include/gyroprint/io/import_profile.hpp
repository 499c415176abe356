#pragma once
// Named import profiles for text recordings written by common loggers (docs/input-formats.md,
// "Profiles"). A profile fixes the time column and its unit, the gyro columns and their unit,
// the axis names and the columns to ignore; it is detected from the header and the comment
// preamble, or forced with ReadOptions::profile.
#include <optional>
#include <string>
#include <string_view>

namespace gp {

enum class ImportProfile {
    Auto,      // detect from the header (default)
    Generic,   // the generic header rules (time column named t/time*, units from the header)
    Euroc,     // EuRoC / Kalibr imu CSV: #timestamp [ns], w_RS_S_x [rad s^-1] ... / omega_x ...
    Xsens,     // Xsens MT Manager text export: // preamble, tab separated, PacketCounter, Gyr_X ...
    Px4        // PX4 sensor_combined CSV (ulog2csv): timestamp in us, gyro_rad[0..2] in rad/s
};

// "auto", "generic", "euroc", "xsens", "px4".
std::string_view profile_name(ImportProfile p);
// Case-insensitive; also accepts "kalibr" (= euroc) and "mtmanager" (= xsens).
std::optional<ImportProfile> parse_import_profile(std::string_view text);

// The profile the header of a text file selects (never Auto): for import dialogs that want to
// show "profile: xsens (auto-detected)" before reading. Throws InputError like the reader.
ImportProfile detect_import_profile(const std::string& path);

}   // namespace gp
