#pragma once
// Temporary files of the atomic writers: their names, a table of the ones being written (so
// that a signal handler can remove them), and the removal of ones a killed process left.
#include <string>

namespace gp {

// ".gyroprint-PID-SEQ.tmp" in the folder of `target`: short, so that a target name of up to
// NAME_MAX bytes still has a temporary name, and hidden, so that a folder listing stays clean.
std::string temporary_path_for(const std::string& target);

// True for a file name of our temporary pattern; `pid` receives the writer's process id.
// Both ".gyroprint-PID-SEQ.tmp" and "NAME.tmp-PID-N" (written by other Gyroprint versions;
// NAME ending in .csv, .json, .h5, .hdf5 or .yaml) are ours.
bool parse_temporary_name(const std::string& name, long& pid);

// Registers `path` as in flight for as long as the object lives: remove_temporary_files()
// unlinks it. A full table (more than 64 files written at once) only loses that protection.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& path) noexcept;
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

private:
    int slot_ = -1;
};

// Unlinks every registered temporary file. Async-signal-safe: for SIGINT/SIGTERM handlers.
void remove_temporary_files() noexcept;

// A few renames that must not be cut in the middle (file_set.hpp). A signal handler that
// calls defer_signal() while one is running on any thread gets true: the signal is recorded,
// the handler returns, and the signal is raised again when the last section ends.
class CriticalSection {
public:
    CriticalSection() noexcept;
    ~CriticalSection();
    CriticalSection(const CriticalSection&) = delete;
    CriticalSection& operator=(const CriticalSection&) = delete;
};
// Async-signal-safe.
bool defer_signal(int sig) noexcept;

// Removes temporary files of our pattern in `folder` whose process no longer exists and that
// belong to this user. Each folder is swept once per process; errors are ignored.
void sweep_stale_temporary_files(const std::string& folder);

}   // namespace gp
