// Full EMDAV (EMD + AV of every level + coefficients) timings: the paper's case
// (100 Hz x 600 s) and a 6-hour 200 Hz log, plus the N-scaling curve 1e4..1e7.
// Prints median wall and process CPU time of several runs and the process's peak RSS (the
// 6 h case runs before the 1e7 point so that its peak is printed on its own).
// Usage: bench_emdav [--quick | --6h]   (--6h: the paper and 6 h cases only)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "gyroprint/emdav/emdav.hpp"
#include "synthetic.hpp"

namespace {

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

double g_cpu = 0;   // median process CPU seconds (all threads) of the last median_time call

double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median_time(const std::vector<double>& x, double rate, const gp::EmdavSettings& s, int runs,
                   std::size_t* levels) {
    std::vector<double> t, c;
    for (int i = 0; i < runs; ++i) {
        const double c0 = cpu_now();
        auto start = std::chrono::steady_clock::now();
        auto r = gp::run_emdav(x, rate, gp::RateUnit::RadPerSec, s);
        t.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        c.push_back(cpu_now() - c0);
        *levels = r.levels.size();
    }
    std::sort(t.begin(), t.end());
    std::sort(c.begin(), c.end());
    g_cpu = c[c.size() / 2];
    return t[t.size() / 2];
}

std::vector<double> gyro(std::size_t n, double rate) {
    gp::test::SyntheticGyro g;
    g.rate_hz = rate;
    g.N = 1e-4;
    g.K = 1e-6;
    return gp::test::synthesize_rate(g, n, 42);
}

}   // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const bool only_6h = argc > 1 && std::strcmp(argv[1], "--6h") == 0;   // paper + 6 h cases only
    gp::EmdavSettings s;
    s.keep_imfs = false;   // O(N) memory: each IMF's AV is computed as it is extracted
    std::size_t levels = 0;

    auto paper = gyro(60000, 100);
    double t = median_time(paper, 100, s, 7, &levels);
    std::printf(
        "emdav paper case 100 Hz x 600 s (6e4 samples): %.3f s median wall, %.3f s CPU, %zu "
        "levels, "
        "peak RSS so far %.0f MB\n",
        t, g_cpu, levels, peak_rss_mb());
    if (!quick) {   // before the 1e7 point, so that the peak RSS printed is this case's
        auto six_hours = gyro(4320000, 200);
        double t6 = median_time(six_hours, 200, s, 1, &levels);
        std::printf(
            "emdav 6 h x 200 Hz (4.32e6 samples): %.2f s wall, %.2f s CPU, %zu levels, peak RSS so "
            "far %.0f MB\n",
            t6, g_cpu, levels, peak_rss_mb());
    }

    if (only_6h) return 0;
    // Scaling 1e4..1e7: the default stop rule, and a fixed 10 sifts per IMF (fixed work per
    // sift and level, so the curve shows the cost per sample without the rule's growth).
    gp::EmdavSettings fixed = s;
    fixed.emd.rule = gp::StopRule::FixedSifts;
    fixed.emd.fixed_sifts = 10;
    for (int pass = 0; pass < 2; ++pass) {
        const gp::EmdavSettings& set = pass == 0 ? s : fixed;
        const char* label = pass == 0 ? "default" : "fixed10";
        std::printf("\nscaling (%s EMD stop rule, octave taus):\n%10s %10s %10s %12s %8s\n", label,
                    "N", "wall_s", "cpu_s", "ns_per_sample", "levels");
        for (std::size_t n : {10000ul, 100000ul, 1000000ul, 10000000ul}) {
            if (quick && n > 100000) break;
            auto x = gyro(n, 200);
            double tn = median_time(x, 200, set, n >= 1000000 ? 1 : 3, &levels);
            std::printf("%10zu %10.3f %10.3f %12.1f %8zu\n", n, tn, g_cpu, g_cpu / double(n) * 1e9,
                        levels);
            std::printf("SCALE emdav-%s %zu %.4f\n", label, n, g_cpu);
            std::fflush(stdout);
        }
    }
    std::printf("peak RSS: %.0f MB\n", peak_rss_mb());
    return 0;
}
