// When gp::emd sifts on two threads (emd_detail.hpp): the signal length from which a team
// pays, and whether the machine has a hardware thread free for its helper.
#include <atomic>
#include <thread>

#include "emd/emd_detail.hpp"
#include "emd/team_load_probe.hpp"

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

namespace {
std::atomic<RunnableTasksProbe> g_runnable_tasks{nullptr};
}

RunnableTasksProbe set_runnable_tasks_probe(RunnableTasksProbe probe) {
    return g_runnable_tasks.exchange(probe);
}

bool cores_free_for_team() {
    if (!g_team_load_check.load(std::memory_order_relaxed)) return true;
    const RunnableTasksProbe probe = g_runnable_tasks.load(std::memory_order_relaxed);
    const std::optional<unsigned long> running = probe ? probe() : std::nullopt;
    if (!running) return true;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 || *running <= hw;
}

}   // namespace gp::detail
