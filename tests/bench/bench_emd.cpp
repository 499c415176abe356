// EMD / EEMD / CEEMDAN timing: median wall time of several runs on white noise.
// Usage: bench_emd [runs]   (default 3)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <tbb/global_control.h>

#include "gyroprint/emd/emd.hpp"
#include "synthetic.hpp"

namespace {

template <class F>
double median_seconds(int runs, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const auto a = std::chrono::steady_clock::now();
        f();
        const auto b = std::chrono::steady_clock::now();
        t.push_back(std::chrono::duration<double>(b - a).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void bench_emd(std::size_t n, const gp::EmdSettings& s, const char* label, int runs) {
    const auto x = gp::test::white_noise(n, 7);
    gp::Decomposition d;
    const double sec = median_seconds(runs, [&] { d = gp::emd(x, s, nullptr, {}, false); });
    long sifts = 0;
    int capped = 0;
    for (const auto& i : d.info) {
        sifts += i.sifts;
        capped += i.hit_sift_cap;
    }
    std::printf("EMD %-10s N=%-8zu IMFs=%-3zu sifts=%-5ld capped=%-2d time=%8.4f s  %5.2f ns/sample/sift\n",
                label, n, d.imf_count(), sifts, capped, sec,
                sifts > 0 ? sec * 1e9 / (double(sifts) * double(n)) : 0.0);
}

} // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    gp::EmdSettings fixed;
    fixed.rule = gp::StopRule::FixedSifts;
    fixed.fixed_sifts = 10;
    gp::EmdSettings def;
    for (std::size_t n : {std::size_t(10000), std::size_t(100000), std::size_t(1000000)}) {
        bench_emd(n, fixed, "fixed10", runs);
        bench_emd(n, def, "default", runs);
    }
    const auto x = gp::test::white_noise(10000, 11);
    gp::EnsembleSettings ens;
    ens.trials = 50;
    for (int threads : {1, 2}) {
        tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        gp::Decomposition d;
        double sec = median_seconds(runs, [&] { d = gp::eemd(x, def, ens); });
        std::printf("EEMD    50 trials N=10000 threads=%d IMFs=%zu time=%8.4f s\n", threads,
                    d.imf_count(), sec);
        sec = median_seconds(runs, [&] { d = gp::ceemdan(x, def, ens); });
        std::printf("CEEMDAN 50 trials N=10000 threads=%d IMFs=%zu time=%8.4f s\n", threads,
                    d.imf_count(), sec);
    }
    return 0;
}
