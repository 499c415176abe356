#include "gyroprint/emd/extrema.hpp"

#include "emd/emd_detail.hpp"

namespace gp {
namespace detail {

namespace {

ExtremaCounts scan_general(std::span<const double> x, double* max_pos, double* max_val,
                           double* min_pos, double* min_val) {
    ExtremaCounts c;
    const std::size_t n = x.size();
    int dir = 0;                 // sign of the last nonzero difference
    std::size_t run_start = 0;   // first sample of the current run of equal values
    for (std::size_t i = 1; i < n; ++i) {
        const double d = x[i] - x[i - 1];
        if (d == 0.0) continue;
        if (dir > 0 && d < 0) {
            if (max_pos) {
                max_pos[kLeftSlots + c.maxima] = 0.5 * double(run_start + i - 1);
                max_val[kLeftSlots + c.maxima] = x[i - 1];
            }
            ++c.maxima;
        } else if (dir < 0 && d > 0) {
            if (min_pos) {
                min_pos[kLeftSlots + c.minima] = 0.5 * double(run_start + i - 1);
                min_val[kLeftSlots + c.minima] = x[i - 1];
            }
            ++c.minima;
        }
        dir = d > 0 ? 1 : -1;
        run_start = i;
    }
    bool have = false, sign = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (x[i] == 0.0) continue;
        const bool s = x[i] > 0;
        if (have && s != sign) ++c.zero_crossings;
        sign = s;
        have = true;
    }
    return c;
}

}   // namespace

ExtremaCounts scan_extrema(std::span<const double> x, double* max_pos, double* max_val,
                           double* min_pos, double* min_val) {
    if (x.size() < 3 || !max_pos) return scan_general(x, max_pos, max_val, min_pos, min_val);
    bool bad = false;
    const ExtremaCounts c = scan_extrema_fast(x, max_pos, max_val, min_pos, min_val, &bad);
    if (bad) return scan_general(x, max_pos, max_val, min_pos, min_val);
    return c;
}

}   // namespace detail

void find_extrema(std::span<const double> x, std::vector<double>& max_pos,
                  std::vector<double>& max_val, std::vector<double>& min_pos,
                  std::vector<double>& min_val) {
    const std::size_t cap = detail::kLeftSlots + x.size() / 2 + detail::kSimdSlack;
    std::vector<double> mp(cap), mv(cap), np(cap), nv(cap);
    const auto c = detail::scan_extrema(x, mp.data(), mv.data(), np.data(), nv.data());
    const auto off = static_cast<std::ptrdiff_t>(detail::kLeftSlots);
    max_pos.assign(mp.begin() + off, mp.begin() + off + std::ptrdiff_t(c.maxima));
    max_val.assign(mv.begin() + off, mv.begin() + off + std::ptrdiff_t(c.maxima));
    min_pos.assign(np.begin() + off, np.begin() + off + std::ptrdiff_t(c.minima));
    min_val.assign(nv.begin() + off, nv.begin() + off + std::ptrdiff_t(c.minima));
}

std::size_t count_extrema(std::span<const double> x) {
    return detail::scan_extrema(x, nullptr, nullptr, nullptr, nullptr).extrema();
}

std::size_t count_zero_crossings(std::span<const double> x) {
    return detail::scan_extrema(x, nullptr, nullptr, nullptr, nullptr).zero_crossings;
}

}   // namespace gp
