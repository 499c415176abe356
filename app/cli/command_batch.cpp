// gyroprint-cli batch: every recording of a folder, analysed in parallel, into one summary CSV
// (one row per file and axis) plus a results file per recording, for characterisation benches.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>

#include <tbb/parallel_for.h>

#include "batch_names.hpp"
#include "batch_shard.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/output_guard.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "gyroprint/noise/noise_spec.hpp"

namespace gp::cli {
namespace {

namespace fs = std::filesystem;

bool is_recording(const fs::path& p) {
    static const char* const exts[] = {".csv", ".tsv",  ".txt",  ".dat",
                                       ".h5",  ".hdf5", ".mcap", ".db3"};
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (p.filename().string().find(".gyroprint.") != std::string::npos)
        return false;   // our own results
    return std::any_of(std::begin(exts), std::end(exts), [&](const char* e) { return ext == e; });
}

std::string cell(const std::optional<double>& v, double (*conv)(double)) {
    if (!v || !std::isfinite(*v)) return "";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", conv(*v));
    return buf;
}

// The five coefficients in IEEE units, each cell after a comma.
std::string ieee_cells(const NoiseCoefficients& c) {
    std::string s;
    for (NoiseTerm t : kAllNoiseTerms) {
        s += ',';
        s += cell(c[t].value, ieee_conversion(t));
    }
    return s;
}

// One recording of the folder: its channels' analyses, or why it could not be analysed.
struct Analysed {
    std::string path;
    Recording recording;
    std::vector<EmdavResult> results;   // one per channel
    std::vector<std::size_t> samples;   // one per channel (the recording's samples are released)
    std::string error;
};

// summary.csv's header; --spec adds the verdict columns.
std::string summary_header(bool with_spec) {
    return std::string(
               "file,axis,rate_hz,samples,duration_s,input_units,Q_arcsec,N_deg_per_sqrt_h,"
               "B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_h2,imfs,recommended_level,status,"
               "message,"
               "results_file") +
           (with_spec ? ",pass,failed_terms\n" : "\n");
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
    return s;
}

}   // namespace

Runner add_batch_command(CLI::App& app) {
    struct Opts {
        std::string dir;
        std::string output;
        std::string units;
        std::string spec;
        std::string shard;
        std::vector<std::string> merge;
        InputOptions in;   // --column, --rate, --tau0, --time-unit for every file
        EmdOptions emd;
        bool results = true;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand(
        "batch",
        "Analyse every recording in DIR (.csv .tsv .txt .dat .h5 .hdf5 .mcap .db3, and ROS 2 bag "
        "folders) in parallel: OUT/summary.csv with one row per file and axis (level-0 IEEE-952 "
        "coefficients, recommended denoising level, status) and OUT/<name>.<axis>.gyroprint.h5 "
        "results. A file that cannot be read is reported in its row; the others still run");
    cmd->add_option("DIR", o->dir, "Folder of recordings")->check(CLI::ExistingDirectory);
    cmd->add_option("--output,-o", o->output, "Output folder (created if missing)")->required();
    cmd->add_option("--units", o->units, "Rate unit when a file does not say (default deg/s)");
    o->in.command = "batch";
    cmd->add_option(
        "--column,-c", o->in.column,
        "Gyro columns of every file by header name or 1-based index, comma-separated "
        "(Gyro_X,Gyro_Z or 1,3; default: every gyro column, never accelerometer columns)");
    auto* rate =
        cmd->add_option(
               "--rate", o->in.rate_hz,
               "Sample rate in Hz for every file (default: each file's time column, else a "
               "comment line such as '# sample_rate: 100'; a file with neither is reported "
               "in its row)")
            ->check(positive_number());
    cmd->add_option("--tau0", o->in.tau0_s,
                    "Sample interval in s for every file (alternative to --rate)")
        ->check(positive_number())
        ->excludes(rate);
    cmd->add_option("--time-unit", o->in.time_unit,
                    "Unit of the time columns: s, ms, us or ns (default: from the header)")
        ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
    cmd->add_option(
        "--topic", o->in.topic,
        "sensor_msgs/msg/Imu topic to read from every ROS 2 bag and .mcap in DIR (default: "
        "each bag's only Imu topic); other recordings are read as usual");
    add_emd_options(*cmd, o->emd);
    cmd->add_flag("!--no-results", o->results, "Do not write the per-recording results files");
    auto* spec =
        cmd->add_option(
               "--spec", o->spec,
               "JSON file of limits per coefficient (and axis): summary.csv gains pass and "
               "failed_terms columns; exit 3 when a recording fails")
            ->check(CLI::ExistingFile);
    auto* shard =
        cmd->add_option("--shard", o->shard,
                        "K/N: analyse only the K-th (1..N) of N contiguous slices of the sorted "
                        "recordings, for batch --merge");
    cmd->add_option("--merge", o->merge,
                    "Merge the --output folders of all N --shard runs into --output (no DIR)")
        ->expected(1, -1)
        ->excludes(spec)
        ->excludes(shard);

    return [o]() {
        if (!o->merge.empty()) {
            if (!o->dir.empty())
                throw UsageError("batch --merge takes the shard folders, not DIR " + o->dir);
            return merge_batch_shards(o->merge, o->output);
        }
        if (o->dir.empty()) throw UsageError("batch: DIR is required (or --merge OUT1 ... OUTn)");
        check_input_options(o->in);   // once, not per file
        const std::optional<Shard> sharded =
            o->shard.empty() ? std::nullopt : std::optional(parse_shard(o->shard));
        const std::optional<NoiseSpec> limits =
            o->spec.empty() ? std::nullopt : std::optional(read_noise_spec(o->spec));
        std::vector<fs::path> inputs;
        for (const auto& e : fs::directory_iterator(o->dir)) {
            if (e.is_regular_file() && is_recording(e.path()))
                inputs.push_back(e.path());
            else if (e.is_directory() && looks_like_bag(e.path().string()))
                inputs.push_back(e.path());
        }
        std::sort(inputs.begin(), inputs.end());
        if (inputs.empty())
            throw InputError(o->dir,
                             "no recordings found (expected .csv, .txt, .h5, .mcap ... files)");
        if (sharded) {
            const auto [first, last] = shard_slice(inputs.size(), *sharded);
            inputs = std::vector<fs::path>(inputs.begin() + std::ptrdiff_t(first),
                                           inputs.begin() + std::ptrdiff_t(last));
        }
        std::error_code ec;
        fs::create_directories(o->output, ec);
        if (ec) throw InputError(o->output, "cannot create the output folder: " + ec.message());

        EmdavSettings s;
        s.method = make_emd_method(o->emd);
        s.emd = make_emd_settings(o->emd);
        s.ensemble = make_ensemble_settings(o->emd);
        s.keep_imfs = false;

        std::vector<std::string> input_names;
        for (const auto& p : inputs) input_names.push_back(p.string());
        const std::string summary_path = (fs::path(o->output) / "summary.csv").string();
        check_outputs_are_not_inputs({{summary_path, "--output " + o->output + ":"}}, input_names);

        // Files in parallel; each analysis also parallelises inside (oneTBB shares the cores).
        // The results files are named and written afterwards in the sorted order of the
        // inputs, so that names made unique are the same from run to run.
        std::vector<Analysed> analysed(inputs.size());
        std::mutex log;
        tbb::parallel_for(std::size_t(0), inputs.size(), [&](std::size_t i) {
            Analysed& a = analysed[i];
            a.path = inputs[i].string();
            try {
                InputOptions in = o->in;
                in.checked = true;
                in.input = a.path;
                if (!looks_like_bag(a.path))
                    in.topic.clear();   // --topic is for the bags of the folder
                in.units = o->units;
                a.recording = load_recording(in);
                for (auto& ch : a.recording.channels) {
                    a.results.push_back(
                        run_emdav(ch.samples, a.recording.sample_rate_hz, ch.unit, s));
                    // Only the counts are reported: the samples need not wait for the other files.
                    a.samples.push_back(ch.samples.size());
                    std::vector<double>().swap(ch.samples);
                }
            } catch (const std::exception& e) {
                a.error = dynamic_cast<const std::bad_alloc*>(&e)
                              ? a.path + ": out of memory while reading or analysing it"
                              : std::string(e.what());
                std::lock_guard lock(log);
                std::cerr << "error: " << a.error << "\n";
            }
        });
        const std::string settings = results_settings_json(
            {s, describe_settings(s), "gyroprint-cli " + std::string(version())});
        ResultsNames names;
        std::vector<BatchInput> rows(inputs.size());
        std::size_t errors = 0, failed_spec = 0;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            Analysed& a = analysed[i];
            BatchInput& out = rows[i];
            out.name = inputs[i].filename().string();
            for (std::size_t k = 0; a.error.empty() && k < a.results.size(); ++k) {
                const auto& ch = a.recording.channels[k];
                const auto& r = a.results[k];
                std::string file;
                if (o->results) {
                    file = names.take(out.name, ch.name);
                    const std::string target = (fs::path(o->output) / file).string();
                    try {
                        check_outputs_are_not_inputs({{target, "results file"}}, input_names);
                        write_emdav_results(target, r,
                                            {a.path, a.recording.label, ch.name, settings});
                    } catch (const std::exception& e) {
                        a.error = e.what();
                        std::cerr << "error: " << e.what() << "\n";
                        break;
                    }
                }
                const auto& c = r.levels.front().coefficients;
                const double hz = a.recording.sample_rate_hz;
                char meta[160];
                std::snprintf(meta, sizeof meta, "%.10g,%zu,%.6g,%s", hz, a.samples[k],
                              double(a.samples[k]) / hz, std::string(unit_name(ch.unit)).c_str());
                std::optional<SpecVerdict> verdict;
                if (limits) verdict = check_against_spec(c, ch.name, *limits);
                if (verdict && !verdict->pass) out.failed_spec = true;
                out.rows.push_back(
                    {ch.name,
                     csv_escape(a.path) + "," + csv_escape(ch.name) + "," + meta + ieee_cells(c) +
                         "," + std::to_string(r.levels.size() - 1) + "," +
                         std::to_string(r.recommended_level) + ",ok," +
                         (verdict ? csv_escape(join(verdict->reasons, "; ")) : std::string()) + ",",
                     file,
                     (verdict ? std::string(verdict->pass ? ",true," : ",false,") +
                                    csv_escape(join(verdict->failed_terms, ";"))
                              : std::string()) +
                         "\n"});
            }
            if (!a.error.empty()) {
                out.error = true;
                ++errors;
                out.rows.push_back(
                    {"", csv_escape(a.path) + ",,,,,,,,,,,,,error," + csv_escape(a.error) + ",", "",
                     std::string(limits ? ",false," : "") + "\n"});
            }
            failed_spec += out.failed_spec;
        }
        std::string summary = summary_header(limits.has_value());
        for (const auto& in : rows)
            for (const auto& r : in.rows) summary += r.head + csv_escape(r.results_file) + r.tail;
        if (sharded)
            write_shard_manifest(o->output, *sharded, summary_header(limits.has_value()), settings,
                                 rows);
        write_text_atomically(summary_path, summary);
        std::cerr << inputs.size() - errors << " of " << inputs.size()
                  << " recordings analysed; summary: " << summary_path << "\n";
        if (limits)
            std::cerr << failed_spec + errors << " of " << inputs.size()
                      << " recordings fail the spec " << o->spec << "\n";
        // A shard whose files all failed is not a failed task: the merge judges the whole lot.
        if (sharded && errors == inputs.size()) return limits && errors > 0 ? kExitSpec : 0;
        return batch_exit_status(inputs.size(), errors, failed_spec, limits.has_value());
    };
}

}   // namespace gp::cli
