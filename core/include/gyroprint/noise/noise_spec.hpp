#pragma once
// Acceptance limits on the IEEE-952 coefficients of a lot of units (a datasheet as JSON), and
// the verdict of one analysed axis against them. Terms are keyed by the names and IEEE units
// of gyroprint-cli's summary.csv (ieee_key: Q_arcsec, N_deg_per_sqrt_h, B_deg_per_h,
// K_deg_per_h_per_sqrt_h, R_deg_per_h2); docs/cli.md has the file format and the rules.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/noise/noise_coefficients.hpp"

namespace gp {

struct SpecLimit {
    std::optional<double> min, max;   // IEEE units of the term's key, inclusive
};

// One optional limit per term, at noise_term_index (0 Q, 1 N, 2 B, 3 K, 4 R).
using SpecLimits = std::array<std::optional<SpecLimit>, kNoiseTerms>;

struct NoiseSpec {
    SpecLimits all;                           // every axis
    std::map<std::string, SpecLimits> axes;   // by axis name: replaces `all` term by term
};

// Parses a spec file's text; `where` (the file name) starts every InputError, which names the
// offending key and what was expected. These two are JSON and file reading, so they are part of
// gyroprint_io (io/noise_spec_file.cpp), not of gyroprint_numerics like the rest of this header;
// they are declared here so that a spec's callers keep one header.
NoiseSpec parse_noise_spec(const std::string& text, const std::string& where);
NoiseSpec read_noise_spec(const std::string& path);

struct SpecVerdict {
    bool pass = true;
    std::vector<std::string> failed_terms;   // spec keys, in term order
    std::vector<std::string> reasons;        // one per failed term, human readable
};

// A term without a value passes a max only through its 95 % upper bound (upper_95 <= max);
// it never passes a min, since nothing shows it is large enough.
SpecVerdict check_against_spec(const NoiseCoefficients& c, const std::string& axis,
                               const NoiseSpec& spec);

}   // namespace gp
