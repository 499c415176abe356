// gyroprint-cli noise: IEEE-952 coefficients as JSON (the contract), IMU noise YAML or CSV.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "gyroprint/io/kalibr_writer.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "noise_imu.hpp"

namespace gp::cli {
namespace {

// Every analysed axis; the core writer takes the largest (kalibr_writer.hpp).
std::string kalibr_yaml(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::vector<KalibrAxis> in;
    for (std::size_t i = 0; i < axes.size(); ++i) in.push_back({rec.channels[i].name, axes[i]});
    std::vector<std::string> comments{"from gyroprint-cli noise, " + rec.source};
    if (!rec.timing.rate_from_comment.empty())
        comments.push_back("update_rate as stated in the comments of the recording (" +
                           rec.timing.rate_from_comment + ")");
    return kalibr_imu_yaml(in, rec.sample_rate_hz, comments);
}

std::string csv_rows(const Recording& rec, const std::vector<NoiseCoefficients>& axes) {
    std::string s =
        "axis,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_h2,method\n";
    auto cell = [](const std::optional<double>& v, double (*conv)(double)) {
        std::string c;
        if (v && std::isfinite(*v)) append_number(c, conv(*v));
        return c;
    };
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& c = axes[i];
        s += rec.channels[i].name;
        for (NoiseTerm t : kAllNoiseTerms) {
            s += ',';
            s += cell(c[t].value, ieee_conversion(t));
        }
        s += c.method == NoiseMethod::Fit ? ",fit\n" : ",slope\n";
    }
    return s;
}

}   // namespace

Runner add_noise_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        std::string method = "fit";
        std::string format = "json";
        std::string output;
        double tau_min = 0, tau_max = 0;
        std::string sensor;   // "" = gyro, and for the YAML formats also stated-unit accelerometers
        double inflate = 1;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand(
        "noise",
        "IEEE Std 952 coefficients from the overlapping Allan deviation (10 taus per decade). "
        "Default output: a JSON object with keys Q_arcsec, N_deg_per_sqrt_h, B_deg_per_h, "
        "K_deg_per_h_per_sqrt_h, R_deg_per_h2 (number, or null when not observable), method, "
        "sigma (1-sigma, same units), si");
    add_input_options(*cmd, o->in, true, true);
    cmd->add_option(
           "--method", o->method,
           "fit: weighted least squares of the five-term model (default); slope: the "
           "standard read-off (N at 1 s, K at 3 s, B = floor/0.664, Q at sqrt 3, R at sqrt 2)")
        ->check(CLI::IsMember({"slope", "fit"}));
    cmd->add_option(
           "--format", o->format,
           "json (default: the selected column), kalibr (imu.yaml: every axis, the largest "
           "written; with accelerometer columns the whole IMU), openvins (kalibr_imu_chain.yaml), "
           "vins (acc_n, acc_w, gyr_n, gyr_w), csv (one row per axis)")
        ->check(CLI::IsMember({"json", "kalibr", "openvins", "vins", "csv"}));
    cmd->add_option("--sensor", o->sensor,
                    "gyro, accel or all (accel: csv or the YAML formats; default gyro, and for "
                    "kalibr, openvins, "
                    "vins also the accelerometer columns whose unit the header states)")
        ->check(CLI::IsMember({"gyro", "accel", "all"}));
    cmd->add_option(
        "--accel-units", o->in.accel_units,
        "Unit of the accelerometer columns when the header does not say: g, mg, ug or m/s^2");
    cmd->add_option(
           "--inflate", o->inflate,
           "kalibr, openvins, vins: multiply every noise value by this factor (the file says so)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--output,-o", o->output, "Output file (default: standard output)");
    cmd->add_option(
           "--tau-min", o->tau_min,
           "Shortest averaging time (s) the coefficients may use (default: chosen from the curve)")
        ->check(positive_number());
    cmd->add_option(
           "--tau-max", o->tau_max,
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
        const bool yaml = o->format == "kalibr" || o->format == "openvins" || o->format == "vins";
        if (o->sensor == "all" && !yaml)
            throw UsageError("--sensor all: " + o->format +
                             " describes one sensor; give --sensor gyro or accel, or a "
                             "--format kalibr, openvins or vins");
        if (o->sensor == "accel" && o->format == "json")
            throw UsageError("--sensor accel: give --format csv, kalibr, openvins or vins");
        if (o->inflate != 1 && !yaml)
            throw UsageError("--inflate applies to --format kalibr, openvins and vins");
        SensorAxes gyro, accel;
        if (o->format == "json") {   // one column, the contract
            Recording rec = std::move(load_channel(o->in).recording);
            const auto& ch = rec.channels.front();
            try {
                emit(o->output, noise_json(analyse_series_noise(ch.samples, rec.sample_rate_hz,
                                                                ch.unit, settings),
                                           ch.unit, rec.sample_rate_hz));
            } catch (const SettingsError& e) {
                throw InputError(o->in.input, std::string(e.what()));
            }
            return 0;
        }
        if (o->sensor != "accel") {
            gyro.rec = load_recording(o->in);
            gyro.axes = analyse_channels(*gyro.rec, settings, o->in.input);
        }
        // By default the YAML formats take the accelerometer columns too, when their unit is
        // stated (a unitless Accel_X may be in g or m/s^2) and no --column list chose the axes.
        if (o->sensor == "accel" || o->sensor == "all" ||
            (o->sensor.empty() && yaml && o->in.column.empty())) {
            InputOptions in = o->in;
            in.accelerometers = true;
            in.warn = !gyro.rec;
            try {
                accel.rec = load_recording(in);
            } catch (const InputError& e) {
                if (!o->sensor.empty()) throw;
                if (std::string(e.detail()).rfind("no accelerometer column", 0) != 0)
                    std::cerr << "note: accelerometer axes not analysed (" << e.what()
                              << "); give --accel-units and --sensor all to include them\n";
            }
            if (accel.rec) accel.axes = analyse_channels(*accel.rec, settings, o->in.input);
        }
        if (o->format == "csv") {
            emit(o->output, accel.rec ? accel_csv_rows(*accel.rec, accel.axes)
                                      : csv_rows(*gyro.rec, gyro.axes));
        } else if (o->format == "kalibr" && !accel.rec && o->inflate == 1) {
            emit(o->output, kalibr_yaml(*gyro.rec, gyro.axes));   // the gyroscope fragment
        } else {
            emit(o->output, imu_yaml(*parse_imu_yaml_format(o->format), gyro, accel, o->inflate));
        }
        return 0;
    };
}

}   // namespace gp::cli
