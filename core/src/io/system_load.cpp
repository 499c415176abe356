// The load of the machine for the EMD team policy (emd/team_load_probe.hpp): the number of
// runnable tasks, read from /proc/loadavg. Installed before main() in every program that links
// gyroprint_io, so gp::emd behaves there as it did before the numerics had no file access.
#include <cstdio>
#include <optional>

#include "emd/team_load_probe.hpp"

namespace gp {
namespace {

std::optional<unsigned long> runnable_tasks_from_proc() {
    // /proc/loadavg: "1.00 0.90 0.80 R/T pid"; R = runnable tasks now, the caller included.
    std::FILE* f = std::fopen("/proc/loadavg", "r");
    if (!f) return std::nullopt;
    double a = 0, b = 0, c = 0;
    unsigned long running = 0, total = 0;
    const int got = std::fscanf(f, "%lf %lf %lf %lu/%lu", &a, &b, &c, &running, &total);
    std::fclose(f);
    if (got != 5) return std::nullopt;
    return running;
}

}   // namespace
}   // namespace gp

// Nothing calls into this file, so a static library would leave it out of the link: gyroprint_io
// names this symbol in its consumers' link options (core/CMakeLists.txt, -u), which keeps the
// file, and with it the installation of the probe, in every program.
extern "C" {
extern const bool gyroprint_io_load_probe;
const bool gyroprint_io_load_probe =
    (gp::detail::set_runnable_tasks_probe(&gp::runnable_tasks_from_proc), true);
}
