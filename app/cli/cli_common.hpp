#pragma once
// Options shared by every gyroprint-cli command and the loading of INPUT from them.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/output_guard.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gp::cli {

// Exit statuses of the contract: 2 = usage, 1 = bad data.
constexpr int kExitUsage = 2;
constexpr int kExitData = 1;
// batch --spec: a recording failed the spec (or could not be analysed).
constexpr int kExitSpec = 3;

// Thrown for option values CLI11 cannot check itself (e.g. an unknown unit); exits with 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct InputOptions {
    std::string command;   // the subcommand, for messages (set by add_input_options)
    std::string input;     // "-" = standard input (text only)
    std::string column;    // names or 1-based indices, comma-separated; empty = every gyro column
    std::string dataset;   // HDF5 dataset path
    std::optional<double> rate_hz;
    std::optional<double> tau0_s;
    std::string time_unit;   // unit of the time column: s, ms, us, ns ("" = from the header)
    std::string units;       // empty = from header, else deg/s
    std::string gaps = "error";
    std::string topic;   // ROS 2 bag / MCAP topic ("" = the only sensor_msgs/msg/Imu topic)
    std::string profile = "auto";   // text import profile: auto, euroc, xsens, px4, generic
    bool checked = false;   // check_input_options already ran (and warned) for these options
    bool accelerometers =
        false;                 // read the accelerometer columns (samples in m/s^2), text files only
    std::string accel_units;   // accelerometer unit override ("" = from the header)
    bool warn = true;   // print the recording's warnings (off for a second read of the same file)
};

void add_input_options(CLI::App& cmd, InputOptions& o, bool with_rate, bool with_units);

// Checks --rate / --tau0 (UsageError outside 1e-3 Hz .. 1e7 Hz, suggesting the other option;
// a warning on stderr for one sample every 10 s or slower) and --time-unit. load_recording
// calls it; a caller loading many files with the same options calls it once and sets
// `checked` in the copies.
void check_input_options(const InputOptions& o);
// The --column list: names or indices, comma-separated (UsageError for an empty item).
std::vector<std::string> column_list(const std::string& column);

// The selected channel of INPUT, with its sample rate and unit resolved as documented. A
// --column list of more than one column is a UsageError (the command analyses one column).
struct LoadedChannel {
    Recording recording;   // with exactly the selected channel
    std::vector<double>& samples() { return recording.channels.front().samples; }
    RateUnit unit() const { return recording.channels.front().unit; }
};
LoadedChannel load_channel(const InputOptions& o);
// INPUT of the command's load_recording ("" before it, and for batch's per-file loads): an
// out-of-memory error carries no name, main adds this one.
const std::string& current_input();
// Every selected channel (all gyro columns unless --column), rate and unit resolved.
Recording load_recording(const InputOptions& o);

struct EmdOptions {
    double sd = 0.2;
    bool sd_given = false;   // --sd on the command line: without --stop it selects sd-imf
    int max_imfs = 0;
    int max_sifts = 0;   // 0 = the rule's default cap
    std::string method = "emd";
    std::string stop;   // explicit stop rule; empty = fixed-imf, or from --sd
    std::string spline = "natural";
    int trials = 50;
    double noise = 0.2;
    unsigned long long seed = 12345;
};
void add_emd_options(CLI::App& cmd, EmdOptions& o);
EmdSettings make_emd_settings(const EmdOptions& o);
EmdMethod make_emd_method(const EmdOptions& o);
EnsembleSettings make_ensemble_settings(const EmdOptions& o);

// A usage error (exit 2) when one of `outputs` is INPUT (gp::check_outputs_are_not_inputs);
// every command calls it before it reads anything.
void check_outputs(const InputOptions& in, const std::vector<NamedOutput>& outputs);

// Writes `text` to `path` atomically, or to stdout when path is empty or "-".
void emit(const std::string& path, const std::string& text);

}   // namespace gp::cli
