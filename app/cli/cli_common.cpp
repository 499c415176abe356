#include "cli_common.hpp"
#include "number_checks.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/recording/sensor_columns.hpp"
#include "gyroprint/recording/timestamp_check.hpp"

namespace gp::cli {
namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// "100 s", "33.3 min", "2.78 h", "11.6 days".
std::string duration(double s) {
    if (s < 120) return num(s) + " s";
    if (s < 7200) return num(std::round(s / 6) / 10) + " min";
    if (s < 172800) return num(std::round(s / 36) / 100) + " h";
    return num(std::round(s / 8640) / 10) + " days";
}

// The reader's generic "set the sample rate" / "set the time unit" in the CLI's words.
std::string cli_wording(const NeedsOptionError& e) {
    std::string s = e.problem();
    if (e.option() == NeedsOptionError::Option::SampleRate)
        s += "; give --rate HZ or --tau0 S";
    else if (!e.likely().empty() && e.likely() != "s")
        s += "; give --time-unit " + e.likely() + " or --time-unit s";
    else
        s += "; give --time-unit (s, ms, us or ns)";
    if (!e.alternative().empty()) s += ", or " + e.alternative();
    return s;
}

}   // namespace

void add_input_options(CLI::App& cmd, InputOptions& o, bool with_rate, bool with_units) {
    o.command = cmd.get_name();
    cmd.add_option(
           "INPUT", o.input,
           "Recording: text/CSV/TSV or HDF5 file, ROS 2 bag, or - for text on standard input")
        ->required();
    cmd.add_option(
        "--column,-c", o.column,
        o.command == "noise"
            ? "Gyro column(s) by header name or 1-based index, comma-separated (Gyro_X,Gyro_Z "
              "or 1,3); several only with --format csv or kalibr (default: every gyro column, "
              "json takes the first; accelerometer columns are never taken by default)"
            : "Gyro column by header name or 1-based index (default: the first numeric column "
              "that is neither the time column nor an accelerometer column)");
    cmd.add_option(
        "--dataset", o.dataset,
        "HDF5 dataset path (default: Gyroprint's /recording/rate or the only 1-D dataset)");
    if (with_rate) {
        auto* rate =
            cmd.add_option("--rate", o.rate_hz,
                           "Sample rate in Hz (default: from the time column, else from a comment "
                           "line such as '# sample_rate: 100' before the data; a file with neither "
                           "needs --rate or --tau0)")
                ->check(positive_number());
        cmd.add_option("--tau0", o.tau0_s, "Sample interval in s (alternative to --rate)")
            ->check(positive_number())
            ->excludes(rate);
        cmd.add_option(
               "--time-unit", o.time_unit,
               "Unit of the time column: s, ms, us or ns (default: from its header; a header "
               "without a unit whose interval is 1 or more is an error asking for it)")
            ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
    }
    if (with_units)
        cmd.add_option("--units", o.units,
                       "Rate unit of the data: deg/s, rad/s or deg/h (default: from the column "
                       "header, else deg/s)");
    cmd.add_option("--topic", o.topic,
                   "ROS 2 bag (folder, .db3) or .mcap: sensor_msgs/msg/Imu topic to read "
                   "(default: the only Imu topic); axes x,y,z from angular_velocity, rad/s");
    cmd.add_option("--profile", o.profile,
                   "Text import profile: auto (default, detected from the header), euroc, xsens, "
                   "px4 or generic (docs/input-formats.md)")
        ->check(CLI::IsMember({"auto", "euroc", "xsens", "px4", "generic"}));
    cmd.add_option("--gaps", o.gaps,
                   "Timestamp gap policy: error (default) or interpolate (fill by linear "
                   "interpolation, reported)")
        ->check(CLI::IsMember({"error", "interpolate"}));
}

std::vector<std::string> column_list(const std::string& column) {
    std::vector<std::string> out;
    if (column.empty()) return out;
    std::size_t b = 0;
    while (true) {
        const std::size_t e = column.find(',', b);
        std::string item = column.substr(b, e == std::string::npos ? std::string::npos : e - b);
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item.empty())
            throw UsageError("--column '" + column +
                             "': an empty name in the list (expected names or 1-based "
                             "indices separated by commas, e.g. Gyro_X,Gyro_Z or 1,3)");
        out.push_back(item);
        if (e == std::string::npos) break;
        b = e + 1;
    }
    return out;
}

void check_input_options(const InputOptions& o) {
    if (o.checked) return;
    (void)column_list(o.column);
    const std::string range = "outside " + num(kMinPlausibleRateHz) + " Hz to " +
                              num(kMaxPlausibleRateHz) + " Hz, implausible for a gyro recording";
    if (o.rate_hz) {
        const double r = *o.rate_hz;
        const std::string tau0 = "if " + num(r) + " s is the sample interval, give --tau0 " +
                                 num(r) + " (= --rate " + num(1 / r) + ")";
        if (r < kMinPlausibleRateHz)
            throw UsageError("--rate " + num(r) + ": one sample every " + duration(1 / r) + " is " +
                             range + "; " + tau0);
        if (r > kMaxPlausibleRateHz)
            throw UsageError("--rate " + num(r) + " Hz is " + range + "; check the value");
        if (r <= 0.1)
            std::cerr << "warning: --rate " << num(r) << " Hz means one sample every "
                      << duration(1 / r) << "; " << tau0 << "\n";
    }
    if (o.tau0_s) {
        const double t = *o.tau0_s;
        const std::string rate =
            "if " + num(t) + " is the sample rate in Hz, give --rate " + num(t);
        if (1 / t < kMinPlausibleRateHz)
            throw UsageError("--tau0 " + num(t) + ": one sample every " + duration(t) + " (" +
                             num(1 / t) + " Hz) is " + range + "; " + rate);
        if (1 / t > kMaxPlausibleRateHz)
            throw UsageError("--tau0 " + num(t) + " s (" + num(1 / t) + " Hz) is " + range +
                             "; check the value");
        if (t >= 10)
            std::cerr << "warning: --tau0 " << num(t) << " s means one sample every " << duration(t)
                      << " (" << num(1 / t) << " Hz); " << rate << "\n";
    }
}

namespace {
std::string g_current_input;   // written only by single-file commands, on the main thread
}   // namespace

const std::string& current_input() { return g_current_input; }

Recording load_recording(const InputOptions& o) {
    if (!o.checked) g_current_input = o.input;
    check_input_options(o);
    ReadOptions ro;
    ro.columns = column_list(o.column);
    ro.dataset = o.dataset;
    if (o.rate_hz) ro.rate_hz = *o.rate_hz;
    if (o.tau0_s) ro.rate_hz = 1.0 / *o.tau0_s;
    if (!o.time_unit.empty()) {
        auto tu = parse_time_unit(o.time_unit);
        if (!tu)
            throw UsageError("--time-unit: unknown unit '" + o.time_unit +
                             "' (expected s, ms, us or ns)");
        ro.time_unit = *tu;
    }
    if (!o.units.empty()) {
        auto u = parse_rate_unit(o.units);
        if (!u)
            throw UsageError("--units: unknown unit '" + o.units +
                             "' (expected deg/s, rad/s or deg/h)");
        ro.unit = *u;
    }
    ro.accelerometers = o.accelerometers;
    if (!o.accel_units.empty()) {
        auto u = parse_accel_unit(o.accel_units);
        if (!u)
            throw UsageError("--accel-units: unknown unit '" + o.accel_units +
                             "' (expected g, mg, ug or m/s^2)");
        ro.accel_unit = *u;
    }
    ro.gaps = o.gaps == "interpolate" ? GapPolicy::Interpolate : GapPolicy::Error;
    ro.profile = parse_import_profile(o.profile).value_or(ImportProfile::Auto);

    // A topic only means something in a bag: silently reading a CSV instead hides a wrong INPUT.
    if (!o.topic.empty() && (o.input == kStandardInputName || !looks_like_bag(o.input)))
        throw UsageError("--topic " + o.topic + ": " + o.input +
                         " is not a ROS 2 bag or MCAP file; --topic applies only to those");
    Recording rec;
    try {
        if (o.input == kStandardInputName)
            rec = read_recording_bytes(read_standard_input(), kStandardInputLabel, ro);
        else if (looks_like_bag(o.input) && o.accelerometers)
            throw InputError(o.input, "accelerometer columns are read from text recordings only");
        else
            rec = looks_like_bag(o.input) ? read_bag_recording(o.input, o.topic, ro)
                                          : read_recording(o.input, ro);
    } catch (const NeedsOptionError& e) { throw InputError(e.where(), cli_wording(e)); }
    if (rec.channels.empty())
        throw InputError(o.input, "no gyro column found (expected at least one numeric column)");
    // An explicit rate wins over the one implied by a time column; a different one is said.
    if (ro.rate_hz) {
        if (rec.timing.has_time_column && rec.sample_rate_hz > 0 &&
            std::abs(*ro.rate_hz / rec.sample_rate_hz - 1) > 0.01)
            rec.timing.warnings.push_back(
                (o.tau0_s ? "--tau0 " + num(*o.tau0_s) + " s (" + num(*ro.rate_hz) + " Hz)"
                          : "--rate " + num(*ro.rate_hz) + " Hz") +
                " overrides the time column, which gives " + num(rec.sample_rate_hz) + " Hz");
        rec.sample_rate_hz = *ro.rate_hz;
    }
    if (ro.unit)
        for (auto& c : rec.channels) c.unit = *ro.unit;
    if (!(rec.sample_rate_hz > 0) || !std::isfinite(rec.sample_rate_hz))
        throw InputError(o.input, "sample rate is not a positive number; give --rate");
    if (o.warn)
        for (const auto& w : rec.timing.warnings)
            std::cerr << "warning: " << o.input << ": " << w << "\n";
    return rec;
}

LoadedChannel load_channel(const InputOptions& o) {
    const auto columns = column_list(o.column);
    if (columns.size() > 1)
        throw UsageError("--column " + o.column + ": " +
                         (o.command == "noise" ? "noise --format json" : o.command) +
                         " analyses one column, got " + std::to_string(columns.size()) +
                         "; give one (noise --format csv or kalibr, and batch, take several)");
    LoadedChannel out{load_recording(o)};
    if (out.recording.channels.size() > 1) out.recording.channels.resize(1);   // first gyro column
    return out;
}

void add_emd_options(CLI::App& cmd, EmdOptions& o) {
    cmd.add_option_function<double>(
           "--sd",
           [&o](const double& v) {
               o.sd = v;
               o.sd_given = true;
           },
           "SD stop threshold of --stop sd and sd-imf, ratio-of-sums form "
           "sum((h_prev-h)^2)/sum(h_prev^2) (default 0.2); without --stop it selects sd-imf "
           "(SD together with the IMF condition); 0 turns the SD stop off so that every IMF is "
           "sifted exactly --max-sifts times")
        ->check(non_negative_number());
    cmd.add_option("--max-imfs", o.max_imfs, "Maximum number of IMFs (default floor(log2 N))")
        ->check(non_negative_number());
    cmd.add_option("--max-sifts", o.max_sifts,
                   "Sift cap per IMF (default: the stop rule's cap; with --sd 0 the exact count, "
                   "default 10)")
        ->check(positive_number());
    cmd.add_option("--stop", o.stop,
                   "Stop rule: fixed-imf (default: 10 sifts, then local sifts until the IMF "
                   "condition holds; true IMFs, a dyadic filter bank on white noise), "
                   "sd-imf (SD below --sd and the IMF condition), "
                   "sd (the paper's criterion, SD below --sd only: typically stops after ~2 "
                   "sifts, IMFs not guaranteed), s-number, fixed (exactly --max-sifts sifts, "
                   "default 10), rilling")
        ->check(CLI::IsMember({"fixed-imf", "sd-imf", "sd", "s-number", "fixed", "rilling"}));
    cmd.add_option("--spline", o.spline,
                   "Envelope spline: natural (default, the paper's) or not-a-knot")
        ->check(CLI::IsMember({"natural", "not-a-knot"}));
    cmd.add_option("--method", o.method, "Decomposition: emd (default), eemd or ceemdan")
        ->check(CLI::IsMember({"emd", "eemd", "ceemdan"}));
    cmd.add_option("--trials", o.trials,
                   "Ensemble size for eemd/ceemdan (default 50, at most " +
                       std::to_string(kMaxEnsembleTrials) + ")")
        ->check(CLI::Range(1, kMaxEnsembleTrials));
    cmd.add_option("--noise", o.noise,
                   "Added noise std for eemd/ceemdan, relative to the signal std (default 0.2)")
        ->check(positive_number());
    cmd.add_option("--seed", o.seed, "Random seed for eemd/ceemdan (default 12345)");
}

EmdSettings make_emd_settings(const EmdOptions& o) {
    EmdSettings s;
    s.sd_threshold = o.sd;
    s.max_imfs = o.max_imfs;
    s.spline = o.spline == "not-a-knot" ? SplineKind::NotAKnot : SplineKind::Natural;
    std::string stop = o.stop;
    if (stop.empty()) stop = o.sd == 0 ? "fixed" : o.sd_given ? "sd-imf" : "fixed-imf";
    if (stop == "fixed") {
        s.rule = StopRule::FixedSifts;
        s.fixed_sifts = o.max_sifts > 0 ? o.max_sifts : s.fixed_sifts;
        s.max_sifts = std::max(s.max_sifts, s.fixed_sifts);
    } else {
        if (stop == "fixed-imf")
            s.rule = StopRule::FixedThenImf;
        else if (stop == "sd-imf")
            s.rule = StopRule::SdWithImfCondition;
        else if (stop == "sd")
            s.rule = StopRule::Sd;
        else if (stop == "s-number")
            s.rule = StopRule::SNumber;
        else
            s.rule = StopRule::Rilling;
        if ((s.rule == StopRule::Sd || s.rule == StopRule::SdWithImfCondition) && o.sd == 0)
            throw UsageError("--sd 0 turns the SD stop off; it cannot be combined with --stop " +
                             stop);
        if (o.max_sifts > 0) s.max_sifts = o.max_sifts;
    }
    return s;
}

EmdMethod make_emd_method(const EmdOptions& o) {
    if (o.method == "eemd") return EmdMethod::Eemd;
    if (o.method == "ceemdan") return EmdMethod::Ceemdan;
    return EmdMethod::Emd;
}

EnsembleSettings make_ensemble_settings(const EmdOptions& o) {
    EnsembleSettings e;
    e.trials = o.trials;
    e.noise_amplitude = o.noise;
    e.seed = o.seed;
    return e;
}

void check_outputs(const InputOptions& in, const std::vector<NamedOutput>& outputs) {
    check_outputs_are_not_inputs(outputs, {in.input});
}

void emit(const std::string& path, const std::string& text) {
    if (path.empty() || path == "-") {
        std::cout << text;
        std::cout.flush();
    } else {
        write_text_atomically(path, text);
    }
}

}   // namespace gp::cli
