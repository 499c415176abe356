// Timing of compute_deviation (oadev by default) on white rate noise; median of 5 runs.
// Usage: bench_allan [estimator]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "synthetic.hpp"

using namespace gp;

int main(int argc, char** argv) {
    Estimator est = Estimator::Oadev;
    if (argc > 1) {
        auto e = parse_estimator(argv[1]);
        if (!e) {
            std::fprintf(stderr, "unknown estimator %s\n", argv[1]);
            return 2;
        }
        est = *e;
    }
    struct Case {
        std::size_t n;
        const char* grid;
        double target_s;
    };
    const Case cases[] = {{1000000, "octave", 0}, {10000000, "octave", 0.15}, {100000, "all", 1.0}};
    // wall = median wall-clock seconds per call; cpu = median process CPU seconds per call
    // (all threads), useful when the machine is shared: wall >= cpu / threads.
    std::printf("%-8s %10s %-7s %7s %10s %10s %10s\n", "est", "samples", "grid", "taus", "wall_s",
                "cpu_s", "target_s");
    for (const Case& c : cases) {
        const auto y = test::white_noise(c.n, 42);
        const auto ms = make_tau_grid(parse_tau_grid(c.grid), max_averaging_factor(est, c.n + 1));
        DeviationOptions o;
        o.estimator = est;
        o.kind = DataKind::Rate;
        o.tau0 = 0.01;
        std::vector<double> t, cpu;
        double sink = 0;
        for (int run = 0; run < 5; ++run) {
            timespec c0{}, c1{};
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
            const auto t0 = std::chrono::steady_clock::now();
            const auto pts = compute_deviation(y, ms, o);
            const auto t1 = std::chrono::steady_clock::now();
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
            cpu.push_back((c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec));
            sink += pts.empty() ? 0 : pts.front().dev;
            t.push_back(std::chrono::duration<double>(t1 - t0).count());
        }
        std::sort(t.begin(), t.end());
        std::sort(cpu.begin(), cpu.end());
        std::printf("%-8s %10zu %-7s %7zu %10.4f %10.4f %10s%s\n",
                    std::string(estimator_name(est)).c_str(), c.n, c.grid, ms.size(), t[2], cpu[2],
                    c.target_s > 0 ? std::to_string(c.target_s).substr(0, 4).c_str() : "-",
                    (c.target_s > 0 && t[2] > c.target_s) ? "  (over target)" : "");
        if (sink == 12345.0) std::puts("");
    }
    return 0;
}
