// Loading speed: a 1e7-line "time,rate" CSV and a 1e7-sample HDF5 recording.
// Usage: bench_io [lines] [folder]   (default 10000000 lines in /tmp)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ctime>
#include <string>

#include "gyroprint/io/recording_reader.hpp"
#include "synthetic.hpp"

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// CPU time of this process: on a loaded machine it shows the cost without waiting for a core.
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}   // namespace

int main(int argc, char** argv) {
    const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000000;
    const std::string folder = argc > 2 ? argv[2] : "/tmp";
    const std::string csv = folder + "/gyroprint_bench_io_" + std::to_string(n) + ".csv";
    const bool keep = std::getenv("GYROPRINT_BENCH_KEEP") != nullptr;
    const std::string h5 = folder + "/gyroprint_bench_io_" + std::to_string(n) + ".h5";
    const std::vector<double> noise = gp::test::white_noise(n, 42);

    auto t0 = std::chrono::steady_clock::now();
    if (!(keep && std::filesystem::exists(csv))) {
        std::FILE* f = std::fopen(csv.c_str(), "wb");
        if (!f) return 1;
        std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
        std::fputs("time [s],gyro_z [deg/s]\n", f);
        for (std::size_t i = 0; i < n; ++i)
            std::fprintf(f, "%.4f,%.9g\n", static_cast<double>(i) * 0.01, noise[i] * 0.01);
        std::fclose(f);
    }
    std::printf("generated %zu lines (%.1f MB) in %.2f s\n", n,
                std::filesystem::file_size(csv) / 1e6, seconds_since(t0));

    double best = 1e9, best_cpu = 1e9;
    gp::Recording rec;
    for (int rep = 0; rep < 3; ++rep) {
        t0 = std::chrono::steady_clock::now();
        double c0 = cpu_seconds();
        rec = gp::read_recording(csv);
        best = std::min(best, seconds_since(t0));
        best_cpu = std::min(best_cpu, cpu_seconds() - c0);
    }
    std::printf(
        "CSV  load: %zu samples, rate %.6g Hz, best of 3: %.3f s wall, %.3f s CPU (target <= 1.5 "
        "s)\n",
        rec.samples(), rec.sample_rate_hz, best, best_cpu);

    t0 = std::chrono::steady_clock::now();
    gp::write_hdf5_recording(h5, rec);
    std::printf("HDF5 write: %.3f s\n", seconds_since(t0));
    best = best_cpu = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
        t0 = std::chrono::steady_clock::now();
        double c0 = cpu_seconds();
        rec = gp::read_recording(h5);
        best = std::min(best, seconds_since(t0));
        best_cpu = std::min(best_cpu, cpu_seconds() - c0);
    }
    std::printf("HDF5 load: %zu samples, best of 3: %.3f s wall, %.3f s CPU (target <= 0.3 s)\n",
                rec.samples(), best, best_cpu);
    if (!keep) {
        std::filesystem::remove(csv);
        std::filesystem::remove(h5);
    }
    return 0;
}
