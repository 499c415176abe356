#pragma once
// gyroprint-cli batch fan-out: --shard K/N analyses one deterministic slice of the sorted
// recordings, --merge joins the shards' folders into what one unsharded run writes.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gp::cli {

// K of N, 1-based (K in 1..N), as "K/N" on the command line.
struct Shard {
    int k = 1, n = 1;
};
Shard parse_shard(const std::string& text);   // UsageError naming the value and the form

// Indices [first, last) of the sorted inputs shard `s` analyses: contiguous slices whose sizes
// differ by at most one, so that the shards in K order are the sorted list.
std::pair<std::size_t, std::size_t> shard_slice(std::size_t inputs, const Shard& s);

// One summary.csv row as head + csv_escape(results_file) + tail: the merge renames the
// results file as the unsharded run would, and keeps the rest.
struct BatchRow {
    std::string axis, head, results_file, tail;
};
struct BatchInput {
    std::string name;   // the file name in DIR (the results files are named from it)
    bool error = false;
    bool failed_spec = false;
    std::vector<BatchRow> rows;
};

// OUT/shard.json: what the merge needs beyond summary.csv.
inline constexpr const char* kShardManifest = "shard.json";
void write_shard_manifest(const std::string& out_dir, const Shard& s, const std::string& header,
                          const std::string& settings, const std::vector<BatchInput>& inputs);

// Merges the shard folders into out_dir (summary.csv and the results files, renamed in the
// order of the whole sorted list); returns the exit status an unsharded run would have.
int merge_batch_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}   // namespace gp::cli
