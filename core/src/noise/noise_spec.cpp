// Spec limits on the IEEE-952 coefficients: the term keys and the per-axis verdict. Reading a
// spec (JSON) is io/noise_spec_file.cpp: this library has no JSON or file access.
#include "gyroprint/noise/noise_spec.hpp"

#include <cmath>
#include <cstdio>

#include "noise/spec_text.hpp"

namespace gp {
namespace {

using noise_detail::spec_number;

const std::string kKeys[kNoiseTerms] = {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h", "K_deg_per_h_per_sqrt_h",
                                        "R_deg_per_h2"};

} // namespace

std::string noise_detail::spec_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

const std::string& spec_term_key(int j) { return kKeys[j]; }

double spec_term_value(int j, double si) {
    double (*const conv[kNoiseTerms])(double) = {IeeeUnits::Q_arcsec, IeeeUnits::N_deg_per_sqrt_h,
                                                 IeeeUnits::B_deg_per_h, IeeeUnits::K_deg_per_h_per_sqrt_h,
                                                 IeeeUnits::R_deg_per_h2};
    return conv[j](si);
}

SpecVerdict check_against_spec(const NoiseCoefficients& c, const std::string& axis, const NoiseSpec& spec) {
    const SpecLimits* per_axis = nullptr;
    if (auto it = spec.axes.find(axis); it != spec.axes.end()) per_axis = &it->second;
    SpecVerdict v;
    for (int j = 0; j < kNoiseTerms; ++j) {
        const auto& limit = per_axis && (*per_axis)[j] ? (*per_axis)[j] : spec.all[j];
        if (!limit) continue;
        const Coefficient& t = noise_term(c, j);
        std::string why;
        if (t.value && std::isfinite(*t.value)) {
            const double x = spec_term_value(j, *t.value);
            if (limit->min && x < *limit->min) why = spec_number(x) + " < min " + spec_number(*limit->min);
            else if (limit->max && x > *limit->max) why = spec_number(x) + " > max " + spec_number(*limit->max);
        } else if (limit->min) {
            why = "not observable, so not shown to be >= min " + spec_number(*limit->min);
        } else if (!t.upper_95 || !std::isfinite(*t.upper_95)) {
            why = "not observable and without an upper bound";
        } else if (const double u = spec_term_value(j, *t.upper_95); u > *limit->max) {
            why = "not observable, upper bound " + spec_number(u) + " > max " + spec_number(*limit->max);
        }
        if (why.empty()) continue;
        v.pass = false;
        v.failed_terms.push_back(kKeys[j]);
        v.reasons.push_back(kKeys[j] + " " + why);
    }
    return v;
}

} // namespace gp
