#pragma once
// gyroprint-cli noise for IMUs: accelerometer axes and the whole-IMU noise files (Kalibr,
// OpenVINS, VINS-Mono), next to the gyro-only outputs of command_noise.cpp.
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/io/imu_noise_yaml.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gp::cli {

// Every channel of `rec` analysed (an accelerometer channel holds m/s^2 and is analysed as SI).
std::vector<NoiseCoefficients> analyse_channels(const Recording& rec,
                                                const SeriesNoiseSettings& settings,
                                                const std::string& input);

// One row per accelerometer axis: SI and datasheet units (docs/cli.md, "noise --sensor accel").
std::string accel_csv_rows(const Recording& rec, const std::vector<NoiseCoefficients>& axes);

// A sensor's analysed recording; `rec` empty when the sensor was not read.
struct SensorAxes {
    std::optional<Recording> rec;
    std::vector<NoiseCoefficients> axes;
};
std::string imu_yaml(ImuYamlFormat format, const SensorAxes& gyro, const SensorAxes& accel,
                     double inflate);

}   // namespace gp::cli
