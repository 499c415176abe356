// Kalibr imu.yaml gyroscope fragment (kalibr_writer.hpp).
#include "gyroprint/io/kalibr_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/recording/sensor_columns.hpp"

namespace gp {
namespace {

std::optional<double> finite(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? v : std::nullopt;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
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
    std::vector<std::string> names;
    for (const auto& a : axes) names.push_back(a.name);
    const std::vector<bool> accel = accelerometer_names(names);
    std::optional<double> n, k;
    std::string n_axis, k_axis;
    std::vector<std::string> gyro, with_n, with_k, no_n, no_k, skipped;
    std::string per_axis;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& a = axes[i];
        if (accel[i]) {
            // Kalibr's accelerometer fields are another model; never a gyroscope value.
            per_axis += "#   " + a.name + ": skipped, an accelerometer axis (not a gyroscope)\n";
            skipped.push_back(a.name);
            continue;
        }
        if (!a.coefficients) {
            per_axis += "#   " + a.name + ": not analysed\n";
            continue;
        }
        gyro.push_back(a.name);
        const auto an = finite(a.coefficients->N.value), ak = finite(a.coefficients->K.value);
        if (an && (!n || *an > *n)) n = an, n_axis = a.name;
        if (ak && (!k || *ak > *k)) k = ak, k_axis = a.name;
        (an ? with_n : no_n).push_back(a.name);
        (ak ? with_k : no_k).push_back(a.name);
        per_axis += "#   " + a.name + ": noise density " + number_or_nan(an) + ", random walk " +
                    number_or_nan(ak) + "\n";
    }
    if (gyro.empty())
        throw SettingsError(skipped.empty() ? "Kalibr export: no analysed gyro axis"
                                            : "Kalibr export: no analysed gyro axis (" + join(skipped) +
                                                  ": accelerometer, not written as gyroscope noise)");

    std::string s = "# Kalibr / VINS IMU noise model (gyroscope) from Gyroprint " + std::string(version()) + "\n";
    for (const auto& c : comments) s += "# " + c + "\n";
    s += "# per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used below:\n" + per_axis;
    auto of = [&](const std::vector<std::string>& with) {
        return with.size() > 1 ? " (the largest of " + join(with) + ")"
                               : gyro.size() > 1 ? std::string(" (the only axis with a value)") : std::string();
    };
    if (n) s += "# gyroscope_noise_density is the value of " + n_axis + of(with_n) + "\n";
    if (k) s += "# gyroscope_random_walk is the value of " + k_axis + of(with_k) + "\n";
    if (n && !no_n.empty())
        s += "# no noise density (N not observable) on: " + join(no_n) + "\n";
    if (k && !no_k.empty())
        s += "# no random walk (K not observable) on: " + join(no_k) + "\n";
    if (!n)
        s += "# gyroscope_noise_density is not observable in this recording (no -1/2 slope region on " + join(no_n) +
             "): .nan must be replaced, e.g. from the datasheet\n";
    if (!k)
        s += "# gyroscope_random_walk is not observable in this recording (no +1/2 slope region on " + join(no_k) +
             "): record longer, or replace .nan, e.g. from the datasheet\n";
    s += "gyroscope_noise_density: " + number_or_nan(n) + "   # [ rad / s / sqrt(Hz) ]  ( gyro \"white noise\" )\n";
    s += "gyroscope_random_walk: " + number_or_nan(k) + "   # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.10g", update_rate_hz);
    s += std::string("update_rate: ") + rate + "   # Hz\n";
    return s;
}

} // namespace gp
