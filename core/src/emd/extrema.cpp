#include "gyroprint/emd/extrema.hpp"

#include "emd/emd_detail.hpp"

namespace gp {
namespace detail {

namespace {

ExtremaCounts scan_general(std::span<const double> x, double* max_pos, double* max_val,
                           double* min_pos, double* min_val) {
    ExtremaCounts c;
    const std::size_t n = x.size();
    int dir = 0;              // sign of the last nonzero difference
    std::size_t run_start = 0;// first sample of the current run of equal values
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

} // namespace

ExtremaCounts scan_extrema(std::span<const double> x, double* max_pos, double* max_val,
                           double* min_pos, double* min_val) {
    const std::size_t n = x.size();
    if (n < 3 || !max_pos) return scan_general(x, max_pos, max_val, min_pos, min_val);
    const double* p = x.data();
    std::size_t nmax = 0, nmin = 0, zc = 0;
    unsigned bad = (p[0] == p[1]) | (p[0] == 0.0) | (p[n - 1] == 0.0);
    double* mp = max_pos + kLeftSlots;
    double* mv = max_val + kLeftSlots;
    double* np = min_pos + kLeftSlots;
    double* nv = min_val + kLeftSlots;
    double prev = p[0], cur = p[1];
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double next = p[i + 1];
        const unsigned up = cur > prev, down = cur < prev;
        const unsigned up2 = next > cur, down2 = next < cur;
        bad |= (next == cur) | (cur == 0.0);
        zc += (prev < 0.0) != (cur < 0.0);
        mp[nmax] = double(i);
        mv[nmax] = cur;
        nmax += up & down2;
        np[nmin] = double(i);
        nv[nmin] = cur;
        nmin += down & up2;
        prev = cur;
        cur = next;
    }
    zc += (prev < 0.0) != (cur < 0.0);
    if (bad) return scan_general(x, max_pos, max_val, min_pos, min_val);
    return {nmax, nmin, zc};
}

} // namespace detail

void find_extrema(std::span<const double> x, std::vector<double>& max_pos,
                  std::vector<double>& max_val, std::vector<double>& min_pos,
                  std::vector<double>& min_val) {
    const std::size_t cap = detail::kLeftSlots + x.size() / 2 + 4;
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

} // namespace gp
