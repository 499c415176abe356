#include "export/kalibr.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace gp::ui {

static QByteArray numberOrNan(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v)) return ".nan";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6e", *v);
    return buf;
}

QByteArray kalibrYaml(const Dataset& d) {
    std::optional<double> n, k;
    QByteArray perAxis;
    int analysed = 0;
    const int axes = int(d.recording.channels.size());
    for (int a = 0; a < axes; ++a) {
        const QByteArray name = QByteArray::fromStdString(d.recording.channels[a].name);
        std::shared_ptr<const EmdavResult> r = d.axisAnalysed(a) ? d.axis_results[a]
                                             : (a == d.analysed_axis ? d.result : nullptr);
        if (!r || r->levels.empty()) {
            perAxis += "#   " + name + ": not analysed (Analysis > Analyse all axes)\n";
            continue;
        }
        ++analysed;
        const auto& c = r->levels[0].coefficients;
        if (c.N.value && std::isfinite(*c.N.value)) n = std::max(n.value_or(0), *c.N.value);
        if (c.K.value && std::isfinite(*c.K.value)) k = std::max(k.value_or(0), *c.K.value);
        perAxis += "#   " + name + ": noise density " + numberOrNan(c.N.value) + ", random walk " +
                   numberOrNan(c.K.value) + "\n";
    }
    if (analysed == 0) return {};
    QByteArray s = "# Kalibr / VINS IMU noise model (gyroscope) from Gyroprint " GYROPRINT_VERSION ", " +
                   QByteArray::fromStdString(d.from_session && !d.recording.source.empty() ? d.recording.source
                                                                                           : d.path.toStdString()) + "\n";
    s += "# sensor: " + QByteArray::fromStdString(d.recording.label) + "; level-0 (plain Allan variance) coefficients, " +
         d.analysed_with.describe().toUtf8() + "\n";
    s += "# per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used below:\n" + perAxis;
    if (!n) s += "# gyroscope_noise_density is not observable in this recording (no -1/2 slope region)\n";
    if (!k) s += "# gyroscope_random_walk is not observable in this recording (no +1/2 slope region): record longer\n";
    s += "gyroscope_noise_density: " + numberOrNan(n) + "   # [ rad / s / sqrt(Hz) ]  ( gyro \"white noise\" )\n";
    s += "gyroscope_random_walk: " + numberOrNan(k) + "   # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.10g", d.recording.sample_rate_hz);
    s += QByteArray("update_rate: ") + rate + "   # Hz\n";
    return s;
}

} // namespace gp::ui
