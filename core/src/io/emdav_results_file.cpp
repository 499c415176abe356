#include "gyroprint/io/emdav_results_file.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "io/coefficient_details_json.hpp"
#include "io/hdf5_internal.hpp"

namespace gp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double or_nan(const std::optional<double>& v) { return v ? *v : kNaN; }
std::optional<double> from_nan(double v) {
    return std::isnan(v) ? std::nullopt : std::optional<double>(v);
}

// One L x T matrix from a per-point field; NaN where a level lacks that tau.
std::vector<std::vector<double>> level_matrix(const EmdavResult& r,
                                              double (*field)(const DeviationPoint&)) {
    std::vector<std::vector<double>> m(r.levels.size(), std::vector<double>(r.ms.size(), kNaN));
    for (std::size_t l = 0; l < r.levels.size(); ++l)
        for (const auto& p : r.levels[l].curve)
            for (std::size_t t = 0; t < r.ms.size(); ++t)
                if (r.ms[t] == p.m) m[l][t] = field(p);
    return m;
}

// --- settings JSON (schema gyroprint-analysis-settings, docs/hdf5-layout.md) ---------------

struct NamedRule {
    StopRule rule;
    const char* name;   // gyroprint-cli --stop names
};
constexpr NamedRule kStopRules[] = {
    {StopRule::SdWithImfCondition, "sd-imf"}, {StopRule::Sd, "sd"},
    {StopRule::SNumber, "s-number"},          {StopRule::FixedSifts, "fixed"},
    {StopRule::Rilling, "rilling"},           {StopRule::FixedThenImf, "fixed-imf"}};
struct NamedMethod {
    EmdMethod method;
    const char* name;
};
constexpr NamedMethod kEmdMethods[] = {
    {EmdMethod::Emd, "emd"}, {EmdMethod::Eemd, "eemd"}, {EmdMethod::Ceemdan, "ceemdan"}};

// Typed access to one key of a settings object; InputError naming the key otherwise.
class SettingsReader {
public:
    SettingsReader(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {}
    const nlohmann::json& at(const char* key, const char* path) const {
        auto it = j_.find(key);
        if (it == j_.end()) fail(path, "missing");
        return *it;
    }
    double number(const char* key, const char* path, double lo, double hi) const {
        const auto& v = at(key, path);
        if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi))
            fail(path, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + v.dump());
        return v.get<double>();
    }
    long long integer(const char* key, const char* path, long long lo, long long hi) const {
        const auto& v = at(key, path);
        if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
            fail(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], got " + v.dump());
        return v.get<long long>();
    }
    std::string text(const char* key, const char* path) const {
        const auto& v = at(key, path);
        if (!v.is_string()) fail(path, "expected a string, got " + v.dump());
        return v.get<std::string>();
    }
    bool boolean(const char* key, const char* path) const {
        const auto& v = at(key, path);
        if (!v.is_boolean()) fail(path, "expected true or false, got " + v.dump());
        return v.get<bool>();
    }
    SettingsReader object(const char* key, const char* path) const {
        const auto& v = at(key, path);
        if (!v.is_object()) fail(path, "expected an object, got " + v.dump());
        return SettingsReader(v, where_);
    }
    [[noreturn]] void fail(const char* path, const std::string& what) const {
        throw InputError(where_, std::string("settings key \"") + path + "\": " + what);
    }

private:
    static std::string fmt(double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", v);
        return b;
    }
    const nlohmann::json& j_;
    std::string where_;
};

}   // namespace

std::string results_settings_json(const ResultsSettings& rs) {
    const EmdavSettings& s = rs.analysis;
    const char* rule = "fixed-imf";
    for (const auto& r : kStopRules)
        if (r.rule == s.emd.rule) rule = r.name;
    const char* method = "emd";
    for (const auto& m : kEmdMethods)
        if (m.method == s.method) method = m.name;
    nlohmann::ordered_json j;
    j["schema"] = kResultsSettingsSchema;
    j["version"] = kResultsSettingsVersion;
    j["written_by"] = rs.written_by;
    j["estimator"] = std::string(estimator_name(s.estimator));
    j["tau_grid"] = tau_grid_text(s.taus);
    j["coefficient_method"] = std::string(noise_method_name(s.noise_method));
    j["decomposition"] = method;
    j["emd"] = {{"stop_rule", rule},
                {"sd_threshold", s.emd.sd_threshold},
                {"s_number", s.emd.s_number},
                {"fixed_sifts", s.emd.fixed_sifts},
                {"rilling_theta1", s.emd.rilling_theta1},
                {"rilling_theta2", s.emd.rilling_theta2},
                {"rilling_alpha", s.emd.rilling_alpha},
                {"max_sifts", s.emd.max_sifts},
                {"max_imfs", s.emd.max_imfs},
                {"spline", s.emd.spline == SplineKind::NotAKnot ? "not-a-knot" : "natural"},
                {"local_refinement", s.emd.local_refinement}};
    j["ensemble"] = {{"trials", s.ensemble.trials},
                     {"noise_amplitude", s.ensemble.noise_amplitude},
                     {"seed", s.ensemble.seed}};
    j["keep_imfs"] = s.keep_imfs;
    j["coefficient_tau_min_s"] = s.tau_min_s;
    j["coefficient_tau_max_s"] = s.tau_max_s;
    j["description"] = rs.description;
    return j.dump();
}

std::optional<ResultsSettings> parse_results_settings_json(const std::string& text,
                                                           const std::string& where) {
    const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) return std::nullopt;
    auto schema = j.find("schema");
    if (schema == j.end() || !schema->is_string() ||
        schema->get<std::string>() != kResultsSettingsSchema)
        return std::nullopt;
    const SettingsReader top(j, where);
    const long long version = top.integer("version", "version", 1, 1000000);
    if (version > kResultsSettingsVersion)
        top.fail("version", "written by a newer Gyroprint (version " + std::to_string(version) +
                                "); this version reads version " +
                                std::to_string(kResultsSettingsVersion));
    ResultsSettings out;
    EmdavSettings& s = out.analysis;
    out.written_by = top.text("written_by", "written_by");
    out.description = top.text("description", "description");
    const std::string est = top.text("estimator", "estimator");
    if (auto e = parse_estimator(est))
        s.estimator = *e;
    else
        top.fail("estimator", "unknown estimator \"" + est +
                                  "\" (adev, oadev, mdev, tdev, hdev, ohdev, totdev)");
    try {
        s.taus = parse_tau_grid(top.text("tau_grid", "tau_grid"));
    } catch (const SettingsError& e) { top.fail("tau_grid", e.what()); }
    const std::string cm = top.text("coefficient_method", "coefficient_method");
    if (auto m = parse_noise_method(cm))
        s.noise_method = *m;
    else
        top.fail("coefficient_method", "expected \"fit\" or \"slope\", got \"" + cm + "\"");
    const std::string dm = top.text("decomposition", "decomposition");
    bool known = false;
    for (const auto& m : kEmdMethods)
        if (dm == m.name) {
            s.method = m.method;
            known = true;
        }
    if (!known) top.fail("decomposition", "expected emd, eemd or ceemdan, got \"" + dm + "\"");

    const SettingsReader emd = top.object("emd", "emd");
    const std::string rule = emd.text("stop_rule", "emd.stop_rule");
    known = false;
    for (const auto& r : kStopRules)
        if (rule == r.name) {
            s.emd.rule = r.rule;
            known = true;
        }
    if (!known)
        emd.fail(
            "emd.stop_rule",
            "expected fixed-imf, sd-imf, sd, s-number, fixed or rilling, got \"" + rule + "\"");
    s.emd.sd_threshold = emd.number("sd_threshold", "emd.sd_threshold", 0, 1e6);
    s.emd.s_number = int(emd.integer("s_number", "emd.s_number", 1, 1000000));
    s.emd.fixed_sifts = int(emd.integer("fixed_sifts", "emd.fixed_sifts", 1, 1000000));
    s.emd.rilling_theta1 = emd.number("rilling_theta1", "emd.rilling_theta1", 0, 1e6);
    s.emd.rilling_theta2 = emd.number("rilling_theta2", "emd.rilling_theta2", 0, 1e6);
    s.emd.rilling_alpha = emd.number("rilling_alpha", "emd.rilling_alpha", 0, 1);
    s.emd.max_sifts = int(emd.integer("max_sifts", "emd.max_sifts", 1, 1000000));
    s.emd.max_imfs = int(emd.integer("max_imfs", "emd.max_imfs", 0, 1000000));
    const std::string spline = emd.text("spline", "emd.spline");
    if (spline != "natural" && spline != "not-a-knot")
        emd.fail("emd.spline", "expected natural or not-a-knot, got \"" + spline + "\"");
    s.emd.spline = spline == "natural" ? SplineKind::Natural : SplineKind::NotAKnot;
    s.emd.local_refinement = emd.boolean("local_refinement", "emd.local_refinement");

    const SettingsReader ens = top.object("ensemble", "ensemble");
    s.ensemble.trials = int(ens.integer("trials", "ensemble.trials", 1, 1000000));
    s.ensemble.noise_amplitude = ens.number("noise_amplitude", "ensemble.noise_amplitude", 0, 1e6);
    const auto& seed = ens.at("seed", "ensemble.seed");
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
        ens.fail("ensemble.seed", "expected a non-negative integer, got " + seed.dump());
    s.ensemble.seed = seed.get<std::uint64_t>();
    s.keep_imfs = top.boolean("keep_imfs", "keep_imfs");
    // Optional (files written before the coefficients' tau limits existed: automatic).
    if (j.contains("coefficient_tau_min_s"))
        s.tau_min_s = top.number("coefficient_tau_min_s", "coefficient_tau_min_s", 0, 1e12);
    if (j.contains("coefficient_tau_max_s"))
        s.tau_max_s = top.number("coefficient_tau_max_s", "coefficient_tau_max_s", 0, 1e12);
    return out;
}

void write_emdav_results(const std::string& path, const EmdavResult& r, const ResultsProvenance& p,
                         const Progress* progress) {
    check_cancel(progress);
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
        h.attribute("/results", "coefficient_details", results_detail::coefficient_details_json(r));

        h.vector("/results/taus", r.taus);
        std::vector<double> ms(r.ms.begin(), r.ms.end());
        h.vector("/results/ms", ms);
        h.matrix("/results/adev", level_matrix(r, [](const DeviationPoint& q) { return q.dev; }));
        h.matrix("/results/adev_lower",
                 level_matrix(r, [](const DeviationPoint& q) { return q.dev_lo; }));
        h.matrix("/results/adev_upper",
                 level_matrix(r, [](const DeviationPoint& q) { return q.dev_hi; }));
        h.matrix("/results/edf", level_matrix(r, [](const DeviationPoint& q) { return q.edf; }));
        h.matrix("/results/alpha",
                 level_matrix(r, [](const DeviationPoint& q) { return double(q.alpha); }));
        h.matrix("/results/n_terms",
                 level_matrix(r, [](const DeviationPoint& q) { return double(q.n); }));
        h.attribute("/results/adev", "units", std::string(unit_name(r.unit)));

        std::vector<double> freq, var, ridge;
        std::vector<std::vector<double>> value, sigma, tau;
        for (const auto& lvl : r.levels) {
            freq.push_back(lvl.mean_freq_hz);
            var.push_back(lvl.variance);
            ridge.push_back(or_nan(lvl.ridge_tau_s));
            std::vector<double> v(kNoiseTerms), s(kNoiseTerms), t(kNoiseTerms);
            for (NoiseTerm term : kAllNoiseTerms) {
                const std::size_t i = noise_term_index(term);
                const auto& c = lvl.coefficients[term];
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
        h.attribute("/results/coefficients", "columns",
                    std::vector<std::string>{"Q", "N", "B", "K", "R"});
        h.attribute("/results/coefficients", "units",
                    std::vector<std::string>{"rad", "rad/s^0.5", "rad/s", "rad/s^1.5", "rad/s^2"});
        h.attribute("/results/coefficients", "method",
                    r.levels.empty() || r.levels[0].coefficients.method == NoiseMethod::Fit
                        ? "fit"
                        : "slope");

        const auto& d = r.decomposition;
        std::vector<std::vector<double>> info;
        for (const auto& i : d.info)
            info.push_back({double(i.sifts), i.hit_sift_cap ? 1.0 : 0.0, double(i.extrema),
                            double(i.zero_crossings)});
        if (!info.empty()) {
            h.matrix("/results/imf_info", info);
            h.attribute(
                "/results/imf_info", "columns",
                std::vector<std::string>{"sifts", "hit_sift_cap", "extrema", "zero_crossings"});
        }
        check_cancel(progress);   // the IMFs are nearly all of the file
        if (!d.imfs.empty()) h.matrix("/results/imfs", d.imfs);
        if (!d.residue.empty()) h.vector("/results/residue", d.residue);
        check_cancel(progress);   // throwing here removes the temporary file: no rename
    });
}

namespace {

using h5sandbox::Query;

// Everything read_emdav_results reads, asked of libhdf5 in one batch (one helper run).
const std::vector<Query>& results_queries() {
    static const std::vector<Query> q = [] {
        std::vector<Query> v{{Query::kStringAttr, "/gyroprint", "kind"},
                             {Query::kNumberAttr, "/gyroprint", "format_version"}};
        for (const char* a : {"source", "label", "channel", "settings", "units",
                              "recommendation_criterion", "emd_settings", "coefficient_details"})
            v.push_back({Query::kStringAttr, "/results", a});
        for (const char* a : {"sample_rate_hz", "recommended_level", "elapsed_s", "hit_imf_cap"})
            v.push_back({Query::kNumberAttr, "/results", a});
        v.push_back({Query::kStringAttr, "/results/coefficients", "method"});
        for (const char* d : {"/results/taus", "/results/ms", "/results/mean_freq_hz",
                              "/results/variance", "/results/ridge_tau_s", "/results/residue"})
            v.push_back({Query::kVector, d, {}});
        for (const char* d : {"/results/adev", "/results/adev_lower", "/results/adev_upper",
                              "/results/edf", "/results/alpha", "/results/n_terms",
                              "/results/coefficients", "/results/coefficients_sigma",
                              "/results/coefficients_tau_s", "/results/imf_info", "/results/imfs"})
            v.push_back({Query::kMatrix, d, {}});
        return v;
    }();
    return q;
}

constexpr double kMaxCount = 9007199254740992.0;   // 2^53: every whole double below is exact
constexpr double kMaxInt = 2147483647.0;
constexpr const char* kNoSuchDataset =
    "no such dataset in the file";   // hdf5_read_primitives.cpp open_numeric

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

// A stored count or index as a whole number in [lo, hi]; a corrupt file's NaN or 1e300 is an
// InputError (casting it to an integer would be undefined behaviour).
double whole(double v, double lo, double hi, const std::string& where, const char* what) {
    if (!(v >= lo && v <= hi) || v != std::floor(v))
        throw InputError(where, std::string("expected ") + what + ", found " + fmt(v));
    return v;
}

// The answers, handed out as the in-process readers would: a value, nullopt for a missing
// attribute, or the InputError of that read, thrown when (and only if) it is asked for.
class ResultsFile {
public:
    explicit ResultsFile(std::vector<h5sandbox::Answer> a) : a_(std::move(a)) {}
    std::optional<std::string> string_attribute(const char* object, const char* name) const {
        const auto& a = get(Query::kStringAttr, object, name);
        return a.present ? std::optional<std::string>(a.text) : std::nullopt;
    }
    std::optional<double> number_attribute(const char* object, const char* name) const {
        const auto& a = get(Query::kNumberAttr, object, name);
        return a.present ? std::optional<double>(a.number) : std::nullopt;
    }
    std::vector<double> vector(const char* dataset) const {
        return get(Query::kVector, dataset, "").data;
    }
    std::vector<std::vector<double>> matrix(const char* dataset) const {
        return h5sandbox::rows_of(get(Query::kMatrix, dataset, ""));
    }

private:
    const h5sandbox::Answer& get(Query::Kind k, const char* object, const char* name) const {
        const auto& q = results_queries();
        for (std::size_t i = 0; i < q.size() && i < a_.size(); ++i)
            if (q[i].kind == k && q[i].object == object && q[i].name == name) {
                if (a_[i].failed) throw InputError(a_[i].error_where, a_[i].error_detail);
                return a_[i];
            }
        throw std::logic_error(std::string("read_emdav_results: ") + object + " " + name +
                               " is not in results_queries()");
    }
    std::vector<h5sandbox::Answer> a_;
};

SavedResults parse_results(const std::string& path, const ResultsFile& f) {
    auto kind = f.string_attribute("/gyroprint", "kind");
    if (!kind || *kind != "results")
        throw InputError(path,
                         "not a Gyroprint results file (expected /gyroprint@kind = \"results\")");
    const auto version = f.number_attribute("/gyroprint", "format_version");
    if (!version)
        throw InputError(path + ": /gyroprint", "missing attribute format_version (expected " +
                                                    std::to_string(kHdf5FormatVersion) + ")");
    if (*version != double(kHdf5FormatVersion))
        throw InputError(
            path + ": /gyroprint",
            "format_version " + fmt(*version) +
                " is not supported: this version reads format_version " +
                std::to_string(kHdf5FormatVersion) +
                (*version > double(kHdf5FormatVersion) ? " (written by a newer Gyroprint)" : ""));
    SavedResults out;
    EmdavResult& r = out.result;
    auto str = [&](const char* name) { return f.string_attribute("/results", name).value_or(""); };
    out.provenance = {str("source"), str("label"), str("channel"), str("settings")};
    try {
        out.settings =
            parse_results_settings_json(out.provenance.settings_json, path + ": /results@settings");
        if (!out.settings)
            out.settings_problem = path + ": /results@settings is not " + kResultsSettingsSchema +
                                   " JSON (a file of an older Gyroprint): \"" +
                                   out.provenance.settings_json + "\"";
    } catch (const InputError& e) { out.settings_problem = e.what(); }
    auto rate = f.number_attribute("/results", "sample_rate_hz");
    if (!rate || !(*rate > 0) || !std::isfinite(*rate))
        throw InputError(path + ": /results", "missing or invalid attribute sample_rate_hz");
    r.sample_rate_hz = *rate;
    // Every deviation is in this unit: a guess would scale them all silently.
    const auto unit = parse_rate_unit(str("units"));
    if (!unit)
        throw InputError(path + ": /results",
                         "attribute units \"" + str("units") +
                             "\" is missing or unknown (expected deg/s, rad/s or deg/h)");
    r.unit = *unit;
    r.recommended_level =
        int(whole(f.number_attribute("/results", "recommended_level").value_or(0), -1, 1e6,
                  path + ": /results", "attribute recommended_level: a level number"));
    r.recommendation_criterion = str("recommendation_criterion");
    r.elapsed_s = f.number_attribute("/results", "elapsed_s").value_or(0);

    r.taus = f.vector("/results/taus");
    for (std::size_t i = 0; i < r.taus.size(); ++i) {
        const double t = r.taus[i];
        if (!(t > 0) || !std::isfinite(t))
            throw InputError(path + ": dataset /results/taus",
                             "expected positive taus in seconds, found " + fmt(t));
        if (i > 0 && !(t > r.taus[i - 1]))
            throw InputError(path + ": dataset /results/taus",
                             "expected increasing taus, found " + fmt(t) + " after " +
                                 fmt(r.taus[i - 1]) + " at index " + std::to_string(i));
    }
    for (double m : f.vector("/results/ms"))
        r.ms.push_back(std::size_t(whole(m, 1, kMaxCount, path + ": dataset /results/ms",
                                         "averaging factors m (whole numbers >= 1)")));
    if (r.ms.size() != r.taus.size())
        throw InputError(path + ": dataset /results/ms", "length differs from /results/taus");
    // Read in this order (the first fault met is the one reported).
    using Matrix = std::vector<std::vector<double>>;
    constexpr const char* kPerTau[] = {"adev", "adev_lower", "adev_upper",
                                       "edf",  "alpha",      "n_terms"};
    constexpr const char* kPerLevel[] = {"mean_freq_hz", "variance", "ridge_tau_s"};
    constexpr const char* kPerCoefficient[] = {"coefficients", "coefficients_sigma",
                                               "coefficients_tau_s"};
    const auto dataset = [](const char* name) { return std::string("/results/") + name; };
    Matrix tau_m[6], coef_m[3];
    std::vector<double> level_v[3];
    for (int i = 0; i < 6; ++i) tau_m[i] = f.matrix(dataset(kPerTau[i]).c_str());
    for (int i = 0; i < 3; ++i) level_v[i] = f.vector(dataset(kPerLevel[i]).c_str());
    for (int i = 0; i < 3; ++i) coef_m[i] = f.matrix(dataset(kPerCoefficient[i]).c_str());
    const auto& [adev, lo, hi, edf, alpha, nterms] = tau_m;
    const auto& [freq, var, ridge] = level_v;
    const auto& [value, sigma, ctau] = coef_m;
    const std::size_t L = adev.size();
    for (const Matrix* m : {&lo, &hi, &edf, &alpha, &nterms, &value, &sigma, &ctau})
        if (m->size() != L)
            throw InputError(path + ": /results", "matrices disagree on the number of levels");
    if (freq.size() != L || var.size() != L || ridge.size() != L)
        throw InputError(path + ": /results", "per-level vectors disagree on the number of levels");
    const auto method = f.string_attribute("/results/coefficients", "method").value_or("fit");

    for (std::size_t l = 0; l < L; ++l) {
        for (int i = 0; i < 6; ++i)
            if (tau_m[i][l].size() != r.ms.size())
                throw InputError(path + ": dataset " + dataset(kPerTau[i]),
                                 "row length differs from /results/taus");
        for (int i = 0; i < 3; ++i)
            if (coef_m[i][l].size() != kAllNoiseTerms.size())
                throw InputError(path + ": dataset " + dataset(kPerCoefficient[i]),
                                 "expected 5 columns (Q,N,B,K,R)");
        LevelResult lvl;
        lvl.level = int(l);
        lvl.mean_freq_hz = freq[l];
        lvl.variance = var[l];
        lvl.ridge_tau_s = from_nan(ridge[l]);
        for (std::size_t t = 0; t < r.ms.size(); ++t) {
            if (std::isnan(adev[l][t])) continue;   // a tau this level cannot reach
            if (!(adev[l][t] > 0) || !std::isfinite(adev[l][t]))
                throw InputError(path + ": dataset /results/adev",
                                 "expected positive finite deviations (or NaN), found " +
                                     fmt(adev[l][t]) + " at level " + std::to_string(l) + ", tau " +
                                     fmt(r.taus[t]) + " s");
            DeviationPoint p;
            p.tau = r.taus[t];
            p.m = r.ms[t];
            p.n = std::size_t(whole(nterms[l][t], 0, kMaxCount, path + ": dataset /results/n_terms",
                                    "numbers of terms (whole numbers >= 0)"));
            p.dev = adev[l][t];
            p.dev_lo = lo[l][t];
            p.dev_hi = hi[l][t];
            p.edf = edf[l][t];
            p.alpha = int(whole(alpha[l][t], -4, 4, path + ": dataset /results/alpha",
                                "noise exponents alpha (whole numbers -4 .. 4)"));
            lvl.curve.push_back(p);
        }
        lvl.coefficients.method = method == "slope" ? NoiseMethod::Slope : NoiseMethod::Fit;
        for (NoiseTerm term : kAllNoiseTerms) {
            const std::size_t i = noise_term_index(term);
            auto& c = lvl.coefficients[term];
            c.value = from_nan(value[l][i]);
            c.sigma = from_nan(sigma[l][i]);
            c.tau_s = ctau[l][i];
        }
        r.levels.push_back(std::move(lvl));
    }

    auto& d = r.decomposition;
    d.settings_description = str("emd_settings");
    d.hit_imf_cap = f.number_attribute("/results", "hit_imf_cap").value_or(0) != 0;
    if (L > 1) {
        auto info = f.matrix("/results/imf_info");
        if (info.size() != L - 1)
            throw InputError(path + ": dataset /results/imf_info",
                             "holds " + std::to_string(info.size()) +
                                 " IMFs, but /results/adev has " + std::to_string(L) +
                                 " levels (expected one IMF per level after level 0)");
        for (const auto& row : info) {
            if (row.size() != 4)
                throw InputError(path + ": dataset /results/imf_info", "expected 4 columns");
            const std::string w = path + ": dataset /results/imf_info";
            const char* what = "counts (whole numbers >= 0)";
            d.info.push_back({int(whole(row[0], 0, kMaxInt, w, what)), row[1] != 0,
                              int(whole(row[2], 0, kMaxInt, w, what)),
                              int(whole(row[3], 0, kMaxInt, w, what))});
        }
    }
    // IMFs and residue are optional (results written without keep_imfs), but only when they are
    // not in the file at all: a corrupt one is an error, not a silently empty decomposition.
    auto optional = [](auto read) {
        try {
            return read();
        } catch (const InputError& e) {
            if (e.detail() != kNoSuchDataset) throw;
            return decltype(read()){};
        }
    };
    // Bounds, ranges, notes and features (absent in files of an older Gyroprint).
    if (const auto details = f.string_attribute("/results", "coefficient_details"))
        if (!results_detail::apply_coefficient_details(*details, r))
            throw InputError(path + ": /results@coefficient_details",
                             "expected one JSON object per level");
    d.residue = optional([&] { return f.vector("/results/residue"); });
    if (!d.info.empty()) d.imfs = optional([&] { return f.matrix("/results/imfs"); });
    // Kept IMFs rebuild the original signal as their sum plus the residue: without a residue of
    // their length that sum would silently lack the bias and the slowest trend.
    if (!d.imfs.empty()) {
        if (d.imfs.size() != L - 1)
            throw InputError(path + ": dataset /results/imfs",
                             "holds " + std::to_string(d.imfs.size()) +
                                 " IMFs, but /results/adev has " + std::to_string(L) +
                                 " levels (expected " + std::to_string(L - 1) + ")");
        if (d.residue.empty())
            throw InputError(path + ": dataset /results/residue",
                             "missing, but the file keeps the IMFs (the original signal is their "
                             "sum plus the residue)");
        if (d.residue.size() != d.imfs.front().size())
            throw InputError(path + ": dataset /results/residue",
                             "holds " + std::to_string(d.residue.size()) +
                                 " samples, but each IMF of /results/imfs holds " +
                                 std::to_string(d.imfs.front().size()));
    }
    return out;
}

}   // namespace

// libhdf5 runs in the helper process (hdf5_sandbox.cpp): a results file that crashes it is an
// InputError naming the file and the step, not a crash of the GUI that reopens it.
SavedResults read_emdav_results(const std::string& path, const Progress* progress) {
    return parse_results(path,
                         ResultsFile(h5sandbox::run_queries(path, results_queries(), progress)));
}

SavedResults h5sandbox::read_emdav_results_in_process(const std::string& path) {
    return parse_results(path, ResultsFile(queries_in_process(path, results_queries())));
}

}   // namespace gp
