// gyroprint_numerics used on its own: linked whole (every object file) without gyroprint_io,
// HDF5, JSON, SQLite, zstd or lz4 (tests/layers/CMakeLists.txt), so that this program links
// at all shows the numerics need none of them. It then computes the NBS14 10-point Allan
// deviations (NIST SP 1065), to show the library works alone. Plain C++: no Qt either.
#include <cmath>
#include <cstdio>
#include <vector>

#include "gyroprint/allan/estimators.hpp"

int main() {
    const std::vector<double> freq = {892, 809, 823, 798, 671, 644, 883, 903, 677};
    gp::DeviationOptions o;
    o.estimator = gp::Estimator::Adev;
    const auto pts = gp::compute_deviation(freq, {1, 2}, o);
    const double expected[2] = {91.22945, 115.8082};   // tests/reference/nbs14-published.csv
    if (pts.size() != 2) {
        std::fprintf(stderr, "expected 2 points, got %zu\n", pts.size());
        return 1;
    }
    for (int i = 0; i < 2; ++i)
        if (!(std::fabs(pts[i].dev / expected[i] - 1) < 1e-6)) {
            std::fprintf(stderr, "adev m=%zu: got %.9g, expected %.9g\n", pts[i].m, pts[i].dev,
                         expected[i]);
            return 1;
        }
    std::puts("gyroprint_numerics alone: NBS14 adev m=1, 2 as published");
    return 0;
}
