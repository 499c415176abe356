// Kalibr imu.yaml gyroscope fragment (kalibr_writer.hpp).
#include "gyroprint/io/kalibr_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"

namespace gp {
namespace {

std::optional<double> finite(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? v : std::nullopt;
}

std::string number_or_nan(const std::optional<double>& v) {
    if (!finite(v)) return ".nan";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6e", *v);
    return buf;
}

} // namespace

std::string kalibr_imu_yaml(const std::vector<KalibrAxis>& axes, double update_rate_hz,
                            const std::vector<std::string>& comments) {
    if (!(update_rate_hz > 0) || !std::isfinite(update_rate_hz))
        throw SettingsError("Kalibr export: the update rate must be a positive number of Hz");
    std::optional<double> n, k;
    std::string per_axis;
    bool any = false;
    for (const auto& a : axes) {
        if (!a.coefficients) {
            per_axis += "#   " + a.name + ": not analysed\n";
            continue;
        }
        any = true;
        const auto an = finite(a.coefficients->N.value), ak = finite(a.coefficients->K.value);
        if (an) n = std::max(n.value_or(0), *an);
        if (ak) k = std::max(k.value_or(0), *ak);
        per_axis += "#   " + a.name + ": noise density " + number_or_nan(an) + ", random walk " +
                    number_or_nan(ak) + "\n";
    }
    if (!any) throw SettingsError("Kalibr export: no analysed gyro axis");

    std::string s = "# Kalibr / VINS IMU noise model (gyroscope) from Gyroprint " + std::string(version()) + "\n";
    for (const auto& c : comments) s += "# " + c + "\n";
    s += "# per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used below:\n" + per_axis;
    if (!n)
        s += "# gyroscope_noise_density is not observable in this recording (no -1/2 slope region): "
             ".nan must be replaced, e.g. from the datasheet\n";
    if (!k)
        s += "# gyroscope_random_walk is not observable in this recording (no +1/2 slope region): "
             "record longer, or replace .nan, e.g. from the datasheet\n";
    s += "gyroscope_noise_density: " + number_or_nan(n) + "   # [ rad / s / sqrt(Hz) ]  ( gyro \"white noise\" )\n";
    s += "gyroscope_random_walk: " + number_or_nan(k) + "   # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.10g", update_rate_hz);
    s += std::string("update_rate: ") + rate + "   # Hz\n";
    return s;
}

} // namespace gp
