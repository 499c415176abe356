// gyroprint-cli noise: IEEE-952 coefficients as JSON (the contract), Kalibr YAML or CSV.
#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "gyroprint/io/kalibr_writer.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/noise/series_noise.hpp"

namespace gp::cli {
namespace {

// Every analysed axis; the core writer takes the largest (kalibr_writer.hpp).
std::string kalibr_yaml(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::vector<KalibrAxis> in;
    for (std::size_t i = 0; i < axes.size(); ++i) in.push_back({rec.channels[i].name, axes[i]});
    std::vector<std::string> comments{"from gyroprint-cli noise, " + rec.source};
    if (!rec.timing.rate_from_comment.empty())
        comments.push_back("update_rate as stated in the comments of the recording (" + rec.timing.rate_from_comment + ")");
    return kalibr_imu_yaml(in, rec.sample_rate_hz, comments);
}

std::string csv_rows(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::string s = "axis,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_h2,method\n";
    auto cell = [](const std::optional<double>& v, double (*conv)(double)) {
        std::string c;
        if (v && std::isfinite(*v)) append_number(c, conv(*v));
        return c;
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
        double tau_min = 0, tau_max = 0;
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
    cmd->add_option("--tau-min", o->tau_min,
                    "Shortest averaging time (s) the coefficients may use (default: chosen from the curve)")
        ->check(positive_number());
    cmd->add_option("--tau-max", o->tau_max,
                    "Longest averaging time (s) the coefficients may use (default: the whole curve)")
        ->check(positive_number());

    return [o]() {
        check_outputs(o->in, {{o->output, "--output"}});
        if (o->tau_min > 0 && o->tau_max > 0 && o->tau_max <= o->tau_min)
            throw UsageError("--tau-max must be larger than --tau-min");
        SeriesNoiseSettings settings;
        settings.method = *parse_noise_method(o->method);
        settings.tau_min_s = o->tau_min;
        settings.tau_max_s = o->tau_max;
        // JSON describes one column (the contract); kalibr and csv cover every gyro axis.
        Recording rec = o->format == "json" ? std::move(load_channel(o->in).recording) : load_recording(o->in);
        std::vector<NoiseCoefficients> axes;
        std::optional<SeriesNoise> first;
        for (const auto& ch : rec.channels) {
            try {
                SeriesNoise sn = analyse_series_noise(ch.samples, rec.sample_rate_hz, ch.unit, settings);
                axes.push_back(sn.coefficients);
                if (!first) first = std::move(sn);
            } catch (const SettingsError& e) {
                throw InputError(o->in.input, std::string(e.what()));
            }
        }
        if (o->format == "json")
            emit(o->output, noise_json(*first, rec.channels.front().unit, rec.sample_rate_hz));
        else if (o->format == "kalibr") emit(o->output, kalibr_yaml(rec, axes));
        else emit(o->output, csv_rows(rec, axes));
        return 0;
    };
}

} // namespace gp::cli
