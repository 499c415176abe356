// EMD stop rules on white noise: what each rule costs and whether it gives true IMFs and a
// dyadic filter bank (the measurements behind the default rule, docs/emd.md).
// Usage: bench_emd_stop [N,N,...] [seeds] [rule,rule,...]
//   defaults: 1e4,1e5,1e6  3 seeds  every rule below
//   rules: sd sd-imf s-number rilling fixed10 fixed-imf5 fixed-imf10 fixed-imf15
//          fixed-imf10-global (global instead of local sifts after the fixed ones)
// Per rule and N, over the seeds (white_noise(N, seed), seeds 1..S):
//   sifts/IMF: mean over all IMFs of all seeds, and the largest count of one IMF;
//   ratio zc / ext: median over IMF pairs k/k-1 of the mean period, 2N / zero crossings resp.
//     2N / extrema, the last two IMFs left out; the median per seed, then the lowest and
//     highest of those over the seeds;
//   imf: fraction of IMFs with |extrema - zero crossings| <= 1; strict: fraction also free of
//     maxima <= 0 and minima >= 0; capped: IMFs that hit the sift cap;
//   ns/sample: process CPU time of the EMD call per sample (the statistics excluded).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emd/extrema.hpp"
#include "synthetic.hpp"

namespace {

double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Rule {
    std::string name;
    gp::EmdSettings s;
};

std::vector<Rule> all_rules() {
    std::vector<Rule> r;
    auto add = [&r](std::string name, gp::StopRule rule, int fixed = 10, bool local = true) {
        gp::EmdSettings s;
        s.rule = rule;
        s.fixed_sifts = fixed;
        s.local_refinement = local;
        r.push_back({std::move(name), s});
    };
    add("sd", gp::StopRule::Sd);
    add("sd-imf", gp::StopRule::SdWithImfCondition);
    add("s-number", gp::StopRule::SNumber);
    add("rilling", gp::StopRule::Rilling);
    add("fixed10", gp::StopRule::FixedSifts);
    add("fixed-imf5", gp::StopRule::FixedThenImf, 5);
    add("fixed-imf10", gp::StopRule::FixedThenImf, 10);
    add("fixed-imf15", gp::StopRule::FixedThenImf, 15);
    add("fixed-imf10-global", gp::StopRule::FixedThenImf, 10, false);
    return r;
}

std::vector<std::string> split(std::string_view s) {
    std::vector<std::string> out;
    std::size_t a = 0;
    while (a <= s.size()) {
        const std::size_t b = std::min(s.find(',', a), s.size());
        if (b > a) out.emplace_back(s.substr(a, b - a));
        a = b + 1;
    }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct ImfStats {
    std::size_t extrema = 0, zc = 0;
    bool strict = true;   // no maximum <= 0, no minimum >= 0
};

// Median of period[k] / period[k-1] over k = 1 .. K-3 (the last two IMFs left out).
double median_ratio(const std::vector<double>& period) {
    std::vector<double> r;
    for (std::size_t k = 1; k + 2 < period.size(); ++k) r.push_back(period[k] / period[k - 1]);
    return median(r);
}

}   // namespace

int main(int argc, char** argv) {
    std::vector<std::size_t> ns = {10000, 100000, 1000000};
    if (argc > 1) {
        ns.clear();
        for (const auto& t : split(argv[1])) ns.push_back(std::size_t(std::atof(t.c_str())));
    }
    const int seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    std::vector<Rule> rules = all_rules();
    if (argc > 3) {
        std::vector<Rule> picked;
        for (const auto& name : split(argv[3])) {
            auto it = std::find_if(rules.begin(), rules.end(),
                                   [&](const Rule& r) { return r.name == name; });
            if (it == rules.end()) {
                std::fprintf(stderr, "unknown rule %s\n", name.c_str());
                return 2;
            }
            picked.push_back(*it);
        }
        rules = picked;
    }
    std::printf("%-19s %9s %5s %9s %5s %13s %13s %6s %6s %6s %9s\n", "rule", "N", "IMFs",
                "sifts/IMF", "max", "ratio zc", "ratio ext", "imf", "strict", "capped",
                "ns/sample");
    std::fflush(stdout);
    for (const std::size_t n : ns) {
        for (const Rule& rule : rules) {
            long sifts = 0, imfs = 0, good = 0, strict = 0, capped = 0;
            int max_sifts = 0;
            double cpu = 0;
            std::vector<double> rz, re;
            for (int seed = 1; seed <= seeds; ++seed) {
                const auto x = gp::test::white_noise(n, std::uint64_t(seed));
                std::vector<ImfStats> st;
                double sink_cpu = 0;
                std::vector<double> mp, mv, np, nv;
                auto sink = [&](int, std::span<const double> imf) {
                    const double c0 = cpu_now();
                    ImfStats s;
                    gp::find_extrema(imf, mp, mv, np, nv);
                    s.extrema = mp.size() + np.size();
                    s.zc = gp::count_zero_crossings(imf);
                    for (double v : mv) s.strict = s.strict && v > 0;
                    for (double v : nv) s.strict = s.strict && v < 0;
                    st.push_back(s);
                    sink_cpu += cpu_now() - c0;
                };
                const double c0 = cpu_now();
                const auto d = gp::emd(x, rule.s, nullptr, sink, false);
                cpu += cpu_now() - c0 - sink_cpu;
                std::vector<double> pz, pe;
                for (std::size_t k = 0; k < d.imf_count(); ++k) {
                    const auto& i = d.info[k];
                    sifts += i.sifts;
                    max_sifts = std::max(max_sifts, i.sifts);
                    capped += i.hit_sift_cap;
                    const std::size_t e = st[k].extrema, z = st[k].zc;
                    good += (e > z ? e - z : z - e) <= 1;
                    strict += ((e > z ? e - z : z - e) <= 1) && st[k].strict;
                    pz.push_back(2.0 * double(n) / double(std::max<std::size_t>(z, 1)));
                    pe.push_back(2.0 * double(n) / double(std::max<std::size_t>(e, 1)));
                }
                if (std::getenv("BENCH_EMD_STOP_VERBOSE")) {
                    std::printf("  seed %d:", seed);
                    for (std::size_t k = 0; k < d.imf_count(); ++k)
                        std::printf(" %d(%zu/%zu)", d.info[k].sifts, st[k].extrema, st[k].zc);
                    std::printf("\n");
                }
                imfs += long(d.imf_count());
                rz.push_back(median_ratio(pz));
                re.push_back(median_ratio(pe));
            }
            const auto [zlo, zhi] = std::minmax_element(rz.begin(), rz.end());
            const auto [elo, ehi] = std::minmax_element(re.begin(), re.end());
            std::printf(
                "%-19s %9zu %5.1f %9.2f %5d %6.3f-%6.3f %6.3f-%6.3f %6.3f %6.3f %6ld %9.1f\n",
                rule.name.c_str(), n, double(imfs) / seeds, double(sifts) / double(imfs), max_sifts,
                *zlo, *zhi, *elo, *ehi, double(good) / double(imfs), double(strict) / double(imfs),
                capped, cpu * 1e9 / (double(n) * seeds));
            std::fflush(stdout);
        }
    }
    return 0;
}
