// Averaging-factor grids for Allan-family deviations.
#include "gyroprint/allan/tau_grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "common/gcc12_restrict.hpp"
#include "gyroprint/common/error.hpp"

namespace gp {

namespace {

std::string trim_lower(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    std::string t = s.substr(b, e - b);
    for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
}

[[noreturn]] void bad(const std::string& text, const std::string& why) {
    throw SettingsError("invalid tau grid '" + text + "': " + why +
                        " (expected 'octave', 'decade', 'all', 'per-decade:N' or a comma-separated "
                        "list of positive integer averaging factors such as '1,2,4,10')");
}

}   // namespace

TauGridSpec parse_tau_grid(const std::string& text) {
    const std::string t = trim_lower(text);
    TauGridSpec spec;
    if (t == "octave") {
        spec.kind = TauGridKind::Octave;
        return spec;
    }
    if (t == "decade") {
        spec.kind = TauGridKind::Decade;
        return spec;
    }
    if (t == "all") {
        spec.kind = TauGridKind::All;
        return spec;
    }
    if (t.empty()) bad(text, "empty");
    for (const char* prefix : {"per-decade:", "per_decade:", "perdecade:"}) {
        const std::string p(prefix);
        if (t.rfind(p, 0) == 0) {
            const std::string num = trim_lower(t.substr(p.size()));
            if (num.empty() || num.size() > 4 ||
                !std::all_of(num.begin(), num.end(),
                             [](unsigned char c) { return std::isdigit(c); }))
                bad(text, "points per decade must be an integer 1..1000");
            const int v = std::stoi(num);
            if (v < 1 || v > 1000) bad(text, "points per decade must be an integer 1..1000");
            spec.kind = TauGridKind::Octave;
            spec.per_decade = v;
            return spec;
        }
    }
    spec.kind = TauGridKind::Explicit;
    std::size_t pos = 0;
    while (pos <= t.size()) {
        std::size_t comma = t.find(',', pos);
        if (comma == std::string::npos) comma = t.size();
        const std::string item = trim_lower(t.substr(pos, comma - pos));
        if (item.empty()) bad(text, "empty list item");
        if (!std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isdigit(c); }))
            bad(text, "'" + item + "' is not a positive integer");
        if (item.size() > 18) bad(text, "'" + item + "' is too large");
        const std::size_t v = std::stoull(item);
        if (v == 0) bad(text, "averaging factor 0 is not allowed");
        spec.explicit_m.push_back(v);
        pos = comma + 1;
        if (comma == t.size()) break;
    }
    return spec;
}

std::vector<std::size_t> make_tau_grid(const TauGridSpec& spec, std::size_t max_m) {
    std::vector<std::size_t> out;
    if (max_m == 0) return out;
    if (spec.per_decade > 0) {
        // m = round(10^(k / per_decade)), k = 0, 1, ...; rounded values made unique.
        const double step = 1.0 / spec.per_decade;
        for (int k = 0;; ++k) {
            const double v = std::round(std::pow(10.0, k * step));
            if (v > static_cast<double>(max_m)) break;
            out.push_back(static_cast<std::size_t>(v));
        }
    } else {
        switch (spec.kind) {
            case TauGridKind::Octave:
                for (std::size_t m = 1; m <= max_m; m *= 2) {
                    out.push_back(m);
                    if (m > std::numeric_limits<std::size_t>::max() / 2) break;
                }
                break;
            case TauGridKind::Decade:
                for (std::size_t dec = 1;; dec *= 10) {
                    for (std::size_t f : {1u, 2u, 4u})
                        if (f * dec <= max_m) out.push_back(f * dec);
                    if (dec > max_m / 10) break;
                }
                break;
            case TauGridKind::All:
                out.resize(max_m);
                for (std::size_t m = 1; m <= max_m; ++m) out[m - 1] = m;
                break;
            case TauGridKind::Explicit:
                for (std::size_t m : spec.explicit_m)
                    if (m >= 1 && m <= max_m) out.push_back(m);
                break;
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

GP_GCC12_FALSE_RESTRICT_BEGIN
std::string tau_grid_text(const TauGridSpec& t) {
    if (t.kind == TauGridKind::Explicit) {
        std::string s;
        for (std::size_t m : t.explicit_m) s += (s.empty() ? "" : ",") + std::to_string(m);
        return s;
    }
    if (t.per_decade > 0) return "per-decade:" + std::to_string(t.per_decade);
    switch (t.kind) {
        case TauGridKind::Decade:
            return "decade";
        case TauGridKind::All:
            return "all";
        default:
            return "octave";
    }
}
GP_GCC12_FALSE_RESTRICT_END

}   // namespace gp
