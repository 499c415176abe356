#pragma once
// Progress reporting and cooperative cancellation shared by every long computation.
#include <atomic>
#include <functional>
#include <string_view>

#include "gyroprint/common/error.hpp"

namespace gp {

// A flag set from any thread (GUI cancel button, Ctrl-C) and polled by workers.
class CancelToken {
public:
    void cancel() noexcept { flag_.store(true, std::memory_order_relaxed); }
    void reset() noexcept { flag_.store(false, std::memory_order_relaxed); }
    bool cancelled() const noexcept { return flag_.load(std::memory_order_relaxed); }

private:
    std::atomic<bool> flag_{false};
};

// Passed by pointer (nullptr = no reporting, no cancellation). `report` may be called
// from worker threads; fraction is in [0, 1] for the named stage.
struct Progress {
    std::function<void(std::string_view stage, double fraction)> report;
    const CancelToken* cancel = nullptr;

    void update(std::string_view stage, double fraction) const {
        if (report) report(stage, fraction);
    }
    // Throws gp::Cancelled when cancellation was requested.
    void check() const {
        if (cancel && cancel->cancelled()) throw Cancelled();
    }
};

inline void report(const Progress* p, std::string_view stage, double fraction) {
    if (p) p->update(stage, fraction);
}
inline void check_cancel(const Progress* p) {
    if (p) p->check();
}

}   // namespace gp
