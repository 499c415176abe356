// Sifting one IMF out of a signal (detail::extract_imf): the extrema scan (whole or in parts),
// the envelopes with their boundary knots, the sifts and the stop rules.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "emd/emd_detail.hpp"

namespace gp::detail {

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
    auto beyond = [upper](double sample, double ext) {
        return upper ? sample > ext : sample < ext;
    };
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

}   // namespace

namespace {

// The extrema scan of one signal into a KnotSet, whole or in parts: part q covers the samples
// [b[q], b[q+1]) and scans its interior samples [b[q] + 1, b[q+1] - 1) into its own region of
// the set (off[q]; part 0 at kLeftSlots). The two samples at each seam (b[q] - 1, b[q]: they
// need both neighbouring parts) are appended to part q - 1 by finish_scan, and merge_kind moves
// the regions together before the spline of that kind is solved. Per-sample results: the same
// lists as one scan of [1, n - 1).
struct SetScan {
    ExtremaCounts c;
    int parts = 1;
    bool split = false;     // regions 1.. not yet moved behind region 0
    bool general = false;   // the plateau-aware scan was used (its zc is always counted)
    bool no_zc = false;     // c.zero_crossings not counted (sign_changes fills it in on demand)
    std::size_t b[kTeamParts + 1] = {};
    std::size_t off[kTeamParts] = {};
    ScanPart p[kTeamParts];
};

// parts >= 1, and every part at least 2 samples long (n >= 2 * parts).
void begin_scan(KnotSet& k, std::size_t n, int parts, bool no_zc, SetScan& s) {
    s = SetScan{};
    s.parts = parts;
    s.no_zc = no_zc;
    std::size_t o = kLeftSlots;
    for (int q = 0; q <= parts; ++q) s.b[q] = n * std::size_t(q) / std::size_t(parts);
    for (int q = 0; q < parts; ++q) {
        s.off[q] = o;
        s.p[q].mp = k.max_pos.data() + o;
        s.p[q].mv = k.max_val.data() + o;
        s.p[q].np = k.min_pos.data() + o;
        s.p[q].nv = k.min_val.data() + o;
        s.p[q].no_zc = no_zc;
        // At most one extremum of a kind per two samples, the seam's two, the vector slack.
        o += (s.b[q + 1] - s.b[q] + 1) / 2 + 2 + kSimdSlack;
    }
}

std::size_t scan_begin(const SetScan& s, int q) { return s.b[q] + 1; }
std::size_t scan_end(const SetScan& s, int q) { return s.b[q + 1] - 1; }

void finish_scan(const double* x, std::size_t n, KnotSet& k, SetScan& s) {
    bool bad = (x[0] == x[1]) | (x[0] == 0.0) | (x[n - 1] == 0.0);
    for (int q = 1; q < s.parts; ++q) scan_range(x, s.b[q] - 1, s.b[q] + 1, s.p[q - 1]);
    std::size_t nmax = 0, nmin = 0, zc = 0;
    for (int q = 0; q < s.parts; ++q) {
        bad = bad || s.p[q].bad;
        nmax += s.p[q].nmax;
        nmin += s.p[q].nmin;
        zc += s.p[q].zc;
    }
    zc += (x[n - 2] < 0.0) != (x[n - 1] < 0.0);
    s.c = {nmax, nmin, zc};
    s.split = s.parts > 1;
    if (bad) {   // plateaus or exact zeros: the general scan, one part
        s.split = false;
        s.general = true;
        s.c = scan_extrema({x, n}, k.max_pos.data(), k.max_val.data(), k.min_pos.data(),
                           k.min_val.data());
    }
}

// The zero crossings the branch-free scan counts: sign changes of (x[i-1] < 0, x[i] < 0).
// Over the pairs (i - 1, i), i in [max(a, 1), b).
std::size_t sign_changes(const double* x, std::size_t a, std::size_t b) {
    std::size_t zc = 0;
    for (std::size_t i = a > 1 ? a : 1; i < b; ++i) zc += (x[i - 1] < 0.0) != (x[i] < 0.0);
    return zc;
}

// The regions' maxima (upper) or minima (lower) moved together: one list from kLeftSlots.
void merge_kind(KnotSet& k, const SetScan& s, bool upper) {
    if (!s.split) return;
    double* pos = upper ? k.max_pos.data() : k.min_pos.data();
    double* val = upper ? k.max_val.data() : k.min_val.data();
    std::size_t dest = kLeftSlots + (upper ? s.p[0].nmax : s.p[0].nmin);
    for (int q = 1; q < s.parts; ++q) {
        const std::size_t cnt = upper ? s.p[q].nmax : s.p[q].nmin;
        std::memmove(pos + dest, pos + s.off[q], cnt * sizeof(double));
        std::memmove(val + dest, val + s.off[q], cnt * sizeof(double));
        dest += cnt;
    }
}

// Whether some maximum is <= 0 or some minimum >= 0 (the scan's regions, merged or not).
bool has_offending_extrema(const KnotSet& k, const SetScan& s) {
    auto any = [](const double* v, std::size_t cnt, bool maxima) {
        for (std::size_t i = 0; i < cnt; ++i)
            if (maxima ? !(v[i] > 0.0) : !(v[i] < 0.0)) return true;
        return false;
    };
    if (!s.split)
        return any(k.max_val.data() + kLeftSlots, s.c.maxima, true) ||
               any(k.min_val.data() + kLeftSlots, s.c.minima, false);
    for (int q = 0; q < s.parts; ++q)
        if (any(k.max_val.data() + s.off[q], s.p[q].nmax, true) ||
            any(k.min_val.data() + s.off[q], s.p[q].nmin, false))
            return true;
    return false;
}

// Stops the helper of a team when extract_imf leaves (also by an exception).
struct TeamSession {
    SiftTeam* team;
    explicit TeamSession(SiftTeam* t) : team(t) {
        if (team) team->start();
    }
    ~TeamSession() {
        if (team) team->stop();
    }
    TeamSession(const TeamSession&) = delete;
    TeamSession& operator=(const TeamSession&) = delete;
};

}   // namespace

bool extract_imf(std::span<const double> r, const EmdSettings& s, EmdWorkspace& ws,
                 std::span<double> imf, ImfInfo& info, const Progress* progress, SiftTeam* team,
                 double* subtract_from) {
    const std::size_t n = r.size();
    ws.prepare(n);
    const bool vec = simd_level() > 0;
    const bool rilling = s.rule == StopRule::Rilling;
    if (rilling) ws.env.grow(n + kSimdSlack);   // sift_pass: whole signal
    if (!vec || n < 4) team = nullptr;
    const int parts = team ? int(std::min<std::size_t>(kTeamParts, n / 2)) : 1;
    if (team) {
        ws.env2.grow(kSiftBlock + kSimdSlack);
        ws.env_lo2.grow(kSiftBlock + kSimdSlack);
    }
    TeamSession session(team);
    const bool fixed = s.rule == StopRule::FixedSifts;
    const bool fixed_imf = s.rule == StopRule::FixedThenImf;
    const bool sums = s.rule == StopRule::Sd || s.rule == StopRule::SdWithImfCondition;
    // Fixed and plain SD never look at the IMF condition: the scans skip the zero crossings,
    // counted once for the final h (ImfInfo). FixedThenImf looks at it from the result of sift
    // fixed_sifts on.
    const bool no_zc = fixed || s.rule == StopRule::Sd;
    auto skip_zc = [&](int sifts_done) {
        return no_zc || (fixed_imf && sifts_done < s.fixed_sifts);
    };
    const int cap = fixed       ? s.fixed_sifts
                    : fixed_imf ? std::max(s.fixed_sifts, s.max_sifts)
                                : s.max_sifts;
    // Sift j (1-based) writes imf when j has the parity of the last fixed sift, else h1: with a
    // fixed count the IMF ends where it belongs (no copy; FixedThenImf: when no local sift or an
    // even number of them was needed).
    const int parity = fixed || fixed_imf ? s.fixed_sifts % 2 : 0;
    const double* cur = r.data();
    int k = 0, streak = 0;
    double sd = 0;
    ExtremaCounts prev{}, c{};
    bool capped = false, local = false;
    SetScan scans[2];
    int cs = 0;             // knots[cs] / scans[cs]: the extrema of cur
    bool scanned = false;   // scans[cs] already holds cur's extrema (fused scan)

    // Standalone scan of x into knots[cs] (in parts with a team).
    auto scan_standalone = [&](const double* x) {
        KnotSet& kn = ws.knots[cs];
        SetScan& sc = scans[cs];
        if (n < 3) {
            sc = SetScan{};
            sc.c = scan_extrema({x, n}, kn.max_pos.data(), kn.max_val.data(), kn.min_pos.data(),
                                kn.min_val.data());
            return;
        }
        begin_scan(kn, n, parts, skip_zc(k), sc);
        auto part = [&](int q) { scan_range(x, scan_begin(sc, q), scan_end(sc, q), sc.p[q]); };
        if (team)
            team->run(part, parts);
        else
            part(0);
        finish_scan(x, n, kn, sc);
    };

    for (;;) {
        check_cancel(progress);
        if (!scanned) scan_standalone(cur);
        scanned = false;
        c = scans[cs].c;
        if (!enough_extrema(c)) {
            if (k == 0) return false;
            break;   // sifting removed too many extrema: accept h as it is
        }
        const std::size_t ext = c.extrema();
        const bool imf_cond =
            (ext > c.zero_crossings ? ext - c.zero_crossings : c.zero_crossings - ext) <= 1;
        if (k > 0) {
            bool stop = false;
            switch (s.rule) {
                case StopRule::Sd:
                    stop = sd < s.sd_threshold;
                    break;
                case StopRule::SdWithImfCondition:
                    stop = sd < s.sd_threshold && imf_cond;
                    if (!stop && sd < s.sd_threshold && s.local_refinement) local = true;
                    break;
                case StopRule::SNumber:
                    if (imf_cond && ext == prev.extrema() &&
                        c.zero_crossings == prev.zero_crossings)
                        ++streak;
                    else
                        streak = 0;
                    stop = streak >= s.s_number;
                    break;
                case StopRule::FixedSifts:
                    stop = k >= s.fixed_sifts;
                    break;
                case StopRule::FixedThenImf:
                    if (k >= s.fixed_sifts) {
                        stop = imf_cond && !has_offending_extrema(ws.knots[cs], scans[cs]);
                        if (!stop && s.local_refinement) local = true;
                    }
                    break;
                case StopRule::Rilling:
                    break;   // decided below from the envelopes of h
            }
            if (stop) break;
        }
        if (k >= cap) {
            capped = !fixed;
            break;
        }
        prev = c;
        double* nxt = ((k + 1) % 2 == parity) ? imf.data() : ws.h1.data();
        KnotSet& kn = ws.knots[cs];
        const SetScan& sc = scans[cs];
        // Envelopes: merge the parts, boundary knots, spline solve, piece coefficients.
        EnvelopeKnots env[2];
        // FixedThenImf's local sifts: piecewise-linear envelopes (all second derivatives 0).
        // Between two maxima the linear upper envelope lies above both neighbouring minima, so
        // a positive minimum with weight 1 always ends below 0 (and a negative maximum above);
        // the spline can dip under such a minimum and stall the sifting there for good.
        const bool linear = local && fixed_imf;
        auto envelope = [&](int q, bool solve) {
            const bool upper = q == 0;
            merge_kind(kn, sc, upper);
            WorkBuffer& P = upper ? kn.max_pos : kn.min_pos;
            WorkBuffer& V = upper ? kn.max_val : kn.min_val;
            const SplineScratch w = (upper ? ws.upper : ws.lower).get();
            std::size_t m = 0;
            const std::size_t f =
                add_boundary(P.data(), V.data(), upper ? c.maxima : c.minima, {cur, n}, upper, &m);
            env[q].x = P.data() + f;
            env[q].y = V.data() + f;
            env[q].M = w.m;
            env[q].m = m;
            env[q].B = w.c;
            env[q].D = w.d;
            if (solve) {
                if (linear)
                    std::fill(w.m, w.m + m, 0.0);
                else
                    spline_second_derivatives(env[q].x, env[q].y, m, s.spline, w);
                if (vec) envelope_pieces(env[q]);
            }
        };
        if (team) {
            auto both = [&](int q) { envelope(q, true); };
            team->run(both, 2);
        } else {
            envelope(0, linear);
            envelope(1, linear);
            if (!linear)
                spline_second_derivatives_pair(env[0].x, env[0].y, env[0].m, ws.upper.get(),
                                               env[1].x, env[1].y, env[1].m, ws.lower.get(),
                                               s.spline);
            if (vec && !linear) {
                envelope_pieces(env[0]);
                envelope_pieces(env[1]);
            }
        }
        SiftStats st;
        if (rilling) {
            st = sift_pass<true>(cur, nxt, ws.env.data(), n, env[0].x, env[0].y, env[0].M, env[0].m,
                                 env[1].x, env[1].y, env[1].M, env[1].m, s.rilling_theta1,
                                 s.rilling_theta2);
            if (k > 0 && imf_cond && !st.over2 && double(st.over1) < s.rilling_alpha * double(n))
                break;   // h already satisfies the criterion: keep it, discard this sift
        } else {
            const LocalMarks* marks = nullptr;
            if (local) {
                const std::size_t L = kLeftSlots;
                collect_local_marks(kn.max_pos.data() + L, kn.max_val.data() + L, c.maxima,
                                    kn.min_pos.data() + L, kn.min_val.data() + L, c.minima, n,
                                    ws.marks);
                marks = &ws.marks;
            }
            if (!vec) {
                sift_mean_scalar(cur, nxt, n, env[0], env[1], marks, sums, ws, &st.num, &st.den);
            } else {
                const int ns = cs ^ 1;   // h' is scanned into the other knot set
                KnotSet& nk = ws.knots[ns];
                SetScan& nsc = scans[ns];
                if (marks) {
                    ws.weight.grow(kSiftBlock + kSimdSlack);
                    if (team) ws.weight2.grow(kSiftBlock + kSimdSlack);
                }
                const bool halves = team && !sums;   // the SD sums are one chain in sample order
                begin_scan(nk, n, halves ? parts : 1, skip_zc(k + 1), nsc);
                double num[kTeamParts] = {}, den[kTeamParts] = {};
                auto part = [&](int q) {
                    // Block buffers per thread, not per part: which thread runs q is not fixed.
                    const bool helper = team && team->on_helper();
                    sift_range(cur, nxt, n, nsc.b[q], nsc.b[q + 1], env[0], env[1], marks, sums,
                               helper ? ws.env2.data() : ws.env.data(),
                               helper ? ws.env_lo2.data() : ws.env_lo.data(),
                               marks ? (helper ? ws.weight2.data() : ws.weight.data()) : nullptr,
                               &num[q], &den[q], &nsc.p[q]);
                };
                if (halves)
                    team->run(part, parts);
                else
                    part(0);
                finish_scan(nxt, n, nk, nsc);
                st.num = num[0];
                st.den = den[0];
                cs = ns;
                scanned = true;
            }
        }
        sd = st.den > 0 ? st.num / st.den : 0.0;
        cur = nxt;
        ++k;
    }
    if (cur != imf.data()) std::copy(cur, cur + n, imf.begin());
    // The final count of sign changes (rules that skipped it) and residue -= imf, by parts.
    const bool count_zc = scans[cs].no_zc && !scans[cs].general && n >= 3;
    if (count_zc || subtract_from) {
        std::size_t zc[kTeamParts] = {};
        auto part = [&](int q) {
            const std::size_t a = n * std::size_t(q) / std::size_t(parts);
            const std::size_t b = n * std::size_t(q + 1) / std::size_t(parts);
            const double* f = imf.data();
            if (count_zc) zc[q] = sign_changes(f, a, b);
            if (subtract_from)
                for (std::size_t t = a; t < b; ++t) subtract_from[t] -= f[t];
        };
        if (team)
            team->run(part, parts);
        else
            part(0);
        if (count_zc) {
            c.zero_crossings = 0;
            for (int q = 0; q < parts; ++q) c.zero_crossings += zc[q];
        }
    }
    info.sifts = k;
    info.hit_sift_cap = capped;
    info.extrema = static_cast<int>(c.extrema());
    info.zero_crossings = static_cast<int>(c.zero_crossings);
    return true;
}

}   // namespace gp::detail
