#include "gyroprint/emd/emd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include "common/huge_pages.hpp"
#include "emd/emd_detail.hpp"

namespace gp {

int default_max_imfs(std::size_t n) {
    if (n < 2) return 0;
    int k = 0;
    while ((std::size_t(1) << (k + 1)) <= n && k < 62) ++k;
    return k;
}

namespace detail {

void validate(const EmdSettings& s) {
    if (!(s.max_sifts >= 1)) throw SettingsError("EMD: max_sifts must be at least 1");
    if (s.max_imfs < 0) throw SettingsError("EMD: max_imfs must be >= 0 (0 = floor(log2 N))");
    switch (s.rule) {
    case StopRule::Sd:
    case StopRule::SdWithImfCondition:
        if (!(s.sd_threshold > 0) || !std::isfinite(s.sd_threshold))
            throw SettingsError("EMD: SD threshold must be a positive number");
        break;
    case StopRule::SNumber:
        if (s.s_number < 1) throw SettingsError("EMD: S-number must be at least 1");
        break;
    case StopRule::FixedSifts:
        if (s.fixed_sifts < 1) throw SettingsError("EMD: fixed sift count must be at least 1");
        break;
    case StopRule::Rilling:
        if (!(s.rilling_theta1 > 0) || !(s.rilling_theta2 >= s.rilling_theta1) ||
            !(s.rilling_alpha > 0 && s.rilling_alpha < 1))
            throw SettingsError("EMD: Rilling needs 0 < theta1 <= theta2 and 0 < alpha < 1");
        break;
    }
}

int imf_cap(const EmdSettings& s, std::size_t n) {
    return s.max_imfs > 0 ? s.max_imfs : default_max_imfs(n);
}

void WorkBuffer::grow(std::size_t n) {
    if (n <= n_) return;
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const std::size_t bytes = n * sizeof(double);
    double* p = nullptr;
    if (bytes >= 2 * kHuge) {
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
    h0.grow(n);
    h1.grow(n);
    const std::size_t e = (simd_level() == 0 ? n : kSiftBlock) + kSimdSlack;
    env.grow(e);
    env_lo.grow(e);
    const std::size_t k = kLeftSlots + n / 2 + kSimdSlack;
    for (WorkBuffer* b : {&max_pos, &max_val, &min_pos, &min_val}) b->grow(k);
}

bool enough_extrema(const ExtremaCounts& c) {
    return c.maxima >= 1 && c.minima >= 1 && c.extrema() >= 3;
}

bool has_enough_extrema(std::span<const double> x) {
    return enough_extrema(scan_extrema(x, nullptr, nullptr, nullptr, nullptr));
}

namespace {

// Adds the boundary knots around the interior extrema stored at [kLeftSlots, kLeftSlots+cnt).
// Left end: the first two extrema (one if there is only one) are mirrored about t = 0 (positions -p2, -p1, same values);
// the end sample itself becomes a knot when it lies beyond the nearest extremum (above the first
// maximum for the upper envelope, below the first minimum for the lower one). Right end likewise
// about t = n-1. Returns the index of the first knot; *count receives the total knot count.
std::size_t add_boundary(double* P, double* V, std::size_t cnt, std::span<const double> x,
                         bool upper, std::size_t* count) {
    const std::size_t L = kLeftSlots, n = x.size();
    const double last_t = double(n - 1);
    auto beyond = [upper](double sample, double ext) { return upper ? sample > ext : sample < ext; };
    std::size_t first = L;
    if (beyond(x[0], V[L])) {
        --first;
        P[first] = 0.0;
        V[first] = x[0];
    }
    const std::size_t mirrored = cnt >= 2 ? 2 : 1;
    for (std::size_t j = 0; j < mirrored; ++j) {
        --first;
        P[first] = -P[L + j];
        V[first] = V[L + j];
    }
    std::size_t end = L + cnt;
    const std::size_t z = end - 1;
    if (beyond(x[n - 1], V[z])) {
        P[end] = last_t;
        V[end] = x[n - 1];
        ++end;
    }
    for (std::size_t j = 0; j < mirrored; ++j) {
        P[end] = 2.0 * last_t - P[z - j];
        V[end] = V[z - j];
        ++end;
    }
    *count = end - first;
    return first;
}

// Local refinement marks: weight 1 within +-2 extrema of every offending extremum (maximum <= 0
// or minimum >= 0), linear taper to 0 over the next 2 extrema on each side, 0 elsewhere.
// Maxima and minima alternate, so "2 extrema" = 1 extremum of the same kind. The weights are
// formed block by block by fill_local_weights.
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

} // namespace

void fill_local_weights(const LocalMarks& marks, std::size_t t0, std::size_t t1, double* w,
                        std::size_t cursor[2]) {
    std::fill(w, w + (t1 - t0), 0.0);
    const std::vector<LocalMark>* lists[2] = {&marks.max, &marks.min};
    for (int l = 0; l < 2; ++l) {
        const std::vector<LocalMark>& v = *lists[l];
        std::size_t& k0 = cursor[l];
        while (k0 < v.size() && v[k0].hi < t0) ++k0;  // hi never decreases along a list
        for (std::size_t k = k0; k < v.size() && v[k].lo < t1; ++k) {
            const LocalMark& m = v[k];
            const std::size_t a = m.lo > t0 ? m.lo : t0;
            const std::size_t e = m.hi < t1 - 1 ? m.hi : t1 - 1;
            for (std::size_t t = a; t <= e; ++t) {
                const double tt = double(t);
                double val = 1.0;
                if (tt < m.c0) val = (tt - m.r0) / (m.c0 - m.r0);
                else if (tt > m.c1) val = (m.r1 - tt) / (m.r1 - m.c1);
                if (val > w[t - t0]) w[t - t0] = val;
            }
        }
    }
}

namespace {

struct SiftStats {
    double num = 0, den = 0;   // sum of mean^2 and of h^2
    std::size_t over1 = 0;     // Rilling: samples with sigma > theta1
    bool over2 = false;        // Rilling: some sample with sigma > theta2
};

// One sift: out = h - (upper + lower)/2, with the SD sums (and Rilling counts) in the same pass.
template <bool Rilling>
SiftStats sift_pass(const double* h, double* out, double* env, std::size_t n, const double* ux,
                    const double* uy, const double* uM, std::size_t um, const double* lx,
                    const double* ly, const double* lM, std::size_t lm, double th1, double th2) {
    spline_for_each(ux, uy, uM, um, n, [env](std::size_t t, double v) { env[t] = v; });
    double num = 0, den = 0;
    std::size_t over1 = 0;
    unsigned over2 = 0;
    spline_for_each(lx, ly, lM, lm, n, [&](std::size_t t, double lo) {
        const double up = env[t];
        double mean = 0.5 * (up + lo);
        const double ht = h[t];
        out[t] = ht - mean;
        num += mean * mean;
        den += ht * ht;
        if constexpr (Rilling) {
            const double am = std::fabs(mean), amp = 0.5 * std::fabs(up - lo);
            over1 += am > th1 * amp;
            over2 |= am > th2 * amp;
        }
    });
    SiftStats s;
    s.num = num;
    s.den = den;
    s.over1 = over1;
    s.over2 = over2 != 0;
    return s;
}

} // namespace

bool extract_imf(std::span<const double> r, const EmdSettings& s, EmdWorkspace& ws,
                 std::span<double> imf, ImfInfo& info, const Progress* progress) {
    const std::size_t n = r.size();
    ws.prepare(n);
    if (s.rule == StopRule::Rilling) ws.env.grow(n + kSimdSlack);  // sift_pass: whole signal
    double* cur = ws.h0.data();
    double* nxt = ws.h1.data();
    std::copy(r.begin(), r.end(), cur);
    const bool fixed = s.rule == StopRule::FixedSifts;
    const int cap = fixed ? s.fixed_sifts : s.max_sifts;
    int k = 0, streak = 0;
    double sd = 0;
    ExtremaCounts prev{}, c{};
    bool capped = false, local = false;
    for (;;) {
        check_cancel(progress);
        c = scan_extrema({cur, n}, ws.max_pos.data(), ws.max_val.data(), ws.min_pos.data(),
                         ws.min_val.data());
        if (!enough_extrema(c)) {
            if (k == 0) return false;
            break;  // sifting removed too many extrema: accept h as it is
        }
        const std::size_t ext = c.extrema();
        const bool imf_cond = (ext > c.zero_crossings ? ext - c.zero_crossings
                                                      : c.zero_crossings - ext) <= 1;
        if (k > 0) {
            bool stop = false;
            switch (s.rule) {
            case StopRule::Sd: stop = sd < s.sd_threshold; break;
            case StopRule::SdWithImfCondition:
                stop = sd < s.sd_threshold && imf_cond;
                if (!stop && sd < s.sd_threshold && s.local_refinement) local = true;
                break;
            case StopRule::SNumber:
                if (imf_cond && ext == prev.extrema() && c.zero_crossings == prev.zero_crossings)
                    ++streak;
                else
                    streak = 0;
                stop = streak >= s.s_number;
                break;
            case StopRule::FixedSifts: stop = k >= s.fixed_sifts; break;
            case StopRule::Rilling: break;  // decided below from the envelopes of h
            }
            if (stop) break;
        }
        if (k >= cap) {
            capped = !fixed;
            break;
        }
        prev = c;
        std::size_t um = 0, lm = 0;
        const std::size_t uf = add_boundary(ws.max_pos.data(), ws.max_val.data(), c.maxima,
                                            {cur, n}, true, &um);
        const std::size_t lf = add_boundary(ws.min_pos.data(), ws.min_val.data(), c.minima,
                                            {cur, n}, false, &lm);
        const double* ux = ws.max_pos.data() + uf;
        const double* uy = ws.max_val.data() + uf;
        const double* lx = ws.min_pos.data() + lf;
        const double* ly = ws.min_val.data() + lf;
        spline_second_derivatives_pair(ux, uy, um, ws.upper, lx, ly, lm, ws.lower, s.spline);
        SiftStats st;
        if (s.rule == StopRule::Rilling) {
            st = sift_pass<true>(cur, nxt, ws.env.data(), n, ux, uy, ws.upper.m.data(), um, lx, ly,
                                 ws.lower.m.data(), lm, s.rilling_theta1, s.rilling_theta2);
            if (k > 0 && imf_cond && !st.over2 &&
                double(st.over1) < s.rilling_alpha * double(n))
                break;  // h already satisfies the criterion: keep it, discard this sift
        } else {
            const LocalMarks* marks = nullptr;
            if (local) {
                const std::size_t L = kLeftSlots;
                collect_local_marks(ws.max_pos.data() + L, ws.max_val.data() + L, c.maxima,
                                    ws.min_pos.data() + L, ws.min_val.data() + L, c.minima, n,
                                    ws.marks);
                marks = &ws.marks;
            }
            const bool sums = s.rule == StopRule::Sd || s.rule == StopRule::SdWithImfCondition;
            sift_mean(cur, nxt, n, {ux, uy, ws.upper.m.data(), um, &ws.upper},
                      {lx, ly, ws.lower.m.data(), lm, &ws.lower}, marks, sums, ws, &st.num, &st.den);
        }
        sd = st.den > 0 ? st.num / st.den : 0.0;
        std::swap(cur, nxt);
        ++k;
    }
    std::copy(cur, cur + n, imf.begin());
    info.sifts = k;
    info.hit_sift_cap = capped;
    info.extrema = static_cast<int>(c.extrema());
    info.zero_crossings = static_cast<int>(c.zero_crossings);
    return true;
}

} // namespace detail

Decomposition emd(std::span<const double> x, const EmdSettings& settings, const Progress* progress,
                  const ImfSink& sink, bool keep_imfs) {
    detail::validate(settings);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]))
            throw InputError("EMD", "sample " + std::to_string(i) + " is not a finite number");
    Decomposition d;
    d.settings_description = settings.describe();
    d.residue.assign(x.begin(), x.end());
    const std::size_t n = x.size();
    const int cap = detail::imf_cap(settings, n);
    detail::EmdWorkspace ws;
    ws.prepare(n);
    std::vector<double> imf(n);
    const double expected = std::max(1, std::min(cap, default_max_imfs(n) - 1));
    report(progress, "EMD", 0.0);
    for (int level = 1;; ++level) {
        check_cancel(progress);
        if (level > cap) {
            d.hit_imf_cap = detail::has_enough_extrema(d.residue);
            break;
        }
        ImfInfo info;
        if (!detail::extract_imf(d.residue, settings, ws, imf, info, progress)) break;
        double* res = d.residue.data();
        for (std::size_t t = 0; t < n; ++t) res[t] -= imf[t];
        d.info.push_back(info);
        if (sink) sink(level, imf);
        if (keep_imfs) d.imfs.push_back(imf);
        report(progress, "EMD", std::min(0.99, double(level) / expected));
    }
    report(progress, "EMD", 1.0);
    return d;
}

} // namespace gp
