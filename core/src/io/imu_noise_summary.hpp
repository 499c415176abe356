#pragma once
// The per-sensor part of the IMU noise files (Kalibr, OpenVINS, VINS-Mono): each field is the
// largest value over the sensor's axes, with comments naming that axis, every axis, and the
// axes without a value. Shared by kalibr_writer.cpp and imu_noise_yaml.cpp.
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/io/kalibr_writer.hpp"

namespace gp::detail {

std::string join_names(const std::vector<std::string>& v);
std::string number_or_nan(const std::optional<double>& v);   // %.6e, or YAML's .nan

struct SensorNoise {
    std::vector<std::string> analysed, skipped;
    std::string per_axis;         // "#   name: noise density ..., random walk ...\n" lines
    std::optional<double> n, k;   // the largest N and K (SI)
    std::string n_axis, k_axis;
    std::vector<std::string> with_n, with_k, no_n, no_k;
};

// `skip[i]`: axis i belongs to another sensor and is listed with `skip_note` (may be empty).
SensorNoise summarise_sensor(const std::vector<KalibrAxis>& axes, const std::vector<bool>& skip,
                             const std::string& skip_note, double scale = 1.0);

// The comment lines naming where density_key and walk_key come from and what is missing.
std::string field_comments(const SensorNoise& s, const std::string& density_key,
                           const std::string& walk_key);

}   // namespace gp::detail
