// Shards of gyroprint-cli batch: the slice, the manifest each shard leaves, and the merge.
#include "batch_shard.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch_names.hpp"
#include "cli_common.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/atomic_write.hpp"
#include "gyroprint/io/results_writer.hpp"

namespace gp::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kManifestFormat = "gyroprint-batch-shard";
constexpr int kManifestVersion = 1;

bool parse_int(std::string_view s, int& v) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size();
}

std::string read_text(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f)
        throw InputError(p.string(),
                         "cannot open; is this the --output folder of a batch --shard run?");
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

struct ShardOutput {
    std::string dir;
    Shard shard;
    std::string header, settings;
    std::vector<BatchInput> inputs;
};

template <class T>
T field(const json& j, const char* key, const std::string& where) {
    auto it = j.find(key);
    if (it == j.end()) throw InputError(where, std::string("key \"") + key + "\" is missing");
    try {
        return it->get<T>();
    } catch (const json::exception&) {
        throw InputError(where,
                         std::string("key \"") + key + "\" has the wrong type: " + it->dump());
    }
}

ShardOutput read_shard(const std::string& dir) {
    const fs::path path = fs::path(dir) / kShardManifest;
    const std::string where = path.string();
    json m;
    try {
        m = json::parse(read_text(path));
    } catch (const json::parse_error& e) {
        throw InputError(where, std::string("not valid JSON: ") + e.what());
    }
    if (!m.is_object() || m.value("format", "") != kManifestFormat)
        throw InputError(where, std::string("not a batch shard manifest (expected \"format\": \"") +
                                    kManifestFormat + "\")");
    if (field<int>(m, "version", where) != kManifestVersion)
        throw InputError(where, "written by another version of gyroprint-cli (manifest version " +
                                    m["version"].dump() + ", expected " +
                                    std::to_string(kManifestVersion) + ")");
    ShardOutput s{dir,
                  {field<int>(m, "shard", where), field<int>(m, "of", where)},
                  field<std::string>(m, "header", where),
                  field<std::string>(m, "settings", where),
                  {}};
    for (const auto& in : field<json>(m, "inputs", where)) {
        BatchInput b{field<std::string>(in, "name", where),
                     field<bool>(in, "error", where),
                     field<bool>(in, "failed_spec", where),
                     {}};
        for (const auto& r : field<json>(in, "rows", where))
            b.rows.push_back({field<std::string>(r, "axis", where),
                              field<std::string>(r, "head", where),
                              field<std::string>(r, "results_file", where),
                              field<std::string>(r, "tail", where)});
        s.inputs.push_back(std::move(b));
    }
    return s;
}

bool same_folder(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec);
}

}   // namespace

Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    Shard s;
    if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), s.k) ||
        !parse_int(std::string_view(text).substr(slash + 1), s.n))
        throw UsageError("--shard " + text + ": expected K/N, e.g. 2/8 (K counts from 1)");
    if (s.n < 1 || s.k < 1 || s.k > s.n)
        throw UsageError("--shard " + text +
                         ": K must be 1 to N and N at least 1 (K counts from 1; with a Slurm "
                         "array of 0..N-1 give $((SLURM_ARRAY_TASK_ID + 1))/N)");
    return s;
}

std::pair<std::size_t, std::size_t> shard_slice(std::size_t inputs, const Shard& s) {
    const auto at = [&](int k) { return inputs * std::size_t(k) / std::size_t(s.n); };
    return {at(s.k - 1), at(s.k)};
}

void write_shard_manifest(const std::string& out_dir, const Shard& s, const std::string& header,
                          const std::string& settings, const std::vector<BatchInput>& inputs) {
    json list = json::array();
    for (const auto& in : inputs) {
        json rows = json::array();
        for (const auto& r : in.rows)
            rows.push_back({{"axis", r.axis},
                            {"head", r.head},
                            {"results_file", r.results_file},
                            {"tail", r.tail}});
        list.push_back({{"name", in.name},
                        {"error", in.error},
                        {"failed_spec", in.failed_spec},
                        {"rows", rows}});
    }
    const json m = {
        {"format", kManifestFormat}, {"version", kManifestVersion}, {"shard", s.k},  {"of", s.n},
        {"header", header},          {"settings", settings},        {"inputs", list}};
    const fs::path path = fs::path(out_dir) / kShardManifest;
    std::string text;
    try {
        text = m.dump(1) + "\n";
    } catch (const json::type_error&) {
        throw InputError(path.string(),
                         "a file name or message is not UTF-8 and cannot be stored for --merge");
    }
    write_text_atomically(path.string(), text);
}

int merge_batch_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
    for (const auto& d : shard_dirs)
        if (same_folder(d, out_dir))
            throw UsageError("--output " + out_dir + " is the --merge folder " + d +
                             ": choose a new folder");
    std::vector<ShardOutput> shards;
    for (const auto& d : shard_dirs) shards.push_back(read_shard(d));
    std::sort(shards.begin(), shards.end(),
              [](const auto& a, const auto& b) { return a.shard.k < b.shard.k; });
    const int n = shards.front().shard.n;
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const auto& s = shards[i];
        const std::string where = (fs::path(s.dir) / kShardManifest).string();
        if (s.shard.n != n)
            throw InputError(where, "shard " + std::to_string(s.shard.k) + "/" +
                                        std::to_string(s.shard.n) +
                                        " does not belong with shards of " + std::to_string(n));
        if (i > 0 && s.shard.k == shards[i - 1].shard.k)
            throw InputError(
                where, "shard " + std::to_string(s.shard.k) + " is also " + shards[i - 1].dir);
        if (s.header != shards.front().header || s.settings != shards.front().settings)
            throw InputError(where,
                             "analysed with other settings or options than " + shards.front().dir);
    }
    if (int(shards.size()) != n) {
        std::string missing;
        for (int k = 1, i = 0; k <= n; ++k) {
            if (i < int(shards.size()) && shards[i].shard.k == k)
                ++i;
            else
                missing += (missing.empty() ? "" : ", ") + std::to_string(k);
        }
        throw UsageError("--merge: " + std::to_string(shards.size()) + " of " + std::to_string(n) +
                         " shards given; missing shard " + missing);
    }
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw InputError(out_dir, "cannot create the output folder: " + ec.message());

    ResultsNames names;
    std::string summary = shards.front().header;
    std::size_t inputs = 0, errors = 0, failed_spec = 0;
    const bool with_spec = summary.find(",pass,failed_terms\n") != std::string::npos;
    for (const auto& s : shards) {
        for (const auto& in : s.inputs) {
            ++inputs;
            errors += in.error;
            failed_spec += in.failed_spec;
            for (const auto& r : in.rows) {
                std::string file;
                if (!r.results_file.empty()) {
                    file = names.take(in.name, r.axis);
                    const fs::path from = fs::path(s.dir) / r.results_file;
                    write_path_atomically(
                        (fs::path(out_dir) / file).string(), [&](const std::string& tmp) {
                            std::error_code cec;
                            fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, cec);
                            if (cec)
                                throw InputError(from.string(),
                                                 "cannot copy the results file: " + cec.message());
                        });
                }
                summary += r.head + csv_escape(file) + r.tail;
            }
        }
    }
    const std::string summary_path = (fs::path(out_dir) / "summary.csv").string();
    write_text_atomically(summary_path, summary);
    std::cerr << inputs - errors << " of " << inputs << " recordings analysed in " << n
              << " shards; summary: " << summary_path << "\n";
    return batch_exit_status(inputs, errors, failed_spec, with_spec);
}

}   // namespace gp::cli
