// Reading a spec of limits on the IEEE-952 coefficients: the JSON text (nlohmann-json) and the
// file (noise_spec.hpp). The verdict against it is numerics (noise/noise_spec.cpp).
#include "gyroprint/noise/noise_spec.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gyroprint/common/error.hpp"
#include "noise/spec_text.hpp"

namespace gp {
namespace {

using json = nlohmann::json;
using noise_detail::spec_number;

std::string all_keys() {
    std::string s;
    for (NoiseTerm t : kAllNoiseTerms) {
        if (!s.empty()) s += ", ";
        s += ieee_key(t);
    }
    return s;
}

std::optional<NoiseTerm> term_of_key(const std::string& key) {
    for (NoiseTerm t : kAllNoiseTerms)
        if (ieee_key(t) == key) return t;
    return std::nullopt;
}

std::optional<double> bound(const json& limit, const char* name, const std::string& where,
                            const std::string& key) {
    auto it = limit.find(name);
    if (it == limit.end()) return std::nullopt;
    if (!it->is_number() || !std::isfinite(it->get<double>()))
        throw InputError(
            where, "key \"" + key + "." + name + "\": expected a finite number, got " + it->dump());
    return it->get<double>();
}

// {"Q_arcsec": {"max": 1}, ...}; `prefix` says where in the file the object is, for messages.
SpecLimits parse_limits(const json& obj, const std::string& where, const std::string& prefix,
                        bool top) {
    SpecLimits out;
    for (const auto& [key, limit] : obj.items()) {
        if (top && key == "axes") continue;
        const std::string path = prefix + key;
        const std::optional<NoiseTerm> term = term_of_key(key);
        if (!term)
            throw InputError(where, "unknown key \"" + path + "\": expected one of " + all_keys() +
                                        (top ? " or \"axes\"" : ""));
        if (!limit.is_object())
            throw InputError(where, "key \"" + path +
                                        "\": expected an object such as {\"max\": 0.5}, got " +
                                        limit.dump());
        for (const auto& [name, v] : limit.items())
            if (name != "min" && name != "max")
                throw InputError(where, "unknown key \"" + path + "." + name +
                                            "\": expected \"min\" or \"max\"");
        SpecLimit l{bound(limit, "min", where, path), bound(limit, "max", where, path)};
        if (!l.min && !l.max)
            throw InputError(where, "key \"" + path + "\": expected \"min\", \"max\" or both");
        if (l.min && l.max && *l.min > *l.max)
            throw InputError(where, "key \"" + path + "\": min " + spec_number(*l.min) +
                                        " is larger than max " + spec_number(*l.max));
        out[noise_term_index(*term)] = l;
    }
    return out;
}

}   // namespace

NoiseSpec parse_noise_spec(const std::string& text, const std::string& where) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(where, std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object())
        throw InputError(
            where,
            "expected a JSON object of limits such as {\"N_deg_per_sqrt_h\": {\"max\": 0.5}}");
    NoiseSpec spec;
    spec.all = parse_limits(doc, where, "", true);
    bool any = false;
    for (const auto& l : spec.all) any = any || l.has_value();
    if (auto axes = doc.find("axes"); axes != doc.end()) {
        if (!axes->is_object())
            throw InputError(
                where,
                "key \"axes\": expected an object of axis names, such as {\"Gyro_Z\": {...}}");
        for (const auto& [axis, limits] : axes->items()) {
            if (!limits.is_object())
                throw InputError(where, "key \"axes." + axis +
                                            "\": expected an object of limits, got " +
                                            limits.dump());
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

}   // namespace gp
