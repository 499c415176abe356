#include "imu_noise_summary.hpp"

#include <cmath>
#include <cstdio>

namespace gp::detail {
namespace {

std::optional<double> finite(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? v : std::nullopt;
}

}   // namespace

std::string join_names(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

std::string number_or_nan(const std::optional<double>& v) {
    if (!finite(v)) return ".nan";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6e", *v);
    return buf;
}

SensorNoise summarise_sensor(const std::vector<KalibrAxis>& axes, const std::vector<bool>& skip,
                             const std::string& skip_note, double scale) {
    SensorNoise s;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const auto& a = axes[i];
        if (skip[i]) {
            if (!skip_note.empty()) s.per_axis += "#   " + a.name + ": " + skip_note + "\n";
            s.skipped.push_back(a.name);
            continue;
        }
        if (!a.coefficients) {
            s.per_axis += "#   " + a.name + ": not analysed\n";
            continue;
        }
        s.analysed.push_back(a.name);
        auto an = finite(a.coefficients->N.value), ak = finite(a.coefficients->K.value);
        if (an) *an *= scale;
        if (ak) *ak *= scale;
        if (an && (!s.n || *an > *s.n)) s.n = an, s.n_axis = a.name;
        if (ak && (!s.k || *ak > *s.k)) s.k = ak, s.k_axis = a.name;
        (an ? s.with_n : s.no_n).push_back(a.name);
        (ak ? s.with_k : s.no_k).push_back(a.name);
        s.per_axis += "#   " + a.name + ": noise density " + number_or_nan(an) + ", random walk " +
                      number_or_nan(ak) + "\n";
    }
    return s;
}

std::string field_comments(const SensorNoise& s, const std::string& density_key,
                           const std::string& walk_key) {
    auto of = [&](const std::vector<std::string>& with) {
        return with.size() > 1         ? " (the largest of " + join_names(with) + ")"
               : s.analysed.size() > 1 ? std::string(" (the only axis with a value)")
                                       : std::string();
    };
    std::string c;
    if (s.n) c += "# " + density_key + " is the value of " + s.n_axis + of(s.with_n) + "\n";
    if (s.k) c += "# " + walk_key + " is the value of " + s.k_axis + of(s.with_k) + "\n";
    if (s.n && !s.no_n.empty())
        c += "# no noise density (N not observable) on: " + join_names(s.no_n) + "\n";
    if (s.k && !s.no_k.empty())
        c += "# no random walk (K not observable) on: " + join_names(s.no_k) + "\n";
    if (!s.n)
        c += "# " + density_key + " is not observable in this recording (no -1/2 slope region on " +
             join_names(s.no_n) + "): .nan must be replaced, e.g. from the datasheet\n";
    if (!s.k)
        c += "# " + walk_key + " is not observable in this recording (no +1/2 slope region on " +
             join_names(s.no_k) + "): record longer, or replace .nan, e.g. from the datasheet\n";
    return c;
}

}   // namespace gp::detail
