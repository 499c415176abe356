#pragma once
// Test hook for the two-thread sift (core/src/emd/emd_detail.hpp, not installed): sets the
// sample threshold of gp::emd's two-thread sifts and switches the load check off (a loaded
// machine must not turn the split off in a test); both restored when the scope ends.
#include <cstddef>

namespace gp::detail {
std::size_t force_team_min_samples(std::size_t n);
bool force_team_load_check(bool on);
std::size_t team_helper_parts();
}   // namespace gp::detail

namespace gp::test {

struct TeamThreshold {
    std::size_t old;
    bool old_check;
    explicit TeamThreshold(std::size_t n)
        : old(detail::force_team_min_samples(n)), old_check(detail::force_team_load_check(false)) {}
    ~TeamThreshold() {
        detail::force_team_min_samples(old);
        detail::force_team_load_check(old_check);
    }
    TeamThreshold(const TeamThreshold&) = delete;
    TeamThreshold& operator=(const TeamThreshold&) = delete;
};

}   // namespace gp::test
