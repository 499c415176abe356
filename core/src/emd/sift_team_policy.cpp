// When gp::emd sifts on two threads (emd_detail.hpp): the signal length from which a team
// pays, and whether the machine has a hardware thread free for its helper.
#include <atomic>
#include <cstdio>
#include <thread>

#include "emd/emd_detail.hpp"

namespace gp::detail {

namespace {
std::atomic<std::size_t> g_team_min{kTeamMinSamples};
}

std::size_t team_min_samples() { return g_team_min.load(std::memory_order_relaxed); }

std::size_t force_team_min_samples(std::size_t n) { return g_team_min.exchange(n); }

namespace {
std::atomic<bool> g_team_load_check{true};
}

bool force_team_load_check(bool on) { return g_team_load_check.exchange(on); }

bool cores_free_for_team() {
    if (!g_team_load_check.load(std::memory_order_relaxed)) return true;
    // /proc/loadavg: "1.00 0.90 0.80 R/T pid"; R = runnable tasks now, the caller included.
    std::FILE* f = std::fopen("/proc/loadavg", "r");
    if (!f) return true;
    double a = 0, b = 0, c = 0;
    unsigned long running = 0, total = 0;
    const int got = std::fscanf(f, "%lf %lf %lf %lu/%lu", &a, &b, &c, &running, &total);
    std::fclose(f);
    if (got != 5) return true;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 || running <= hw;
}

} // namespace gp::detail
