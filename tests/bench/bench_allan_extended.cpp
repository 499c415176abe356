// Timing of the total and Theo estimators on white rate noise, 1e5 and 1e6 samples, octave
// and all taus. A case is evaluated tau by tau in ascending m until a time budget is spent;
// the rest is extrapolated with the cost model of the estimator (O(N) per tau for the totals,
// (N - m) m / 2 terms for Thêo1), and the line says so.
// Usage: bench_allan_extended [budget_s per case (default 20)] [estimators, comma list]
#include <chrono>
#include <cstdio>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

double cpu_now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Relative cost of one tau: Thêo1 sums (N - m) m / 2 terms; the totals are O(N) per tau
// (term by term, 6m per window, below m = 16).
double cost(Estimator e, std::size_t m, std::size_t n_phase) {
    const double n = static_cast<double>(number_of_terms(e, m, n_phase));
    const double md = static_cast<double>(m);
    switch (e) {
        case Estimator::Theo1:
            return n * md / 2;
        case Estimator::Theoh:
            return m < (n_phase - 1) / 10 ? n : n * md / 2;
        default:
            return m < 16 ? n * md / 16 : n;
    }
}

}   // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);   // one line per case as it finishes
    const double budget = argc > 1 ? std::atof(argv[1]) : 20.0;
    std::vector<Estimator> ests = {Estimator::Mtotdev, Estimator::Ttotdev, Estimator::Htotdev,
                                   Estimator::Theo1, Estimator::Theoh};
    if (argc > 2) {
        ests.clear();
        std::stringstream ss(argv[2]);
        std::string t;
        while (std::getline(ss, t, ','))
            if (auto e = parse_estimator(t)) ests.push_back(*e);
    }
    std::printf("%-8s %8s %-7s %6s %6s %10s %10s %12s  %s\n", "est", "samples", "grid", "taus",
                "done", "wall_s", "cpu_s", "total_est_s", "note");
    for (Estimator est : ests) {
        for (std::size_t n : {std::size_t(100000), std::size_t(1000000)}) {
            const auto y = test::white_noise(n, 42);
            for (const char* grid : {"octave", "all"}) {
                auto ms = make_tau_grid(parse_tau_grid(grid), max_averaging_factor(est, n + 1));
                std::erase_if(ms,
                              [&](std::size_t m) { return number_of_terms(est, m, n + 1) == 0; });
                DeviationOptions o;
                o.estimator = est;
                o.tau0 = 0.01;
                double wall = 0, cpu = 0, done_cost = 0, all_cost = 0;
                for (std::size_t m : ms) all_cost += cost(est, m, n + 1);
                std::size_t done = 0;
                double sink = 0;
                if (est == Estimator::Theoh) {
                    // theoh shares its bias ratio across taus: one call on the whole grid, only
                    // for the case that fits a budget (1e5 octave).
                    if (n <= 100000 && std::string(grid) == "octave") {
                        const auto t1 = std::chrono::steady_clock::now();
                        const double c1 = cpu_now();
                        const auto pts = compute_deviation(y, ms, o);
                        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1)
                                   .count();
                        cpu = cpu_now() - c1;
                        done = pts.size();
                        sink += pts.empty() ? 0 : pts.back().dev;
                        std::printf("%-8s %8zu %-7s %6zu %6zu %10.3f %10.3f %12.3f  %s\n", "theoh",
                                    n, grid, ms.size(), done, wall, cpu, wall,
                                    "measured, whole grid in one call");
                    } else {
                        std::printf("%-8s %8zu %-7s %6zu %6s %10s %10s %12s  %s\n", "theoh", n,
                                    grid, ms.size(), "-", "-", "-", "-",
                                    "not measured: theo1's Theo rows plus the TheoBR ratio");
                    }
                    continue;
                }
                for (std::size_t m : ms) {
                    if (wall > budget) break;
                    const auto t0 = std::chrono::steady_clock::now();
                    const double c0 = cpu_now();
                    const auto pts = compute_deviation(y, {m}, o);
                    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                                .count();
                    cpu += cpu_now() - c0;
                    sink += pts.empty() ? 0 : pts.front().dev;
                    done_cost += cost(est, m, n + 1);
                    ++done;
                }
                const bool all_done = done == ms.size();
                const double est_total = all_done ? wall : wall * all_cost / done_cost;
                std::printf("%-8s %8zu %-7s %6zu %6zu %10.3f %10.3f %12.4g  %s\n",
                            std::string(estimator_name(est)).c_str(), n, grid, ms.size(), done,
                            wall, cpu, est_total,
                            all_done ? "measured" : "extrapolated from the taus done (cost model)");
                if (sink == 12345.0) std::puts("");
            }
        }
    }
    return 0;
}
