#pragma once
// The gyroscope fragment of a Kalibr imu.yaml (also read by VINS-Mono/Fusion and OpenVINS
// configs), written by `gyroprint-cli noise --format kalibr` and the GUI's
// "Export for Kalibr / VINS". Qt-free.
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"

namespace gp {

// One gyro axis: its channel name and its IEEE-952 coefficients (SI, as NoiseCoefficients
// holds them), or nullopt when the axis was not analysed.
struct KalibrAxis {
    std::string name;
    std::optional<NoiseCoefficients> coefficients;
};

// The YAML text, three fields (continuous-time noise densities, SI):
//
//   gyroscope_noise_density: N   [rad/s/sqrt(Hz)]   = angle random walk N in rad/sqrt(s)
//   gyroscope_random_walk:   K   [rad/s^2/sqrt(Hz)] = rate random walk K in rad/s/sqrt(s)
//   update_rate:             update_rate_hz [Hz]
//
// (rad/s/sqrt(Hz) and rad/sqrt(s) are the same unit, as are rad/s^2/sqrt(Hz) and
// rad/s/sqrt(s): the numbers are N and K unchanged. From IEEE units: N [deg/sqrt(h)] * pi/180/60,
// K [deg/h/sqrt(h)] * pi/180/3600/60.) Kalibr takes one value per field, so each field is the
// largest (most pessimistic) value over the analysed gyro axes, and a comment names the axis it
// comes from; every axis is listed in a comment ("not analysed" for an axis without
// coefficients), and the axes without a value for a field (N or K not observable) are named.
// Accelerometer axes (by name, accelerometer_names() in sensor_columns.hpp: Accel_X, a_x, ...)
// are listed as skipped and never give a gyroscope value. Numbers are printed %.6e.
//
// Not observable: when no analysed axis has a finite N (or K), the field's value is `.nan`
// (YAML's not-a-number) and a comment line before the fields says which term is not observable
// and why, so a user must replace it (e.g. from the datasheet) before calibrating; nothing is
// guessed. `comments` are written first, one "# " line each (source, settings...).
//
// Throws gp::SettingsError when no gyro axis has coefficients or update_rate_hz is not a
// positive finite number.
std::string kalibr_imu_yaml(const std::vector<KalibrAxis>& axes, double update_rate_hz,
                            const std::vector<std::string>& comments = {});

}   // namespace gp
