#pragma once
// Names and cells of gyroprint-cli batch's summary.csv and results files, shared by a run and
// by the merge of sharded runs so that both name every file the same.
#include <cstddef>
#include <set>
#include <string>

namespace gp::cli {

std::string csv_escape(const std::string& s);

// Results file names, <file>.<axis>.gyroprint.h5 with '/' and ' ' made '_': two recordings or
// axes whose names become the same ("run 1.csv" and "run_1.csv", a repeated column name) get
// "-2", "-3", ... in the order they are taken. Compared without case, so that a folder on a
// case-insensitive file system (exFAT, SMB) keeps them apart too.
class ResultsNames {
public:
    std::string take(const std::string& file, const std::string& axis);

private:
    std::set<std::string> taken_;
};

}   // namespace gp::cli

namespace gp::cli {

// The exit status of a batch: 1 when no recording could be analysed, else 3 when one failed
// (could not be analysed, or out of the --spec limits), else 0.
int batch_exit_status(std::size_t inputs, std::size_t errors, std::size_t failed_spec,
                      bool with_spec);

}   // namespace gp::cli
