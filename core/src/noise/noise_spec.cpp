// Spec limits on the IEEE-952 coefficients: the per-axis verdict. Reading a spec (JSON) is
// io/noise_spec_file.cpp: this library has no JSON or file access.
#include "gyroprint/noise/noise_spec.hpp"

#include <cmath>
#include <cstdio>

#include "noise/spec_text.hpp"

namespace gp {

using noise_detail::spec_number;

std::string noise_detail::spec_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

SpecVerdict check_against_spec(const NoiseCoefficients& c, const std::string& axis,
                               const NoiseSpec& spec) {
    const SpecLimits* per_axis = nullptr;
    if (auto it = spec.axes.find(axis); it != spec.axes.end()) per_axis = &it->second;
    SpecVerdict v;
    for (NoiseTerm term : kAllNoiseTerms) {
        const std::size_t j = noise_term_index(term);
        const auto& limit = per_axis && (*per_axis)[j] ? (*per_axis)[j] : spec.all[j];
        if (!limit) continue;
        const Coefficient& t = c[term];
        const IeeeConversion ieee = ieee_conversion(term);
        std::string why;
        if (t.value && std::isfinite(*t.value)) {
            const double x = ieee(*t.value);
            if (limit->min && x < *limit->min)
                why = spec_number(x) + " < min " + spec_number(*limit->min);
            else if (limit->max && x > *limit->max)
                why = spec_number(x) + " > max " + spec_number(*limit->max);
        } else if (limit->min) {
            why = "not observable, so not shown to be >= min " + spec_number(*limit->min);
        } else if (!t.upper_95 || !std::isfinite(*t.upper_95)) {
            why = "not observable and without an upper bound";
        } else if (const double u = ieee(*t.upper_95); u > *limit->max) {
            why = "not observable, upper bound " + spec_number(u) + " > max " +
                  spec_number(*limit->max);
        }
        if (why.empty()) continue;
        const std::string key(ieee_key(term));
        v.pass = false;
        v.failed_terms.push_back(key);
        v.reasons.push_back(key + " " + why);
    }
    return v;
}

}   // namespace gp
