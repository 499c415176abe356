// Kalibr imu.yaml gyroscope fragment (kalibr_writer.hpp).
#include "gyroprint/io/kalibr_writer.hpp"

#include <cmath>
#include <cstdio>

#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/recording/sensor_columns.hpp"
#include "imu_noise_summary.hpp"

namespace gp {

std::string kalibr_imu_yaml(const std::vector<KalibrAxis>& axes, double update_rate_hz,
                            const std::vector<std::string>& comments) {
    using namespace detail;
    if (!(update_rate_hz > 0) || !std::isfinite(update_rate_hz))
        throw SettingsError("Kalibr export: the update rate must be a positive number of Hz");
    std::vector<std::string> names;
    for (const auto& a : axes) names.push_back(a.name);
    // Kalibr's accelerometer fields are another model; never a gyroscope value.
    const SensorNoise g = summarise_sensor(axes, accelerometer_names(names),
                                           "skipped, an accelerometer axis (not a gyroscope)");
    if (g.analysed.empty())
        throw SettingsError(g.skipped.empty()
                                ? "Kalibr export: no analysed gyro axis"
                                : "Kalibr export: no analysed gyro axis (" + join_names(g.skipped) +
                                      ": accelerometer, not written as gyroscope noise)");

    std::string s = "# Kalibr / VINS IMU noise model (gyroscope) from Gyroprint " +
                    std::string(version()) + "\n";
    for (const auto& c : comments) s += "# " + c + "\n";
    s += "# per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used below:\n" +
         g.per_axis;
    s += field_comments(g, "gyroscope_noise_density", "gyroscope_random_walk");
    s += "gyroscope_noise_density: " + number_or_nan(g.n) +
         "   # [ rad / s / sqrt(Hz) ]  ( gyro \"white noise\" )\n";
    s += "gyroscope_random_walk: " + number_or_nan(g.k) +
         "   # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.10g", update_rate_hz);
    s += std::string("update_rate: ") + rate + "   # Hz\n";
    return s;
}

}   // namespace gp
