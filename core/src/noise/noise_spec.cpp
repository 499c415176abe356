// Spec limits on the IEEE-952 coefficients: parsing (nlohmann-json) and the per-axis verdict.
#include "gyroprint/noise/noise_spec.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gyroprint/common/error.hpp"

namespace gp {
namespace {

using json = nlohmann::json;

const std::string kKeys[kNoiseTerms] = {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h", "K_deg_per_h_per_sqrt_h",
                                        "R_deg_per_h2"};

std::string all_keys() {
    std::string s;
    for (const auto& k : kKeys) s += (s.empty() ? "" : ", ") + k;
    return s;
}

int term_index(const std::string& key) {
    for (int j = 0; j < kNoiseTerms; ++j)
        if (kKeys[j] == key) return j;
    return -1;
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::optional<double> bound(const json& limit, const char* name, const std::string& where, const std::string& key) {
    auto it = limit.find(name);
    if (it == limit.end()) return std::nullopt;
    if (!it->is_number() || !std::isfinite(it->get<double>()))
        throw InputError(where, "key \"" + key + "." + name + "\": expected a finite number, got " + it->dump());
    return it->get<double>();
}

// {"Q_arcsec": {"max": 1}, ...}; `prefix` says where in the file the object is, for messages.
SpecLimits parse_limits(const json& obj, const std::string& where, const std::string& prefix, bool top) {
    SpecLimits out;
    for (const auto& [key, limit] : obj.items()) {
        if (top && key == "axes") continue;
        const std::string path = prefix + key;
        const int j = term_index(key);
        if (j < 0)
            throw InputError(where, "unknown key \"" + path + "\": expected one of " + all_keys() +
                                        (top ? " or \"axes\"" : ""));
        if (!limit.is_object())
            throw InputError(where, "key \"" + path + "\": expected an object such as {\"max\": 0.5}, got " + limit.dump());
        for (const auto& [name, v] : limit.items())
            if (name != "min" && name != "max")
                throw InputError(where, "unknown key \"" + path + "." + name + "\": expected \"min\" or \"max\"");
        SpecLimit l{bound(limit, "min", where, path), bound(limit, "max", where, path)};
        if (!l.min && !l.max) throw InputError(where, "key \"" + path + "\": expected \"min\", \"max\" or both");
        if (l.min && l.max && *l.min > *l.max)
            throw InputError(where, "key \"" + path + "\": min " + num(*l.min) + " is larger than max " + num(*l.max));
        out[j] = l;
    }
    return out;
}

} // namespace

const std::string& spec_term_key(int j) { return kKeys[j]; }

double spec_term_value(int j, double si) {
    double (*const conv[kNoiseTerms])(double) = {IeeeUnits::Q_arcsec, IeeeUnits::N_deg_per_sqrt_h,
                                                 IeeeUnits::B_deg_per_h, IeeeUnits::K_deg_per_h_per_sqrt_h,
                                                 IeeeUnits::R_deg_per_h2};
    return conv[j](si);
}

NoiseSpec parse_noise_spec(const std::string& text, const std::string& where) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(where, std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object())
        throw InputError(where, "expected a JSON object of limits such as {\"N_deg_per_sqrt_h\": {\"max\": 0.5}}");
    NoiseSpec spec;
    spec.all = parse_limits(doc, where, "", true);
    bool any = false;
    for (const auto& l : spec.all) any = any || l.has_value();
    if (auto axes = doc.find("axes"); axes != doc.end()) {
        if (!axes->is_object())
            throw InputError(where, "key \"axes\": expected an object of axis names, such as {\"Gyro_Z\": {...}}");
        for (const auto& [axis, limits] : axes->items()) {
            if (!limits.is_object())
                throw InputError(where, "key \"axes." + axis + "\": expected an object of limits, got " + limits.dump());
            spec.axes[axis] = parse_limits(limits, where, "axes." + axis + ".", false);
            any = true;
        }
    }
    if (!any) throw InputError(where, "no limits: expected at least one of " + all_keys());
    return spec;
}

NoiseSpec read_noise_spec(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path, "cannot open the spec file");
    std::ostringstream text;
    text << f.rdbuf();
    if (f.bad()) throw InputError(path, "cannot read the spec file");
    return parse_noise_spec(text.str(), path);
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
            if (limit->min && x < *limit->min) why = num(x) + " < min " + num(*limit->min);
            else if (limit->max && x > *limit->max) why = num(x) + " > max " + num(*limit->max);
        } else if (limit->min) {
            why = "not observable, so not shown to be >= min " + num(*limit->min);
        } else if (!t.upper_95 || !std::isfinite(*t.upper_95)) {
            why = "not observable and without an upper bound";
        } else if (const double u = spec_term_value(j, *t.upper_95); u > *limit->max) {
            why = "not observable, upper bound " + num(u) + " > max " + num(*limit->max);
        }
        if (why.empty()) continue;
        v.pass = false;
        v.failed_terms.push_back(kKeys[j]);
        v.reasons.push_back(kKeys[j] + " " + why);
    }
    return v;
}

} // namespace gp
