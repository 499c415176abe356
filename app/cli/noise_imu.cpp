#include "noise_imu.hpp"

#include <cmath>
#include <cstdio>

#include "cli_common.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/noise/accel_units.hpp"

namespace gp::cli {
namespace {

std::string cell(const std::optional<double>& v, double (*conv)(double)) {
    if (!v || !std::isfinite(*v)) return std::string();
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", conv(*v));
    return buf;
}

double same(double v) { return v; }

std::vector<KalibrAxis> axes_of(const SensorAxes& s) {
    std::vector<KalibrAxis> out;
    if (s.rec)
        for (std::size_t i = 0; i < s.axes.size(); ++i)
            out.push_back({s.rec->channels[i].name, s.axes[i]});
    return out;
}

}   // namespace

std::vector<NoiseCoefficients> analyse_channels(const Recording& rec,
                                                const SeriesNoiseSettings& settings,
                                                const std::string& input) {
    std::vector<NoiseCoefficients> axes;
    for (const auto& ch : rec.channels) {
        // m/s^2 samples go through the rate machinery with a unit factor of 1 (SI in, SI out).
        const RateUnit unit = ch.accel_unit ? RateUnit::RadPerSec : ch.unit;
        try {
            axes.push_back(
                analyse_series_noise(ch.samples, rec.sample_rate_hz, unit, settings).coefficients);
        } catch (const SettingsError& e) { throw InputError(input, std::string(e.what())); }
    }
    return axes;
}

std::string accel_csv_rows(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::string s =
        "axis,Q_m_per_s,N_m_per_s_per_sqrt_h,N_m_per_s2_per_sqrt_Hz,B_ug,B_m_per_s2,"
        "K_m_per_s3_per_sqrt_Hz,R_m_per_s3,input_units,method\n";
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& c = axes[i];
        const auto& ch = rec.channels[i];
        s += ch.name + "," + cell(c.Q.value, same) + "," +
             cell(c.N.value, AccelUnits::N_m_per_s_per_sqrt_h) + "," + cell(c.N.value, same) + "," +
             cell(c.B.value, AccelUnits::B_ug) + "," + cell(c.B.value, same) + "," +
             cell(c.K.value, same) + "," + cell(c.R.value, same) + "," +
             std::string(unit_name(ch.accel_unit.value_or(AccelUnit::MetrePerSec2))) + "," +
             (c.method == NoiseMethod::Fit ? "fit" : "slope") + "\n";
    }
    return s;
}

std::string imu_yaml(ImuYamlFormat format, const SensorAxes& gyro, const SensorAxes& accel,
                     double inflate) {
    const Recording& rec = gyro.rec ? *gyro.rec : *accel.rec;
    ImuNoiseInput in;
    in.gyro = axes_of(gyro);
    in.accel = axes_of(accel);
    in.update_rate_hz = rec.sample_rate_hz;
    in.inflate = inflate;
    in.comments.push_back("from gyroprint-cli noise, " + rec.source);
    if (accel.rec) {
        std::string units;
        for (const auto& ch : accel.rec->channels)
            units += (units.empty() ? "" : ", ") + ch.name + " [" +
                     std::string(unit_name(ch.accel_unit.value_or(AccelUnit::MetrePerSec2))) + "]";
        in.comments.push_back("accelerometer columns " + units +
                              ", analysed in m/s^2 (g = 9.80665 m/s^2)");
    } else {
        in.comments.push_back("no accelerometer columns analysed");
    }
    if (!gyro.rec) in.comments.push_back("no gyroscope columns analysed");
    if (!rec.timing.rate_from_comment.empty())
        in.comments.push_back("update_rate as stated in the comments of the recording (" +
                              rec.timing.rate_from_comment + ")");
    return imu_noise_yaml(format, in);
}

}   // namespace gp::cli
