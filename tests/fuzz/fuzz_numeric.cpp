// libFuzzer: the numerical engine on arbitrary (finite) signals. Bytes are read as int16
// samples (scaled by a power of two from the first byte, so tiny and huge magnitudes are both
// tried); EMD with a small sift cap, the Allan family on every tau and the noise coefficients
// must finish, keep EMD complete (sum of IMFs + residue = input) and never produce NaN/inf.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2 || size > 8193) return -1;
    const int scale_exp = static_cast<int>(data[0] % 64) - 32;
    const std::size_t n = (size - 1) / 2;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::int16_t s;
        std::memcpy(&s, data + 1 + 2 * i, 2);
        x[i] = std::ldexp(static_cast<double>(s), scale_exp);
    }
    gp::EmdSettings es;
    es.max_sifts = 20;
    es.spline = (data[0] & 64) ? gp::SplineKind::NotAKnot : gp::SplineKind::Natural;
    es.rule = (data[0] & 128) ? gp::StopRule::Rilling : gp::StopRule::SdWithImfCondition;
    gp::Decomposition d = gp::emd(x, es);
    if (d.residue.size() != n) std::abort();
    double amax = 0;
    for (double v : x) amax = std::max(amax, std::fabs(v));
    for (std::size_t t = 0; t < n; ++t) {
        double s = d.residue[t];
        for (const auto& imf : d.imfs) s += imf[t];
        if (!std::isfinite(s) ||
            std::fabs(s - x[t]) > 1e-9 * (amax + 1e-300) * double(d.imfs.size() + 1))
            std::abort();
    }
    gp::DeviationOptions o;
    o.tau0 = 0.01;
    o.confidence = true;
    for (auto est :
         {gp::Estimator::Oadev, gp::Estimator::Mdev, gp::Estimator::Hdev, gp::Estimator::Totdev}) {
        o.estimator = est;
        gp::TauGridSpec all;
        all.kind = gp::TauGridKind::Octave;
        auto ms = gp::make_tau_grid(all, gp::max_averaging_factor(est, n + 1));
        auto curve = gp::compute_deviation(x, ms, o);
        for (const auto& p : curve)
            if (!std::isfinite(p.dev) || !std::isfinite(p.dev_lo) || !std::isfinite(p.dev_hi) ||
                !std::isfinite(p.edf))
                std::abort();
        if (est == gp::Estimator::Oadev) {
            for (auto method : {gp::NoiseMethod::Slope, gp::NoiseMethod::Fit}) {
                auto k = gp::estimate_noise(curve, method);
                for (const gp::Coefficient* c : {&k.Q, &k.N, &k.B, &k.K, &k.R})
                    if ((c->value && !std::isfinite(*c->value)) ||
                        (c->sigma && !std::isfinite(*c->sigma)))
                        std::abort();
            }
        }
    }
    return 0;
}
