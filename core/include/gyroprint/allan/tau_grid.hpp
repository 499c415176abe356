#pragma once
// Averaging factors m (tau = m * tau0) at which a deviation is evaluated.
#include <cstddef>
#include <string>
#include <vector>

namespace gp {

enum class TauGridKind { Octave, Decade, All, Explicit };

struct TauGridSpec {
    TauGridKind kind = TauGridKind::Octave;
    std::vector<std::size_t> explicit_m;   // for Explicit
    int per_decade =
        0;   // >0: log-spaced with this many points per decade (overrides Octave/Decade)
    bool operator==(const TauGridSpec&) const = default;
};

// Parses "octave", "decade", "all", "per-decade:N" (N log-spaced points per decade) or an
// explicit list "1,2,4,10" (case-insensitive, blanks allowed). Throws gp::SettingsError
// naming the offending text otherwise.
TauGridSpec parse_tau_grid(const std::string& text);
// The inverse of parse_tau_grid: "octave", "decade", "all", "per-decade:N" or "1,2,4".
std::string tau_grid_text(const TauGridSpec& spec);

// The m values for a series of `n_freq` rate samples (n_freq + 1 phase points),
// keeping only those the estimator can evaluate (max_m(estimator, n)). Sorted, unique.
// Octave: 1,2,4,...; Decade: 1,2,4,10,20,40,... (Stable32 decade); All: 1..max;
// per_decade > 0: round(10^(k/per_decade)), k = 0,1,..., made unique. Explicit: the listed
// values that are <= max_m.
std::vector<std::size_t> make_tau_grid(const TauGridSpec& spec, std::size_t max_m);

}   // namespace gp
