// gyroprint-cli noise: IEEE-952 coefficients as JSON (the contract), Kalibr YAML or CSV.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/noise/series_noise.hpp"

namespace gp::cli {
namespace {

std::string number_or_nan(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v)) return ".nan";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6e", *v);
    return buf;
}

// Kalibr's imu.yaml gyroscope fields (continuous-time densities, SI): the noise density is
// N in rad/s/sqrt(Hz) (= rad/sqrt(s)), the random walk is K in rad/s^2/sqrt(Hz). With several
// axes Kalibr takes one value: the largest (most pessimistic) axis is written.
std::string kalibr_yaml(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::optional<double> n, k;
    std::string per_axis;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& c = axes[i];
        if (c.N.value) n = std::max(n.value_or(0), *c.N.value);
        if (c.K.value) k = std::max(k.value_or(0), *c.K.value);
        per_axis += "#   " + rec.channels[i].name + ": noise density " + number_or_nan(c.N.value) +
                    ", random walk " + number_or_nan(c.K.value) + "\n";
    }
    std::string s = "# Kalibr IMU noise model (gyroscope) from gyroprint-cli noise, " + rec.source + "\n";
    s += "# per axis (rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)); the largest axis is used below:\n" + per_axis;
    if (!k) s += "# gyroscope_random_walk is not observable in this recording (no +1/2 slope region): record longer\n";
    s += "gyroscope_noise_density: " + number_or_nan(n) + "   # [ rad / s / sqrt(Hz) ]  ( gyro \"white noise\" )\n";
    s += "gyroscope_random_walk: " + number_or_nan(k) + "   # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.10g", rec.sample_rate_hz);
    s += std::string("update_rate: ") + rate + "   # Hz\n";
    return s;
}

std::string csv_rows(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::string s = "axis,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_h2,method\n";
    auto cell = [](const std::optional<double>& v, double (*conv)(double)) {
        if (!v || !std::isfinite(*v)) return std::string();
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", conv(*v));
        return std::string(buf);
    };
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& c = axes[i];
        s += rec.channels[i].name + "," + cell(c.Q.value, IeeeUnits::Q_arcsec) + "," +
             cell(c.N.value, IeeeUnits::N_deg_per_sqrt_h) + "," + cell(c.B.value, IeeeUnits::B_deg_per_h) + "," +
             cell(c.K.value, IeeeUnits::K_deg_per_h_per_sqrt_h) + "," + cell(c.R.value, IeeeUnits::R_deg_per_h2) +
             "," + (c.method == NoiseMethod::Fit ? "fit" : "slope") + "\n";
    }
    return s;
}

} // namespace

Runner add_noise_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        std::string method = "fit";
        std::string format = "json";
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("noise",
        "IEEE Std 952 coefficients from the overlapping Allan deviation (10 taus per decade). "
        "Default output: a JSON object with keys Q_arcsec, N_deg_per_sqrt_h, B_deg_per_h, "
        "K_deg_per_h_per_sqrt_h, R_deg_per_h2 (number, or null when not observable), method, "
        "sigma (1-sigma, same units), si");
    add_input_options(*cmd, o->in, true, true);
    cmd->add_option("--method", o->method,
                    "fit: weighted least squares of the five-term model (default); slope: the "
                    "standard read-off (N at 1 s, K at 3 s, B = floor/0.664, Q at sqrt 3, R at sqrt 2)")
        ->check(CLI::IsMember({"slope", "fit"}));
    cmd->add_option("--format", o->format,
                    "json (default: the selected column), kalibr (imu.yaml gyroscope fragment, every "
                    "axis, the largest written), csv (one row per axis)")
        ->check(CLI::IsMember({"json", "kalibr", "csv"}));
    cmd->add_option("--output,-o", o->output, "Output file (default: standard output)");

    return [o]() {
        const NoiseMethod method = *parse_noise_method(o->method);
        // JSON describes one column (the contract); kalibr and csv cover every gyro axis.
        Recording rec = o->format == "json" ? std::move(load_channel(o->in).recording) : load_recording(o->in);
        std::vector<NoiseCoefficients> axes;
        for (const auto& ch : rec.channels) {
            try {
                axes.push_back(analyse_series_noise(ch.samples, rec.sample_rate_hz, ch.unit, method).coefficients);
            } catch (const SettingsError& e) {
                throw InputError(o->in.input, std::string(e.what()));
            }
        }
        if (o->format == "json") emit(o->output, noise_json(axes.front()));
        else if (o->format == "kalibr") emit(o->output, kalibr_yaml(rec, axes));
        else emit(o->output, csv_rows(rec, axes));
        return 0;
    };
}

} // namespace gp::cli
