// SiftTeam: the second thread of a two-thread sift (see emd_detail.hpp). One helper task per
// IMF is spawned into the caller's oneTBB arena; it waits on the phase word and claims the
// parts the caller has not taken yet. Phase word = (phase number << 16) | (parts << 8) | parts
// claimed: claiming is a compare-and-swap on it, so a part is run exactly once, by whoever
// gets it first, and the count of parts always belongs to the phase it is read with.
#include <atomic>
#include <chrono>
#include <cstdint>

#include <tbb/task_group.h>

#include "emd/emd_detail.hpp"

namespace gp::detail {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

std::atomic<std::size_t> g_helper_parts{0};
thread_local bool t_on_helper = false;

// Pause-instruction spins before a waiting thread blocks (futex, std::atomic::wait): long
// enough to cover the few microseconds between two phases of a sift, short enough not to burn
// a loaded machine's CPU while the other thread is descheduled.
constexpr int kSpins = 4000;

}   // namespace

inline bool unclaimed(std::uint64_t s) { return (s & 0xff) < ((s >> 8) & 0xff); }

struct SiftTeam::Impl {
    alignas(64) std::atomic<std::uint64_t> phase{0};   // phase 0 has no parts
    alignas(64) std::atomic<int> done{0};
    std::atomic<bool> quit{false};
    void (*fn)(void*, int) = nullptr;
    void* ctx = nullptr;
    bool running = false;
    double waited = 0;   // seconds the caller slept or spun for the helper's parts since start()
    tbb::task_group tg;

    // Claims and runs one half of the current phase; false when both are taken.
    bool claim_and_run(bool helper_thread) {
        std::uint64_t s = phase.load(std::memory_order_acquire);
        while (unclaimed(s)) {
            if (phase.compare_exchange_weak(s, s + 1, std::memory_order_acq_rel,
                                            std::memory_order_acquire)) {
                fn(ctx, int(s & 0xff));
                done.fetch_add(1, std::memory_order_release);
                done.notify_one();
                if (helper_thread) g_helper_parts.fetch_add(1, std::memory_order_relaxed);
                return true;
            }
        }
        return false;
    }

    void helper() {
        t_on_helper = true;
        struct Reset {
            ~Reset() { t_on_helper = false; }
        } reset;
        int spins = 0;
        for (;;) {
            if (claim_and_run(true)) {
                spins = 0;
                continue;
            }
            if (quit.load(std::memory_order_acquire)) return;
            if (++spins < kSpins) {
                cpu_relax();
                continue;
            }
            // Nothing to claim: sleep until the phase word changes (new phase or stop()).
            const std::uint64_t s = phase.load(std::memory_order_acquire);
            if (!unclaimed(s) && !quit.load(std::memory_order_acquire)) phase.wait(s);
            spins = 0;
        }
    }
};

std::size_t team_helper_parts() { return g_helper_parts.load(std::memory_order_relaxed); }

SiftTeam::SiftTeam() : impl_(std::make_unique<Impl>()) {}

SiftTeam::~SiftTeam() { stop(); }

void SiftTeam::start() {
    if (impl_->running) return;
    impl_->quit.store(false, std::memory_order_release);
    impl_->running = true;
    impl_->waited = 0;
    Impl* im = impl_.get();
    im->tg.run([im] { im->helper(); });
}

void SiftTeam::stop() noexcept {
    if (!impl_ || !impl_->running) return;
    impl_->quit.store(true, std::memory_order_release);
    // Wake a sleeping helper: bump the phase word (still nothing to claim) and notify.
    impl_->phase.fetch_add(std::uint64_t(1) << 16, std::memory_order_acq_rel);
    impl_->phase.notify_one();
    try {
        impl_->tg.wait();   // a helper that never started runs here, sees quit and returns
    } catch (...) {}
    impl_->running = false;
}

bool SiftTeam::on_helper() { return t_on_helper; }

double SiftTeam::waited_seconds() const { return impl_->waited; }

void SiftTeam::run_impl(void (*fn)(void*, int), void* ctx, int parts) {
    Impl& im = *impl_;
    if (!im.running) {
        for (int q = 0; q < parts; ++q) fn(ctx, q);
        return;
    }
    // The previous phase is complete (all its parts done), so nobody reads fn / ctx now.
    im.fn = fn;
    im.ctx = ctx;
    im.done.store(0, std::memory_order_relaxed);
    const std::uint64_t next = (((im.phase.load(std::memory_order_relaxed) >> 16) + 1) << 16) |
                               (std::uint64_t(parts) << 8);
    im.phase.store(next, std::memory_order_release);
    im.phase.notify_one();
    while (im.claim_and_run(false)) {}
    // Only parts the helper has already claimed (and is running) can be outstanding.
    if (im.done.load(std::memory_order_acquire) >= parts) return;
    const auto t0 = std::chrono::steady_clock::now();
    for (int spins = 0;; ++spins) {
        const int d = im.done.load(std::memory_order_acquire);
        if (d >= parts) break;
        if (spins < kSpins)
            cpu_relax();
        else
            im.done.wait(d, std::memory_order_acquire);
    }
    im.waited += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}   // namespace gp::detail
