#pragma once
// Empirical mode decomposition (Huang 1998) as the EMDAV paper uses it: all local extrema,
// natural cubic spline envelopes (Thomas algorithm), mean subtraction, sifting to a stop rule,
// IMFs from high to low frequency until the residue is monotonic or has too few extrema.
// Boundary: the two extrema nearest each end are mirrored about the end sample (Rilling).
// All thresholds are relative, so emd(a*x) == a*emd(x) up to rounding.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/emd/emd_settings.hpp"

namespace gp {

struct ImfInfo {
    int sifts = 0;
    bool hit_sift_cap = false;   // the stop rule was not met within max_sifts
    int extrema = 0;             // local maxima + minima of the final IMF
    int zero_crossings = 0;
};

struct Decomposition {
    std::vector<std::vector<double>>
        imfs;   // imfs[k] is IMF k+1 (level k+1); may be empty if not kept
    std::vector<double> residue;
    std::vector<ImfInfo> info;   // one per IMF, always filled
    bool hit_imf_cap = false;    // stopped by max_imfs rather than by the residue
    std::string settings_description;
    std::size_t imf_count() const { return info.size(); }
};

// Called as each IMF is finished (level = 1, 2, ...). Lets EMDAV compute the Allan
// variance of an IMF without keeping it.
using ImfSink = std::function<void(int level, std::span<const double> imf)>;

// The IMF cap used when settings.max_imfs == 0: floor(log2(N)).
int default_max_imfs(std::size_t n);

Decomposition emd(std::span<const double> x, const EmdSettings& settings,
                  const Progress* progress = nullptr, const ImfSink& sink = {},
                  bool keep_imfs = true);

// Ensemble EMD (Wu & Huang 2009) and CEEMDAN (Torres et al. 2011). Trials run in parallel
// with oneTBB; each trial's noise comes from its own counter-based stream (seed, trial), and
// trial results are summed in trial order, so output is identical for any thread count.
Decomposition eemd(std::span<const double> x, const EmdSettings& settings,
                   const EnsembleSettings& ensemble, const Progress* progress = nullptr);
Decomposition ceemdan(std::span<const double> x, const EmdSettings& settings,
                      const EnsembleSettings& ensemble, const Progress* progress = nullptr);

}   // namespace gp
