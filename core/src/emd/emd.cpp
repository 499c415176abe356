// gp::emd: the decomposition loop (one IMF after the other until the residue has too few
// extrema), its settings check and IMF cap.
#include "gyroprint/emd/emd.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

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
        case StopRule::FixedThenImf:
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

bool enough_extrema(const ExtremaCounts& c) {
    return c.maxima >= 1 && c.minima >= 1 && c.extrema() >= 3;
}

bool has_enough_extrema(std::span<const double> x) {
    return enough_extrema(scan_extrema(x, nullptr, nullptr, nullptr, nullptr));
}

}   // namespace detail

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
    if (keep_imfs) d.imfs.reserve(std::size_t(std::max(cap, 0)));
    d.info.reserve(std::size_t(std::max(cap, 0)));
    detail::EmdWorkspace ws;
    ws.prepare(n);
    detail::WorkBuffer imf_buf;   // written before it is read: no zero fill
    imf_buf.grow(std::max<std::size_t>(n, 1));
    std::span<double> imf(imf_buf.data(), n);
    // Two threads per sift on long signals when the arena has a second thread (the helper only
    // runs when a worker is free; results do not depend on it).
    std::unique_ptr<detail::SiftTeam> team;
    if (detail::simd_level() > 0 && n >= detail::team_min_samples() &&
        tbb::this_task_arena::max_concurrency() > 1 &&
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1)
        team = std::make_unique<detail::SiftTeam>();
    int skip_team = 0;
    const double expected = std::max(1, std::min(cap, default_max_imfs(n) - 1));
    report(progress, "EMD", 0.0);
    for (int level = 1;; ++level) {
        check_cancel(progress);
        if (level > cap) {
            d.hit_imf_cap = detail::has_enough_extrema(d.residue);
            break;
        }
        ImfInfo info;
        // On a loaded machine the second thread does not pay: the helper is descheduled while
        // it holds a part and the caller waits, and both compete with the other processes
        // (measured: 2.5 vs 2.0 s at load 10). So an IMF is sifted on one thread (same
        // results) when more tasks are runnable than there are hardware threads, and for two
        // IMFs after one in which the caller waited more than a quarter of the time.
        detail::SiftTeam* t =
            team && skip_team == 0 && detail::cores_free_for_team() ? team.get() : nullptr;
        if (skip_team > 0) --skip_team;
        const auto t0 = std::chrono::steady_clock::now();
        if (!detail::extract_imf(d.residue, settings, ws, imf, info, progress, t, d.residue.data()))
            break;
        if (t) {
            const double el =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (t->waited_seconds() > 0.25 * el) skip_team = 2;
        }
        d.info.push_back(info);
        if (sink) sink(level, imf);
        if (keep_imfs) {
            // Reserved, then huge-page advised, then filled: the copy faults in 2 MiB pages
            // instead of 4 KiB ones (the kept IMFs of 1e6 samples are 150 MB).
            std::vector<double> kept;
            kept.reserve(n);
            advise_huge_pages(kept.data(), n * sizeof(double));
            kept.assign(imf.begin(), imf.end());
            d.imfs.push_back(std::move(kept));
        }
        report(progress, "EMD", std::min(0.99, double(level) / expected));
    }
    report(progress, "EMD", 1.0);
    return d;
}

}   // namespace gp
