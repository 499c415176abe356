#include "mapping_guard.hpp"

#include <atomic>
#include <csignal>
#include <cstdint>
#include <mutex>
#include <sys/mman.h>
#include <unistd.h>

namespace gp::textio {
namespace {

// A fixed table the handler can scan without locks; readers of several files at once (batch)
// each take a slot.
constexpr int kSlots = 64;
struct Slot {
    std::atomic<std::uintptr_t> base{0};
    std::atomic<std::size_t> size{0};
    std::atomic<bool> hit{false};
    std::atomic<bool> used{false};
};
Slot g_slots[kSlots];
struct sigaction g_previous {};

void on_sigbus(int sig, siginfo_t* info, void* context) {
    const auto addr = reinterpret_cast<std::uintptr_t>(info->si_addr);
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    for (auto& s : g_slots) {
        const std::uintptr_t base = s.base.load(std::memory_order_acquire);
        const std::size_t size = s.size.load(std::memory_order_acquire);
        if (base == 0 || addr < base || addr >= base + size) continue;
        // Zero pages from the faulting page to the end: the access is retried and succeeds,
        // and no further page of this mapping faults.
        const std::uintptr_t from = addr / page * page;
        const std::uintptr_t to = (base + size + page - 1) / page * page;
        if (::mmap(reinterpret_cast<void*>(from), to - from, PROT_READ,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) == MAP_FAILED)
            break;
        s.hit.store(true, std::memory_order_release);
        return;
    }
    // Not ours: behave as if this handler were not there.
    if (g_previous.sa_flags & SA_SIGINFO) {
        if (g_previous.sa_sigaction) g_previous.sa_sigaction(sig, info, context);
        return;
    }
    if (g_previous.sa_handler == SIG_IGN) return;
    if (g_previous.sa_handler != SIG_DFL) {
        g_previous.sa_handler(sig);
        return;
    }
    ::signal(SIGBUS, SIG_DFL);   // the faulting access is retried and ends the process as before
}

void install_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        struct sigaction sa {};
        sa.sa_sigaction = on_sigbus;
        sa.sa_flags = SA_SIGINFO | SA_NODEFER;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGBUS, &sa, &g_previous);
    });
}

}   // namespace

MappingGuard::MappingGuard(const void* base, std::size_t size) noexcept {
    install_once();
    for (int i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (g_slots[i].used.compare_exchange_strong(expected, true)) {
            g_slots[i].hit.store(false);
            g_slots[i].size.store(size, std::memory_order_release);
            g_slots[i].base.store(reinterpret_cast<std::uintptr_t>(base),
                                  std::memory_order_release);
            slot_ = i;
            return;
        }
    }
}

MappingGuard::~MappingGuard() {
    if (slot_ < 0) return;
    g_slots[slot_].base.store(0, std::memory_order_release);
    g_slots[slot_].size.store(0, std::memory_order_release);
    g_slots[slot_].used.store(false, std::memory_order_release);
}

bool MappingGuard::truncated() const noexcept {
    return slot_ >= 0 && g_slots[slot_].hit.load(std::memory_order_acquire);
}

}   // namespace gp::textio
