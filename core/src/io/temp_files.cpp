#include "gyroprint/io/temp_files.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace gp {
namespace {

// A fixed table: a signal handler may neither allocate nor take locks.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kClaimed = 1, kLive = 2 };
std::atomic<int> g_state[kSlots];
char g_path[kSlots][kPathMax];
std::atomic<unsigned long> g_sequence{0};

bool all_digits(const std::string& s, std::size_t b, std::size_t e) {
    if (b >= e) return false;
    for (std::size_t i = b; i < e; ++i)
        if (s[i] < '0' || s[i] > '9') return false;
    return true;
}

}   // namespace

std::string temporary_path_for(const std::string& target) {
    const std::filesystem::path t(target);
    const std::string name = ".gyroprint-" + std::to_string(::getpid()) + "-" +
                             std::to_string(g_sequence.fetch_add(1) + 1) + ".tmp";
    return (t.has_parent_path() ? t.parent_path() / name : std::filesystem::path(name)).string();
}

bool parse_temporary_name(const std::string& name, long& pid) {
    static constexpr std::string_view prefix = ".gyroprint-", suffix = ".tmp";
    std::size_t b = 0, e = 0, dash = 0;
    if (name.size() > prefix.size() + suffix.size() &&
        name.compare(0, prefix.size(), prefix) == 0 &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        b = prefix.size();
        e = name.size() - suffix.size();
    } else {
        // NAME.tmp-PID-N, only for names of our outputs, so that a user's "notes.tmp-2024-05"
        // is never taken for one.
        const std::size_t t = name.rfind(".tmp-");
        if (t == std::string::npos) return false;
        const std::string stem = name.substr(0, t);
        const auto ends = [&](std::string_view ext) {
            return stem.size() > ext.size() &&
                   stem.compare(stem.size() - ext.size(), ext.size(), ext) == 0;
        };
        if (!ends(".csv") && !ends(".json") && !ends(".h5") && !ends(".hdf5") && !ends(".yaml"))
            return false;
        b = t + 5;
        e = name.size();
    }
    dash = name.find('-', b);
    if (dash == std::string::npos || dash >= e || !all_digits(name, b, dash) ||
        !all_digits(name, dash + 1, e) || dash - b > 9)
        return false;
    pid = std::stol(name.substr(b, dash - b));
    return pid > 0;
}

TemporaryFile::TemporaryFile(const std::string& path) noexcept {
    if (path.size() >= kPathMax) return;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (g_state[i].compare_exchange_strong(expected, kClaimed)) {
            std::memcpy(g_path[i], path.c_str(), path.size() + 1);
            g_state[i].store(kLive, std::memory_order_release);
            slot_ = i;
            return;
        }
    }
}

TemporaryFile::~TemporaryFile() {
    if (slot_ < 0) return;
    g_state[slot_].store(kClaimed, std::memory_order_release);
    g_state[slot_].store(kFree, std::memory_order_release);
}

void remove_temporary_files() noexcept {
    for (int i = 0; i < kSlots; ++i)
        if (g_state[i].load(std::memory_order_acquire) == kLive) ::unlink(g_path[i]);
}

namespace {
std::atomic<int> g_critical{0};
std::atomic<int> g_deferred{0};
}   // namespace

CriticalSection::CriticalSection() noexcept { g_critical.fetch_add(1); }

CriticalSection::~CriticalSection() {
    if (g_critical.fetch_sub(1) != 1) return;
    if (const int sig = g_deferred.exchange(0)) ::raise(sig);
}

bool defer_signal(int sig) noexcept {
    if (g_critical.load() == 0) return false;
    int expected = 0;
    g_deferred.compare_exchange_strong(expected, sig);
    // The section may have ended meanwhile, after looking for a deferred signal.
    if (g_critical.load() == 0 && g_deferred.exchange(0) != 0) return false;
    return true;
}

void sweep_stale_temporary_files(const std::string& folder) {
    static std::mutex mutex;
    static std::set<std::string> swept;
    const std::string dir = folder.empty() ? "." : folder;
    {
        std::lock_guard lock(mutex);
        if (!swept.insert(dir).second) return;
    }
    DIR* d = ::opendir(dir.c_str());
    if (!d) return;
    const long self = ::getpid();
    while (const dirent* e = ::readdir(d)) {
        long pid = 0;
        const std::string name = e->d_name;
        if (!parse_temporary_name(name, pid) || pid == self) continue;
        // A process that exists (or that we may not signal) may still be writing it.
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
        struct stat st {};
        if (::fstatat(::dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 ||
            !S_ISREG(st.st_mode) || st.st_uid != ::geteuid())
            continue;
        ::unlinkat(::dirfd(d), e->d_name, 0);
    }
    ::closedir(d);
}

}   // namespace gp
