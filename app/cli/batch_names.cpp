#include "batch_names.hpp"

#include <algorithm>

#include "cli_common.hpp"

namespace gp::cli {

std::string csv_escape(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string ResultsNames::take(const std::string& file, const std::string& axis) {
    std::string base = file + "." + axis;
    std::replace_if(
        base.begin(), base.end(), [](char c) { return c == '/' || c == ' '; }, '_');
    // A recording named near NAME_MAX (255 bytes) would give a results name past it; cut on a
    // UTF-8 character boundary, and let the counter below keep cut names apart.
    constexpr std::size_t kMaxBase = 200;
    if (base.size() > kMaxBase) {
        std::size_t cut = kMaxBase;
        while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0) == 0x80) --cut;
        base.resize(cut);
    }
    for (int n = 1;; ++n) {
        std::string name =
            base + (n == 1 ? std::string() : "-" + std::to_string(n)) + ".gyroprint.h5";
        std::string key = name;
        std::transform(key.begin(), key.end(), key.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        if (taken_.insert(key).second) return name;
    }
}

}   // namespace gp::cli

namespace gp::cli {

int batch_exit_status(std::size_t inputs, std::size_t errors, std::size_t failed_spec,
                      bool with_spec) {
    if (inputs > 0 && errors == inputs) return kExitData;
    if (with_spec && (errors > 0 || failed_spec > 0)) return kExitSpec;
    return 0;
}

}   // namespace gp::cli
