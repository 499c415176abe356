#pragma once
// Private part of the import profiles: what a profile decides for the text reader.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/io/import_profile.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp::textio {

// A gyro column as the profile names it.
struct ProfileColumn {
    bool gyro = false;
    std::string name;
    RateUnit unit = RateUnit::RadPerSec;
};

struct ProfilePlan {
    ImportProfile profile = ImportProfile::Generic;
    int time = -1;                        // time column, -1 = none
    double time_scale_s = 1;              // seconds per unit of the time column
    double wrap = 0;                      // modulus of a wrapping counter (2^32, 2^16), 0 = none
    std::string time_name;                // "SampleTimeFine", "PacketCounter", ... for messages
    int counter = -1;                     // Xsens PacketCounter column (dropped packets), -1 = none
    std::vector<std::size_t> gyro;        // default gyro columns, in axis order
    std::vector<ProfileColumn> columns;   // per column
    std::optional<double> rate_hz;        // nominal rate from the preamble (Xsens Update Rate)
    std::string label;                    // sensor label from the preamble ("" = none)
};

// `header`: the header cells ('#' removed); `preamble`: the comment lines before the data,
// without their '#' / '//' marker. Never returns Auto.
ImportProfile detect_profile(const std::vector<std::string>& header,
                             const std::vector<std::string>& preamble);

// The plan of profile `p` (not Auto, not Generic). `where` names the header for errors;
// `rate_hz` is ReadOptions::rate_hz (wins over the preamble's rate).
ProfilePlan plan_profile(ImportProfile p, const std::vector<std::string>& header,
                         const std::vector<std::string>& preamble, const std::string& where,
                         std::optional<double> rate_hz);

// Undoes the wrap-around of a counter in place (values relative to the first one): a step
// down by more than half the modulus is a wrap.
void unwrap_counter(std::vector<double>& v, double modulus);

}   // namespace gp::textio
