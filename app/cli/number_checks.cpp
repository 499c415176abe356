#include "number_checks.hpp"

#include <charconv>
#include <cmath>

namespace gp::cli {
namespace {

// "" when `text` is one finite decimal number (what std::from_chars' general format accepts,
// which excludes hex), else what is wrong with it.
std::string decimal_problem(const std::string& text, double& value) {
    const char* b = text.data();
    const char* e = b + text.size();
    if (b != e && *b == '+') ++b;   // from_chars refuses a leading '+', a user may well type it
    const auto [end, ec] = std::from_chars(b, e, value, std::chars_format::general);
    if (ec == std::errc::result_out_of_range)
        return "'" + text + "' is out of the range of a number";
    if (ec != std::errc() || end != e || text.find_first_of("xX") != std::string::npos)
        return "'" + text + "' is not a decimal number";
    if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
    return {};
}

CLI::Validator number_check(bool zero_allowed) {
    return CLI::Validator(
        [zero_allowed](std::string& text) -> std::string {
            double v = 0;
            std::string problem = decimal_problem(text, v);
            if (problem.empty() && (v < 0 || (v == 0 && !zero_allowed)))
                problem =
                    "'" + text + "' is not " + (zero_allowed ? "zero or positive" : "positive");
            if (problem.empty() && v != 0 && std::fpclassify(v) == FP_SUBNORMAL)
                problem = "'" + text + "' is too close to zero";
            return problem.empty()
                       ? problem
                       : problem + " (expected a " + (zero_allowed ? "non-negative" : "positive") +
                             " decimal number such as 100 or 2.5e-3)";
        },
        zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}   // namespace

CLI::Validator positive_number() { return number_check(false); }
CLI::Validator non_negative_number() { return number_check(true); }

}   // namespace gp::cli
