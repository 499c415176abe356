#pragma once
// Settings of the empirical mode decomposition and its ensemble variants.
#include <cstdint>
#include <string>

namespace gp {

enum class SplineKind { Natural, NotAKnot };

// The integer values are stored by the GUI's session files: new rules go at the end.
enum class StopRule {
    SdWithImfCondition,   // ratio-of-sums SD < sd_threshold AND |extrema - zero crossings| <= 1
    Sd,                   // ratio-of-sums SD only (the paper's criterion, Huang 1998 in its summed
                          // form): typically stops after ~2 sifts, not true IMFs
    SNumber,              // extrema/zero-crossing counts unchanged for s_number consecutive sifts
    FixedSifts,           // exactly fixed_sifts sifts per IMF
    Rilling,              // Rilling-Flandrin-Goncalves 2003 [theta1, theta2, alpha]
    FixedThenImf          // default: fixed_sifts global sifts (Wu & Huang), then local sifts only
                          // until |extrema - zero crossings| <= 1 and no maximum <= 0 / minimum
                          // >= 0 (true IMFs, dyadic on white noise; docs/emd.md)
};

struct EmdSettings {
    StopRule rule = StopRule::FixedThenImf;
    double sd_threshold = 0.2;
    int s_number = 4;
    int fixed_sifts = 10;
    double rilling_theta1 = 0.05, rilling_theta2 = 0.5, rilling_alpha = 0.05;
    int max_sifts = 100;   // per-IMF cap for every rule (FixedSifts uses fixed_sifts;
                           // FixedThenImf: max(fixed_sifts, max_sifts) in all)
    int max_imfs = 0;      // 0 = default_max_imfs(N) = floor(log2 N), see emd.hpp
    SplineKind spline = SplineKind::Natural;
    // SdWithImfCondition and FixedThenImf: once SD < sd_threshold holds (resp. the fixed_sifts
    // sifts are done) but the IMF condition does not, further sifts subtract the envelope mean
    // only around the offending extrema (a negative maximum or positive minimum +-2 extrema,
    // tapered to 0 over 2 more), as in Rilling et al.'s "local EMD". Makes true IMFs reachable
    // within max_sifts on long signals; false = global sifts until the condition holds.
    // See docs/emd.md.
    bool local_refinement = true;

    // Human-readable description with parameters, e.g. "10 sifts, then local sifts until the
    // IMF condition holds (...), cap 100 sifts/IMF; ...".
    std::string describe() const;
    bool operator==(const EmdSettings&) const = default;
};

enum class EmdMethod { Emd, Eemd, Ceemdan };

// Each trial is one whole EMD: 1e9 trials would run for days without a sign of progress.
inline constexpr int kMaxEnsembleTrials = 100000;

struct EnsembleSettings {
    int trials = 50;                // 1 .. kMaxEnsembleTrials
    double noise_amplitude = 0.2;   // std of added white noise, relative to the signal std
    std::uint64_t seed = 12345;
    bool operator==(const EnsembleSettings&) const = default;
};

}   // namespace gp
