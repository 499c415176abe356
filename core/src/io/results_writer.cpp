#include "gyroprint/io/results_writer.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "gyroprint/io/atomic_write.hpp"

namespace gp {

void append_number(std::string& s, double v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec == std::errc()) s.append(buf, end);
}

namespace {

void append_optional(std::string& s, const std::optional<double>& v, double (*conv)(double)) {
    if (v && std::isfinite(*v)) append_number(s, conv(*v));
}

nlohmann::json maybe(const std::optional<double>& v, double (*conv)(double)) {
    if (v && std::isfinite(*v)) return conv(*v);
    return nullptr;
}

double identity(double v) { return v; }

}   // namespace

void write_text_atomically(const std::string& path, const std::string& text) {
    write_file_atomically(
        path, [&](std::ostream& out) { out.write(text.data(), std::streamsize(text.size())); });
}

std::string deviation_csv(const std::vector<DeviationPoint>& curve, bool with_ci) {
    std::string s = with_ci ? "tau_s,m,n,dev,dev_lo,dev_hi,edf,alpha\n" : "tau_s,m,n,dev\n";
    for (const auto& p : curve) {
        append_number(s, p.tau);
        s += ',' + std::to_string(p.m) + ',' + std::to_string(p.n) + ',';
        append_number(s, p.dev);
        if (with_ci) {
            s += ',';
            append_number(s, p.dev_lo);
            s += ',';
            append_number(s, p.dev_hi);
            s += ',';
            append_number(s, p.edf);
            s += ',' + std::to_string(p.alpha);
        }
        s += '\n';
    }
    return s;
}

namespace {

nlohmann::json noise_object(const NoiseCoefficients& c, RateUnit unit) {
    nlohmann::json j, sigma, upper, range, source, notes;
    for (NoiseTerm t : kAllNoiseTerms) {
        const std::string key(ieee_key(t));
        const IeeeConversion conv = ieee_conversion(t);
        const Coefficient& k = c[t];
        j[key] = maybe(k.value, conv);
        sigma[key] = maybe(k.sigma, conv);
        upper[key] = k.value ? nlohmann::json(nullptr) : maybe(k.upper_95, conv);
        range[key] =
            k.tau_hi > 0 ? nlohmann::json::array({k.tau_lo, k.tau_hi}) : nlohmann::json(nullptr);
        source[key] = std::string(coefficient_source_name(k.source));
        notes[key] = k.note;
    }
    j["method"] = c.method == NoiseMethod::Fit ? "fit" : "slope";
    j["sigma"] = sigma;
    j["upper_95"] = upper;
    j["tau_range_s"] = range;
    j["source"] = source;
    j["notes"] = notes;
    j["fit_tau_range_s"] =
        c.tau_hi > 0 ? nlohmann::json::array({c.tau_lo, c.tau_hi}) : nlohmann::json(nullptr);
    const double k = to_rad_per_s(unit);
    j["units"] = std::string(unit_name(unit));
    if (c.adev_min)
        j["adev_min"] = {{"tau_s", c.adev_min->tau_s},
                         {"dev", c.adev_min->dev / k},
                         {"dev_deg_per_h", IeeeUnits::B_deg_per_h(c.adev_min->dev)}};
    else
        j["adev_min"] = nullptr;
    nlohmann::json si;
    si["Q_rad"] = maybe(c.Q.value, identity);
    si["N_rad_per_sqrt_s"] = maybe(c.N.value, identity);
    si["B_rad_per_s"] = maybe(c.B.value, identity);
    si["K_rad_per_s_per_sqrt_s"] = maybe(c.K.value, identity);
    si["R_rad_per_s2"] = maybe(c.R.value, identity);
    j["si"] = si;
    j["warnings"] = c.warnings;
    return j;
}

}   // namespace

std::string noise_json(const NoiseCoefficients& c, RateUnit unit, int indent) {
    return noise_object(c, unit).dump(indent) + "\n";
}

std::string noise_json(const SeriesNoise& s, RateUnit unit, double sample_rate_hz, int indent) {
    nlohmann::json j = noise_object(s.coefficients, unit);
    nlohmann::json tones = nlohmann::json::array();
    for (const auto& t : s.features.tones)
        tones.push_back({{"freq_hz", t.freq_hz}, {"amplitude", t.amplitude}});
    j["tones"] = tones;
    j["lsb"] = s.features.lsb ? nlohmann::json(*s.features.lsb) : nlohmann::json(nullptr);
    j["lsb_Q_arcsec"] = s.features.lsb
                            ? nlohmann::json(IeeeUnits::Q_arcsec(quantization_from_lsb(
                                  *s.features.lsb * to_rad_per_s(unit), 1.0 / sample_rate_hz)))
                            : nlohmann::json(nullptr);
    j["warmup_s"] =
        s.features.warmup_s ? nlohmann::json(*s.features.warmup_s) : nlohmann::json(nullptr);
    j["lag1_autocorrelation"] = s.features.lag1_autocorrelation;
    auto w = s.coefficients.warnings;
    for (const auto& f : s.features.warnings) w.push_back(f);
    j["warnings"] = w;
    return j.dump(indent) + "\n";
}

void write_imfs_csv(const std::string& path, const Decomposition& d, const Progress* progress) {
    write_file_atomically(path, [&](std::ostream& out) { write_imfs_csv(out, d, progress); });
}

void write_imfs_csv(std::ostream& out, const Decomposition& d, const Progress* progress) {
    std::string line;
    for (std::size_t k = 0; k < d.imfs.size(); ++k) line += "imf" + std::to_string(k + 1) + ",";
    line += "residue\n";
    out << line;
    for (std::size_t i = 0; i < d.residue.size(); ++i) {
        if (progress && i % 8192 == 0) {
            progress->check();
            progress->update("writing IMFs", double(i) / double(d.residue.size()));
        }
        line.clear();
        for (const auto& imf : d.imfs) {
            append_number(line, imf[i]);
            line += ',';
        }
        append_number(line, d.residue[i]);
        line += '\n';
        out << line;
    }
}

std::string av_matrix_csv(const EmdavResult& r) {
    std::string s = "level,tau_s,m,n,avar,adev\n";
    for (const auto& lvl : r.levels) {
        for (const auto& p : lvl.curve) {
            s += std::to_string(lvl.level) + ',';
            append_number(s, p.tau);
            s += ',' + std::to_string(p.m) + ',' + std::to_string(p.n) + ',';
            append_number(s, p.dev * p.dev);
            s += ',';
            append_number(s, p.dev);
            s += '\n';
        }
    }
    return s;
}

std::string level_coefficients_csv(const EmdavResult& r) {
    std::string s =
        "level,mean_freq_hz,Q_arcsec,N_deg_per_sqrt_h,B_deg_per_h,K_deg_per_h_per_sqrt_h,R_deg_per_"
        "h2\n";
    for (const auto& lvl : r.levels) {
        const auto& c = lvl.coefficients;
        s += std::to_string(lvl.level) + ',';
        append_number(s, lvl.mean_freq_hz);
        for (NoiseTerm t : kAllNoiseTerms) {
            s += ',';
            append_optional(s, c[t].value, ieee_conversion(t));
        }
        s += '\n';
    }
    return s;
}

std::string emdav_summary_json(const EmdavResult& r, const std::string& source,
                               const std::string& settings_description) {
    nlohmann::json j;
    j["source"] = source;
    j["sample_rate_hz"] = r.sample_rate_hz;
    j["units"] = std::string(unit_name(r.unit));
    std::string avar_units = "(";
    avar_units += unit_name(r.unit);
    avar_units += ")^2";
    j["avar_units"] = avar_units;
    j["samples"] = r.decomposition.residue.size();
    j["settings"] = settings_description;
    j["imf_count"] = r.decomposition.imf_count();
    j["hit_imf_cap"] = r.decomposition.hit_imf_cap;
    j["recommended_level"] = r.recommended_level;
    j["recommendation_criterion"] = r.recommendation_criterion;
    j["elapsed_s"] = r.elapsed_s;
    j["taus_s"] = r.taus;
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& lvl : r.levels) {
        // Level 0 carries the recording's features too: the same object as `noise` prints.
        const nlohmann::json l0 =
            lvl.level == 0
                ? nlohmann::json::parse(noise_json(SeriesNoise{{}, lvl.coefficients, lvl.features},
                                                   r.unit, r.sample_rate_hz, -1))
                : nlohmann::json::parse(noise_json(lvl.coefficients, r.unit, -1));
        nlohmann::json l = l0;
        l["level"] = lvl.level;
        l["mean_freq_hz"] = lvl.mean_freq_hz;
        l["variance"] = lvl.variance;
        l["ridge_tau_s"] =
            lvl.ridge_tau_s ? nlohmann::json(*lvl.ridge_tau_s) : nlohmann::json(nullptr);
        if (lvl.level >= 1 && std::size_t(lvl.level) <= r.decomposition.info.size()) {
            const auto& info = r.decomposition.info[std::size_t(lvl.level - 1)];
            l["sifts"] = info.sifts;
            l["hit_sift_cap"] = info.hit_sift_cap;
            l["extrema"] = info.extrema;
            l["zero_crossings"] = info.zero_crossings;
        }
        levels.push_back(l);
    }
    j["levels"] = levels;
    return j.dump(2) + "\n";
}

void write_series_csv(const std::string& path, const std::vector<double>& x, double sample_rate_hz,
                      const std::string& header) {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "time [s]," << header << "\n";
        std::string line;
        for (std::size_t i = 0; i < x.size(); ++i) {
            line.clear();
            append_number(line, double(i) / sample_rate_hz);
            line += ',';
            append_number(line, x[i]);
            line += '\n';
            out << line;
        }
    });
}

}   // namespace gp
