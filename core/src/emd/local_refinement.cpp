// Local refinement of a sift (FixedThenImf, SdWithImfCondition): the weights that confine the
// envelope mean to the neighbourhood of offending extrema (emd_detail.hpp).
#include <algorithm>
#include <cmath>

#include "emd/emd_detail.hpp"

namespace gp::detail {

void collect_local_marks(const double* mp, const double* mv, std::size_t nmax, const double* np,
                         const double* nv, std::size_t nmin, std::size_t n, LocalMarks& marks) {
    const double last = double(n - 1);
    auto collect = [last](const double* pos, const double* val, std::size_t cnt, bool maxima,
                          std::vector<LocalMark>& out) {
        out.clear();
        for (std::size_t i = 0; i < cnt; ++i) {
            if (maxima ? !(val[i] <= 0.0) : !(val[i] >= 0.0)) continue;
            LocalMark k;
            k.c0 = i >= 1 ? pos[i - 1] : 0.0;
            k.c1 = i + 1 < cnt ? pos[i + 1] : last;
            k.r0 = i >= 2 ? pos[i - 2] : 0.0;
            k.r1 = i + 2 < cnt ? pos[i + 2] : last;
            k.lo = static_cast<std::size_t>(std::max(0.0, std::ceil(k.r0)));
            k.hi = static_cast<std::size_t>(std::min(last, std::floor(k.r1)));
            out.push_back(k);
        }
    };
    collect(mp, mv, nmax, true, marks.max);
    collect(np, nv, nmin, false, marks.min);
}

void fill_local_weights(const LocalMarks& marks, std::size_t t0, std::size_t t1, double* w,
                        std::size_t cursor[2]) {
    std::fill(w, w + (t1 - t0), 0.0);
    const std::vector<LocalMark>* lists[2] = {&marks.max, &marks.min};
    for (int l = 0; l < 2; ++l) {
        const std::vector<LocalMark>& v = *lists[l];
        std::size_t& k0 = cursor[l];
        while (k0 < v.size() && v[k0].hi < t0) ++k0;   // hi never decreases along a list
        for (std::size_t k = k0; k < v.size() && v[k].lo < t1; ++k) {
            const LocalMark& m = v[k];
            const std::size_t a = m.lo > t0 ? m.lo : t0;
            const std::size_t e = m.hi < t1 - 1 ? m.hi : t1 - 1;
            for (std::size_t t = a; t <= e; ++t) {
                const double tt = double(t);
                double val = 1.0;
                if (tt < m.c0)
                    val = (tt - m.r0) / (m.c0 - m.r0);
                else if (tt > m.c1)
                    val = (m.r1 - tt) / (m.r1 - m.c1);
                if (val > w[t - t0]) w[t - t0] = val;
            }
        }
    }
}

}   // namespace gp::detail
