// The scratch buffers of one EMD worker (WorkBuffer, EmdWorkspace; emd_detail.hpp).
#include <cstdlib>
#include <new>

#include "common/huge_pages.hpp"
#include "emd/emd_detail.hpp"

namespace gp::detail {

void WorkBuffer::grow(std::size_t n) {
    if (n <= n_) return;
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const std::size_t bytes = n * sizeof(double);
    double* p = nullptr;
    // From one huge page on (rounded up to whole ones): the knot and spline arrays of a 1e6
    // signal are just under 4 MiB each and were faulted in 4 KiB pages (20 % of IMF 1).
    if (bytes >= kHuge) {
        const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
        p = static_cast<double*>(std::aligned_alloc(kHuge, rounded));
        if (p) advise_huge_pages(p, rounded);
    }
    if (!p) p = static_cast<double*>(std::malloc(bytes));
    if (!p) throw std::bad_alloc();
    p_.reset(p);
    n_ = n;
}

void EmdWorkspace::prepare(std::size_t n) {
    h1.grow(n);
    const std::size_t e = (simd_level() == 0 ? n : kSiftBlock) + kSimdSlack;
    env.grow(e);
    env_lo.grow(e);
    // Interior extrema (at most n/2 + 1 of a kind) in up to kTeamParts regions (begin_scan).
    const std::size_t k = kLeftSlots + n / 2 + kTeamParts * (kSimdSlack + 4) + 8;
    for (KnotSet& s : knots)
        for (WorkBuffer* b : {&s.max_pos, &s.max_val, &s.min_pos, &s.min_val}) b->grow(k);
    // Knots of one envelope: the interior extrema of a kind plus up to 2 * kLeftSlots.
    for (EnvelopeScratch* sc : {&upper, &lower})
        for (WorkBuffer* b : {&sc->m, &sc->c, &sc->d}) b->grow(k + 2 * kLeftSlots);
}

}   // namespace gp::detail
