// Kalibr, OpenVINS and VINS-Mono IMU noise files (imu_noise_yaml.hpp).
#include "gyroprint/io/imu_noise_yaml.hpp"

#include <cmath>
#include <cstdio>

#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/recording/units.hpp"
#include "imu_noise_summary.hpp"

namespace gp {
namespace {

using namespace detail;

std::string num10(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

// The four values and the keys each format gives them.
struct Keys {
    const char *acc_n, *acc_w, *gyr_n, *gyr_w;
};
Keys keys_of(ImuYamlFormat f) {
    if (f == ImuYamlFormat::Vins) return {"acc_n", "acc_w", "gyr_n", "gyr_w"};
    return {"accelerometer_noise_density", "accelerometer_random_walk", "gyroscope_noise_density",
            "gyroscope_random_walk"};
}

const char* format_title(ImuYamlFormat f) {
    switch (f) {
        case ImuYamlFormat::OpenVins:
            return "OpenVINS kalibr_imu_chain.yaml";
        case ImuYamlFormat::Vins:
            return "VINS-Mono / VINS-Fusion IMU";
        default:
            return "Kalibr imu.yaml";
    }
}

}   // namespace

std::optional<ImuYamlFormat> parse_imu_yaml_format(std::string_view s) {
    if (s == "kalibr") return ImuYamlFormat::Kalibr;
    if (s == "openvins") return ImuYamlFormat::OpenVins;
    if (s == "vins") return ImuYamlFormat::Vins;
    return std::nullopt;
}

std::string imu_noise_yaml(ImuYamlFormat format, const ImuNoiseInput& in) {
    if (!(in.update_rate_hz > 0) || !std::isfinite(in.update_rate_hz))
        throw SettingsError("IMU noise export: the update rate must be a positive number of Hz");
    if (!(in.inflate > 0) || !std::isfinite(in.inflate))
        throw SettingsError("IMU noise export: the inflation factor must be a positive number");
    const SensorNoise g =
        summarise_sensor(in.gyro, std::vector<bool>(in.gyro.size(), false), "", in.inflate);
    const SensorNoise a =
        summarise_sensor(in.accel, std::vector<bool>(in.accel.size(), false), "", in.inflate);
    if (g.analysed.empty() && a.analysed.empty())
        throw SettingsError("IMU noise export: no analysed gyro or accelerometer axis");
    const Keys k = keys_of(format);

    std::string s =
        std::string(format_title(format)) + " noise model from Gyroprint " + std::string(version());
    s = (format == ImuYamlFormat::Kalibr ? "" : "%YAML:1.0\n") + std::string("# ") + s + "\n";
    for (const auto& c : in.comments) s += "# " + c + "\n";
    s += in.inflate == 1 ? std::string("# values: as measured (not inflated)\n")
                         : "# values: the measured ones multiplied by " + num10(in.inflate) +
                               " (inflated on request; the per-axis lines are inflated too)\n";
    s += "# gyroscope per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used "
         "below:\n" +
         (in.gyro.empty() ? std::string("#   none analysed\n") : g.per_axis);
    s += "# accelerometer per axis (m/s^2/sqrt(Hz), m/s^3/sqrt(Hz)); the largest axis is used "
         "below:\n" +
         (in.accel.empty() ? std::string("#   none analysed\n") : a.per_axis);
    auto comments = [](const SensorNoise& n, const char* density, const char* walk,
                       const char* sensor) {
        if (!n.analysed.empty()) return field_comments(n, density, walk);
        return "# " + std::string(density) + ", " + walk + ": no " + sensor +
               " axis analysed; .nan must be replaced, e.g. from the datasheet\n";
    };
    s +=
        comments(a, k.acc_n, k.acc_w, "accelerometer") + comments(g, k.gyr_n, k.gyr_w, "gyroscope");

    const std::string pad = format == ImuYamlFormat::OpenVins ? "  " : "";
    auto line = [&](const char* key, const std::optional<double>& v, const char* comment) {
        return pad + key + ": " + number_or_nan(v) + "   # " + comment + "\n";
    };
    std::string values = line(k.acc_n, a.n, "[ m / s^2 / sqrt(Hz) ]   ( accel \"white noise\" )") +
                         line(k.acc_w, a.k, "[ m / s^3 / sqrt(Hz) ]   ( accel bias diffusion )") +
                         line(k.gyr_n, g.n, "[ rad / s / sqrt(Hz) ]   ( gyro \"white noise\" )") +
                         line(k.gyr_w, g.k, "[ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )");
    const std::string rate = num10(in.update_rate_hz);
    if (format == ImuYamlFormat::Kalibr) {
        s += values + "rostopic: " + in.rostopic + "\nupdate_rate: " + rate + "   # Hz\n";
    } else if (format == ImuYamlFormat::OpenVins) {
        const std::string eye3 =
            "    - [1.0, 0.0, 0.0]\n    - [0.0, 1.0, 0.0]\n    - [0.0, 0.0, 1.0]\n";
        s += "\nimu0:\n  T_i_b:\n    - [1.0, 0.0, 0.0, 0.0]\n    - [0.0, 1.0, 0.0, 0.0]\n"
             "    - [0.0, 0.0, 1.0, 0.0]\n    - [0.0, 0.0, 0.0, 1.0]\n" +
             values + "  rostopic: " + in.rostopic +
             "\n  time_offset: 0.0\n  update_rate: " + rate +
             "\n  # intrinsics: identity (no axis misalignment or scale calibrated here)\n  model: "
             "\"kalibr\"\n"
             "  Tw:\n" +
             eye3 + "  R_IMUtoGYRO:\n" + eye3 + "  Ta:\n" + eye3 + "  R_IMUtoACC:\n" + eye3 +
             "  Tg:\n    - [0.0, 0.0, 0.0]\n    - [0.0, 0.0, 0.0]\n    - [0.0, 0.0, 0.0]\n";
    } else {
        s += values + "g_norm: " + num10(kStandardGravity) +
             "   # standard gravity (m/s^2); use the local value\n" +
             "# update rate of the recording: " + rate + " Hz\n";
    }
    return s;
}

}   // namespace gp
