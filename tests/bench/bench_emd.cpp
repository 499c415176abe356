// EMD / EEMD / CEEMDAN timing: median wall time of several runs on white noise.
// Usage: bench_emd [runs] [--no-1e7]   (default 3 runs; 1e7 default-rule point: one run)
//        bench_emd one N fixed|default [runs] [simd] [split]   one case only (simd: 0 scalar,
//            1 AVX2, 2 AVX-512; default: best available; split: 0 = one thread per sift,
//            1 = the library's rule (two-thread sifts from 65,536 samples when no more tasks are
//            runnable than hardware threads; default), 2 = from 65,536 samples whatever the
//            load, N > 2 = from N samples whatever the load)
//        bench_emd write-h5 FILE N   writes N samples of the white noise the cases use (seed 7,
//            100 Hz) as a Gyroprint HDF5 recording, the input of the CLI figures (run.sh)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string_view>
#include <vector>

#include <tbb/global_control.h>

#include "gyroprint/emd/emd.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "synthetic.hpp"

namespace gp::detail {
int force_simd_level(int level);   // core/src/emd/emd_detail.hpp (not installed)
std::size_t force_team_min_samples(std::size_t n);
bool force_team_load_check(bool on);
}   // namespace gp::detail

namespace {

double g_cpu = 0;   // median process CPU time of the last median_seconds call

double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Median wall time of `runs` calls (std::chrono::steady_clock); the median process CPU time
// goes to g_cpu (on a loaded machine CPU time is the better measure of single-thread cost).
template <class F>
double median_seconds(int runs, F&& f) {
    std::vector<double> t, c;
    for (int i = 0; i < runs; ++i) {
        const double c0 = cpu_now();
        const auto a = std::chrono::steady_clock::now();
        f();
        const auto b = std::chrono::steady_clock::now();
        c.push_back(cpu_now() - c0);
        t.push_back(std::chrono::duration<double>(b - a).count());
    }
    std::sort(t.begin(), t.end());
    std::sort(c.begin(), c.end());
    g_cpu = c[c.size() / 2];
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
    const double ss = double(sifts) * double(n);
    std::printf(
        "EMD %-8s N=%-8zu IMFs=%-3zu sifts=%-5ld capped=%-2d wall=%7.3f s cpu=%7.3f s  "
        "%5.2f ns/sample/sift (cpu)\n",
        label, n, d.imf_count(), sifts, capped, sec, g_cpu, sifts > 0 ? g_cpu * 1e9 / ss : 0.0);
    // Machine-readable point of the scaling picture (run.sh -> scaling_svg.py).
    std::printf("SCALE emd-%s %zu %.4f %.2f\n", label, n, g_cpu,
                double(sifts) / double(d.imf_count()));
    std::fflush(stdout);
}

}   // namespace

int main(int argc, char** argv) {
    gp::EmdSettings fixed;
    fixed.rule = gp::StopRule::FixedSifts;
    fixed.fixed_sifts = 10;
    gp::EmdSettings def;
    if (argc > 3 && std::string_view(argv[1]) == "write-h5") {
        gp::Recording rec;
        rec.sample_rate_hz = 100;
        rec.label = "white noise";
        gp::Channel c;
        c.name = "gx";
        c.samples = gp::test::white_noise(std::size_t(std::atof(argv[3])), 7);
        rec.channels.push_back(std::move(c));
        gp::write_hdf5_recording(argv[2], rec);
        return 0;
    }
    if (argc > 3 && std::string_view(argv[1]) == "one") {
        const auto n = std::size_t(std::atof(argv[2]));
        const bool is_fixed = std::string_view(argv[3]) == "fixed";
        const int r = argc > 4 ? std::max(1, std::atoi(argv[4])) : 3;
        if (argc > 5) gp::detail::force_simd_level(std::atoi(argv[5]));
        if (argc > 6) {
            const long split = std::atol(argv[6]);
            if (split == 0) gp::detail::force_team_min_samples(~std::size_t(0));
            if (split >= 2) gp::detail::force_team_load_check(false);
            if (split > 2) gp::detail::force_team_min_samples(std::size_t(split));
        }
        bench_emd(n, is_fixed ? fixed : def, is_fixed ? "fixed10" : "default", r);
        return 0;
    }
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    for (std::size_t n : {std::size_t(10000), std::size_t(100000), std::size_t(1000000)}) {
        bench_emd(n, fixed, "fixed10", runs);
        bench_emd(n, def, "default", runs);
    }
    // 1e7 points of the scaling curves (one run each; skipped with a second argument "--no-1e7").
    if (!(argc > 2 && std::string_view(argv[2]) == "--no-1e7")) {
        bench_emd(10000000, fixed, "fixed10", 1);
        bench_emd(10000000, def, "default", 1);
    }
    const auto x = gp::test::white_noise(10000, 11);
    gp::EnsembleSettings ens;
    ens.trials = 50;
    for (int threads : {1, 2}) {
        tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        gp::Decomposition d;
        double sec = median_seconds(runs, [&] { d = gp::eemd(x, def, ens); });
        std::printf("EEMD    50 trials N=10000 threads=%d IMFs=%zu wall=%7.3f s cpu=%7.3f s\n",
                    threads, d.imf_count(), sec, g_cpu);
        sec = median_seconds(runs, [&] { d = gp::ceemdan(x, def, ens); });
        std::printf("CEEMDAN 50 trials N=10000 threads=%d IMFs=%zu wall=%7.3f s cpu=%7.3f s\n",
                    threads, d.imf_count(), sec, g_cpu);
    }
    return 0;
}
