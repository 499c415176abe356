#include "io/coefficient_details_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace gp::results_detail {

namespace {

nlohmann::json number_or_null(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// A finite number of the JSON, else nullopt.
std::optional<double> number(const nlohmann::json& j) {
    if (!j.is_number()) return std::nullopt;
    const double v = j.get<double>();
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::vector<std::string> strings(const nlohmann::json& j) {
    std::vector<std::string> out;
    if (j.is_array())
        for (const auto& s : j)
            if (s.is_string()) out.push_back(s.get<std::string>());
    return out;
}

}   // namespace

std::string coefficient_details_json(const EmdavResult& r) {
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& lvl : r.levels) {
        const auto& c = lvl.coefficients;
        nlohmann::json l, up = nlohmann::json::array(), range = nlohmann::json::array(),
                          source = nlohmann::json::array(), notes = nlohmann::json::array();
        for (NoiseTerm t : kAllNoiseTerms) {
            const auto& k = c[t];
            up.push_back(number_or_null(k.upper_95));
            range.push_back({k.tau_lo, k.tau_hi});
            source.push_back(std::string(coefficient_source_name(k.source)));
            notes.push_back(k.note);
        }
        l["upper_95"] = up;
        l["tau_range_s"] = range;
        l["source"] = source;
        l["notes"] = notes;
        l["adev_min"] = c.adev_min ? nlohmann::json{c.adev_min->tau_s, c.adev_min->dev}
                                   : nlohmann::json(nullptr);
        l["taus_used"] = {c.tau_lo, c.tau_hi};
        l["warnings"] = c.warnings;
        const auto& f = lvl.features;
        nlohmann::json tones = nlohmann::json::array();
        for (const auto& t : f.tones) tones.push_back({t.freq_hz, t.amplitude});
        l["features"] = {{"lsb", number_or_null(f.lsb)},
                         {"tones", tones},
                         {"warmup_s", number_or_null(f.warmup_s)},
                         {"lag1_autocorrelation", f.lag1_autocorrelation},
                         {"warnings", f.warnings}};
        levels.push_back(l);
    }
    return levels.dump();
}

bool apply_coefficient_details(const std::string& text, EmdavResult& r) {
    const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_array() || j.size() != r.levels.size()) return false;
    for (const auto& l : j) {
        if (!l.is_object()) return false;
        for (const char* key : {"upper_95", "tau_range_s", "source", "notes"}) {
            const auto it = l.find(key);
            if (it == l.end() || !it->is_array() || it->size() != kAllNoiseTerms.size())
                return false;
        }
    }
    for (std::size_t i = 0; i < r.levels.size(); ++i) {
        const auto& l = j[i];
        auto& c = r.levels[i].coefficients;
        for (NoiseTerm term : kAllNoiseTerms) {
            const std::size_t t = noise_term_index(term);
            auto& k = c[term];
            if (!k.value) k.upper_95 = number(l["upper_95"][t]);
            const auto& range = l["tau_range_s"][t];
            if (range.is_array() && range.size() == 2) {
                k.tau_lo = number(range[0]).value_or(0);
                k.tau_hi = number(range[1]).value_or(0);
            }
            const auto& s = l["source"][t];
            const std::string src = s.is_string() ? s.get<std::string>() : "";
            k.source = src == "fit"        ? CoefficientSource::Fit
                       : src == "read-off" ? CoefficientSource::ReadOff
                                           : CoefficientSource::None;
            const auto& n = l["notes"][t];
            k.note = n.is_string() ? n.get<std::string>() : "";
        }
        if (const auto it = l.find("adev_min");
            it != l.end() && it->is_array() && it->size() == 2) {
            const auto tau = number((*it)[0]), dev = number((*it)[1]);
            if (tau && dev) c.adev_min = CurveMinimum{*tau, *dev};
        }
        if (const auto it = l.find("taus_used");
            it != l.end() && it->is_array() && it->size() == 2) {
            c.tau_lo = number((*it)[0]).value_or(0);
            c.tau_hi = number((*it)[1]).value_or(0);
        }
        if (const auto it = l.find("warnings"); it != l.end()) c.warnings = strings(*it);
        if (const auto it = l.find("features"); it != l.end() && it->is_object()) {
            auto& f = r.levels[i].features;
            if (const auto v = it->find("lsb"); v != it->end()) f.lsb = number(*v);
            if (const auto v = it->find("warmup_s"); v != it->end()) f.warmup_s = number(*v);
            if (const auto v = it->find("lag1_autocorrelation"); v != it->end())
                f.lag1_autocorrelation = number(*v).value_or(0);
            if (const auto v = it->find("warnings"); v != it->end()) f.warnings = strings(*v);
            if (const auto v = it->find("tones"); v != it->end() && v->is_array())
                for (const auto& t : *v)
                    if (t.is_array() && t.size() == 2 && number(t[0]) && number(t[1]))
                        f.tones.push_back({*number(t[0]), *number(t[1])});
        }
    }
    return true;
}

}   // namespace gp::results_detail
