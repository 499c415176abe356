// A program linking gyroprint_core gets the /proc/loadavg probe of the EMD team policy
// installed before main() (io/system_load.cpp, kept in the link by gyroprint_io's link
// options), so gp::emd still skips the second sift thread on a busy machine. Plain C++.
#include <cstdio>

#include "emd/team_load_probe.hpp"

int main() {
    const gp::detail::RunnableTasksProbe probe = gp::detail::set_runnable_tasks_probe(nullptr);
    gp::detail::set_runnable_tasks_probe(probe);
    if (!probe) {
        std::fputs("no runnable-tasks probe installed: io/system_load.cpp is not linked\n", stderr);
        return 1;
    }
    const auto running = probe();
    if (!running || *running < 1) {   // this process is running
        std::fputs("the probe did not read a runnable task count from /proc/loadavg\n", stderr);
        return 1;
    }
    std::printf("runnable tasks: %lu\n", *running);
    return 0;
}
