#pragma once
// The whole IMU noise model of a 6-axis recording, as the file each VIO tool reads:
//
//   Kalibr   imu.yaml: accelerometer_noise_density, accelerometer_random_walk,
//            gyroscope_noise_density, gyroscope_random_walk, rostopic, update_rate
//   OpenVINS kalibr_imu_chain.yaml: the same four keys under imu0, with T_i_b, time_offset,
//            model and identity intrinsics
//   VINS-Mono/Fusion config fragment: acc_n, acc_w, gyr_n, gyr_w, g_norm
//
// All are continuous-time densities in SI: noise density = N (rad/s/sqrt(Hz), m/s^2/sqrt(Hz)),
// random walk = K (rad/s^2/sqrt(Hz), m/s^3/sqrt(Hz)). Each value is the largest over the
// sensor's axes; comments name that axis, every axis, and the axes without a value, as in
// kalibr_imu_yaml(). A term no axis shows is written .nan with a comment. `inflate` multiplies
// every value (VIO users commonly inflate the measured noise); the file says which it holds.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/io/kalibr_writer.hpp"

namespace gp {

enum class ImuYamlFormat { Kalibr, OpenVins, Vins };
std::optional<ImuYamlFormat> parse_imu_yaml_format(std::string_view s);   // kalibr, openvins, vins

struct ImuNoiseInput {
    std::vector<KalibrAxis> gyro;   // coefficients in rad-based SI
    std::vector<KalibrAxis>
        accel;   // coefficients of m/s^2 series: N in m/s/sqrt(s), K in m/s^2/sqrt(s)
    double update_rate_hz = 0;
    double inflate = 1;   // factor applied to every value (1 = the measured values)
    std::string rostopic = "/imu0";
    std::vector<std::string> comments;
};

// Throws SettingsError when neither sensor has an analysed axis, the rate is not a positive
// finite number, or inflate is not positive and finite.
std::string imu_noise_yaml(ImuYamlFormat format, const ImuNoiseInput& in);

}   // namespace gp
