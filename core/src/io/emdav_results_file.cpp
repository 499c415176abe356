#include "gyroprint/io/emdav_results_file.hpp"

#include <cmath>
#include <limits>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

namespace gp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Coefficient& coefficient(const NoiseCoefficients& c, int i) {
    switch (i) {
    case 0: return c.Q;
    case 1: return c.N;
    case 2: return c.B;
    case 3: return c.K;
    default: return c.R;
    }
}
Coefficient& coefficient(NoiseCoefficients& c, int i) {
    return const_cast<Coefficient&>(coefficient(static_cast<const NoiseCoefficients&>(c), i));
}

double or_nan(const std::optional<double>& v) { return v ? *v : kNaN; }
std::optional<double> from_nan(double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); }

// One L x T matrix from a per-point field; NaN where a level lacks that tau.
std::vector<std::vector<double>> level_matrix(const EmdavResult& r, double (*field)(const DeviationPoint&)) {
    std::vector<std::vector<double>> m(r.levels.size(), std::vector<double>(r.ms.size(), kNaN));
    for (std::size_t l = 0; l < r.levels.size(); ++l)
        for (const auto& p : r.levels[l].curve)
            for (std::size_t t = 0; t < r.ms.size(); ++t)
                if (r.ms[t] == p.m) m[l][t] = field(p);
    return m;
}

} // namespace

void write_emdav_results(const std::string& path, const EmdavResult& r, const ResultsProvenance& p) {
    write_hdf5_file(path, "results", [&](Hdf5Builder& h) {
        h.group("/results");
        h.attribute("/results", "source", p.source);
        h.attribute("/results", "label", p.label);
        h.attribute("/results", "channel", p.channel);
        h.attribute("/results", "settings", p.settings_json);
        h.attribute("/results", "sample_rate_hz", r.sample_rate_hz);
        h.attribute("/results", "units", std::string(unit_name(r.unit)));
        h.attribute("/results", "recommended_level", r.recommended_level);
        h.attribute("/results", "recommendation_criterion", r.recommendation_criterion);
        h.attribute("/results", "elapsed_s", r.elapsed_s);
        h.attribute("/results", "hit_imf_cap", r.decomposition.hit_imf_cap ? 1 : 0);
        h.attribute("/results", "emd_settings", r.decomposition.settings_description);

        h.vector("/results/taus", r.taus);
        std::vector<double> ms(r.ms.begin(), r.ms.end());
        h.vector("/results/ms", ms);
        h.matrix("/results/adev", level_matrix(r, [](const DeviationPoint& q) { return q.dev; }));
        h.matrix("/results/adev_lower", level_matrix(r, [](const DeviationPoint& q) { return q.dev_lo; }));
        h.matrix("/results/adev_upper", level_matrix(r, [](const DeviationPoint& q) { return q.dev_hi; }));
        h.matrix("/results/edf", level_matrix(r, [](const DeviationPoint& q) { return q.edf; }));
        h.matrix("/results/alpha", level_matrix(r, [](const DeviationPoint& q) { return double(q.alpha); }));
        h.matrix("/results/n_terms", level_matrix(r, [](const DeviationPoint& q) { return double(q.n); }));
        h.attribute("/results/adev", "units", std::string(unit_name(r.unit)));

        std::vector<double> freq, var, ridge;
        std::vector<std::vector<double>> value, sigma, tau;
        for (const auto& lvl : r.levels) {
            freq.push_back(lvl.mean_freq_hz);
            var.push_back(lvl.variance);
            ridge.push_back(or_nan(lvl.ridge_tau_s));
            std::vector<double> v(5), s(5), t(5);
            for (int i = 0; i < 5; ++i) {
                const auto& c = coefficient(lvl.coefficients, i);
                v[i] = or_nan(c.value);
                s[i] = or_nan(c.sigma);
                t[i] = c.tau_s;
            }
            value.push_back(v);
            sigma.push_back(s);
            tau.push_back(t);
        }
        h.vector("/results/mean_freq_hz", freq);
        h.vector("/results/variance", var);
        h.vector("/results/ridge_tau_s", ridge);
        h.matrix("/results/coefficients", value);
        h.matrix("/results/coefficients_sigma", sigma);
        h.matrix("/results/coefficients_tau_s", tau);
        h.attribute("/results/coefficients", "columns", std::vector<std::string>{"Q", "N", "B", "K", "R"});
        h.attribute("/results/coefficients", "units",
                    std::vector<std::string>{"rad", "rad/s^0.5", "rad/s", "rad/s^1.5", "rad/s^2"});
        h.attribute("/results/coefficients", "method",
                    r.levels.empty() || r.levels[0].coefficients.method == NoiseMethod::Fit ? "fit" : "slope");

        const auto& d = r.decomposition;
        std::vector<std::vector<double>> info;
        for (const auto& i : d.info)
            info.push_back({double(i.sifts), i.hit_sift_cap ? 1.0 : 0.0, double(i.extrema), double(i.zero_crossings)});
        if (!info.empty()) {
            h.matrix("/results/imf_info", info);
            h.attribute("/results/imf_info", "columns",
                        std::vector<std::string>{"sifts", "hit_sift_cap", "extrema", "zero_crossings"});
        }
        if (!d.imfs.empty()) h.matrix("/results/imfs", d.imfs);
        if (!d.residue.empty()) h.vector("/results/residue", d.residue);
    });
}

SavedResults read_emdav_results(const std::string& path) {
    auto kind = read_hdf5_string_attribute(path, "/gyroprint", "kind");
    if (!kind || *kind != "results")
        throw InputError(path, "not a Gyroprint results file (expected /gyroprint@kind = \"results\")");
    SavedResults out;
    EmdavResult& r = out.result;
    auto str = [&](const char* name) { return read_hdf5_string_attribute(path, "/results", name).value_or(""); };
    out.provenance = {str("source"), str("label"), str("channel"), str("settings")};
    auto rate = read_hdf5_number_attribute(path, "/results", "sample_rate_hz");
    if (!rate || !(*rate > 0)) throw InputError(path + ": /results", "missing or invalid attribute sample_rate_hz");
    r.sample_rate_hz = *rate;
    r.unit = parse_rate_unit(str("units")).value_or(RateUnit::DegPerSec);
    r.recommended_level = int(read_hdf5_number_attribute(path, "/results", "recommended_level").value_or(0));
    r.recommendation_criterion = str("recommendation_criterion");
    r.elapsed_s = read_hdf5_number_attribute(path, "/results", "elapsed_s").value_or(0);

    r.taus = read_hdf5_vector(path, "/results/taus");
    for (double m : read_hdf5_vector(path, "/results/ms")) r.ms.push_back(std::size_t(m));
    if (r.ms.size() != r.taus.size()) throw InputError(path + ": dataset /results/ms", "length differs from /results/taus");
    auto adev = read_hdf5_matrix(path, "/results/adev");
    auto lo = read_hdf5_matrix(path, "/results/adev_lower");
    auto hi = read_hdf5_matrix(path, "/results/adev_upper");
    auto edf = read_hdf5_matrix(path, "/results/edf");
    auto alpha = read_hdf5_matrix(path, "/results/alpha");
    auto nterms = read_hdf5_matrix(path, "/results/n_terms");
    auto freq = read_hdf5_vector(path, "/results/mean_freq_hz");
    auto var = read_hdf5_vector(path, "/results/variance");
    auto ridge = read_hdf5_vector(path, "/results/ridge_tau_s");
    auto value = read_hdf5_matrix(path, "/results/coefficients");
    auto sigma = read_hdf5_matrix(path, "/results/coefficients_sigma");
    auto ctau = read_hdf5_matrix(path, "/results/coefficients_tau_s");
    const std::size_t L = adev.size();
    for (const auto* m : {&lo, &hi, &edf, &alpha, &nterms, &value, &sigma, &ctau})
        if (m->size() != L) throw InputError(path + ": /results", "matrices disagree on the number of levels");
    if (freq.size() != L || var.size() != L || ridge.size() != L)
        throw InputError(path + ": /results", "per-level vectors disagree on the number of levels");
    const auto method = read_hdf5_string_attribute(path, "/results/coefficients", "method").value_or("fit");

    for (std::size_t l = 0; l < L; ++l) {
        if (adev[l].size() != r.ms.size())
            throw InputError(path + ": dataset /results/adev", "row length differs from /results/taus");
        LevelResult lvl;
        lvl.level = int(l);
        lvl.mean_freq_hz = freq[l];
        lvl.variance = var[l];
        lvl.ridge_tau_s = from_nan(ridge[l]);
        for (std::size_t t = 0; t < r.ms.size(); ++t) {
            if (std::isnan(adev[l][t])) continue;
            DeviationPoint p;
            p.tau = r.taus[t];
            p.m = r.ms[t];
            p.n = std::size_t(nterms[l][t]);
            p.dev = adev[l][t];
            p.dev_lo = lo[l][t];
            p.dev_hi = hi[l][t];
            p.edf = edf[l][t];
            p.alpha = int(alpha[l][t]);
            lvl.curve.push_back(p);
        }
        lvl.coefficients.method = method == "slope" ? NoiseMethod::Slope : NoiseMethod::Fit;
        for (int i = 0; i < 5; ++i) {
            if (value[l].size() != 5) throw InputError(path + ": dataset /results/coefficients", "expected 5 columns (Q,N,B,K,R)");
            auto& c = coefficient(lvl.coefficients, i);
            c.value = from_nan(value[l][std::size_t(i)]);
            c.sigma = from_nan(sigma[l][std::size_t(i)]);
            c.tau_s = ctau[l][std::size_t(i)];
        }
        r.levels.push_back(std::move(lvl));
    }

    auto& d = r.decomposition;
    d.settings_description = str("emd_settings");
    d.hit_imf_cap = read_hdf5_number_attribute(path, "/results", "hit_imf_cap").value_or(0) != 0;
    if (L > 1) {
        auto info = read_hdf5_matrix(path, "/results/imf_info");
        for (const auto& row : info) {
            if (row.size() != 4) throw InputError(path + ": dataset /results/imf_info", "expected 4 columns");
            d.info.push_back({int(row[0]), row[1] != 0, int(row[2]), int(row[3])});
        }
    }
    try {
        d.residue = read_hdf5_vector(path, "/results/residue");
        if (!d.info.empty()) d.imfs = read_hdf5_matrix(path, "/results/imfs");
    } catch (const InputError&) {
        // IMFs and residue are optional: results written without keep_imfs.
        d.imfs.clear();
    }
    return out;
}

} // namespace gp
