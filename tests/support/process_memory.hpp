#pragma once
// Resident memory of the test process, for tests that check a long run does not grow.
#include <fstream>
#include <string>

namespace gp::test {

// Resident set size in KiB from /proc/self/status (VmRSS), -1 if it cannot be read.
inline long resident_kib() {
    std::ifstream in("/proc/self/status");
    std::string key;
    while (in >> key) {
        if (key == "VmRSS:") {
            long v = 0;
            in >> v;
            return v;
        }
        std::string rest;
        std::getline(in, rest);
    }
    return -1;
}

}   // namespace gp::test
