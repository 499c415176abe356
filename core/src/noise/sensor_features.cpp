// Sensor features of a rate series; the thresholds are explained in docs/noise-coefficients.md.
#include "gyroprint/noise/sensor_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "gyroprint/spectrum/welch_psd.hpp"

namespace gp {

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

double median_of(std::vector<double> v) {
    if (v.empty()) return 0;
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// The smallest step between distinct sample values, accepted as the quantum when (nearly)
// every sample sits on offset + k * step and the step is not a print rounding far below
// the noise (at least 0.5 % of the rms first difference).
std::optional<double> detect_lsb(std::span<const double> x) {
    const std::size_t n = std::min<std::size_t>(x.size(), 200000);
    if (n < 64) return std::nullopt;
    std::vector<double> v(x.begin(), x.begin() + std::ptrdiff_t(n));
    double d2 = 0;
    for (std::size_t i = 1; i < n; ++i) d2 += (v[i] - v[i - 1]) * (v[i] - v[i - 1]);
    const double rms_diff = std::sqrt(d2 / double(n - 1));
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() < 3 || v.size() > n / 4 || !(rms_diff > 0)) return std::nullopt;
    const double span = v.back() - v.front();
    double step = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < v.size(); ++i) {
        const double d = v[i] - v[i - 1];
        if (d > 1e-9 * span) step = std::min(step, d);
    }
    if (!std::isfinite(step) || step < 0.005 * rms_diff) return std::nullopt;
    std::size_t off = 0;
    for (double y : v) {
        const double k = (y - v.front()) / step;
        if (std::abs(k - std::round(k)) > 1e-3) ++off;
    }
    if (double(off) > 0.001 * double(v.size())) return std::nullopt;
    return step;
}

// Spectral peaks: the Welch spectrum (4096-sample segments) smoothed over 5 bins, against a
// background that is the median over an octave either side (wide enough that a peak a few
// hertz wide, as a sensor resonance is, does not raise it; a red spectrum's median over
// [f/2, 2f] stays within 2x of its value at f). A peak 8x its background is a tone: a noise
// bin averaged over K periodograms and 5 bins exceeds that with probability ~ e^-35K. Its
// extent runs while the spectrum stays above 2x the background; the amplitude comes from
// the excess power over the extent (a = sqrt(2 P)), the frequency is its centroid.
std::vector<Tone> detect_tones(std::span<const double> x, double fs) {
    std::size_t seg = 4096;
    while (seg > 256 && seg * 8 > x.size()) seg /= 2;
    if (seg * 2 > x.size() || seg < 256) return {};
    const auto s = welch_psd(x, fs, seg);
    const std::size_t nb = s.psd.size();
    std::vector<double> sm(nb, 0.0);
    for (std::size_t k = 0; k < nb; ++k) {
        const std::size_t lo = k < 2 ? 0 : k - 2, hi = std::min(nb - 1, k + 2);
        for (std::size_t j = lo; j <= hi; ++j) sm[k] += s.psd[j];
        sm[k] /= double(hi - lo + 1);
    }
    auto background = [&](std::size_t k) {
        const std::size_t lo = k / 2, hi = std::min(nb - 1, 2 * k);
        return median_of(std::vector<double>(s.psd.begin() + std::ptrdiff_t(lo),
                                             s.psd.begin() + std::ptrdiff_t(hi + 1)));
    };
    std::vector<Tone> tones;
    for (std::size_t k = 16; k + 3 < nb; ++k) {
        bool peak = true;
        for (std::size_t j = k - 3; j <= k + 3; ++j)
            if (j != k && sm[j] > sm[k]) peak = false;
        if (!peak) continue;
        const double bg = background(k);
        if (!(sm[k] > 8.0 * bg)) continue;
        std::size_t lo = k, hi = k;
        while (lo > 8 && sm[lo - 1] > 2.0 * bg) --lo;
        while (hi + 1 < nb && sm[hi + 1] > 2.0 * bg) ++hi;
        double p = 0, pf = 0;
        for (std::size_t j = lo; j <= hi; ++j) {
            const double e = std::max(0.0, s.psd[j] - bg) * s.bin_hz;
            p += e;
            pf += e * s.freq_hz[j];
        }
        if (p > 0) tones.push_back({pf / p, std::sqrt(2.0 * p), double(hi - lo + 1) * s.bin_hz});
        k = hi;
    }
    std::sort(tones.begin(), tones.end(),
              [](const Tone& a, const Tone& b) { return a.amplitude > b.amplitude; });
    if (tones.size() > 8) tones.resize(8);
    return tones;
}

// A settling transient: block means (1 % of the record each) of the first fifth that leave
// the spread of the second half's block means by more than 8 robust sigma, decaying.
std::optional<double> detect_warmup(std::span<const double> x, double fs) {
    const std::size_t blocks = 100, len = x.size() / blocks;
    if (len < 10) return std::nullopt;
    std::vector<double> mean(blocks);
    for (std::size_t b = 0; b < blocks; ++b)
        mean[b] = std::accumulate(x.begin() + std::ptrdiff_t(b * len),
                                  x.begin() + std::ptrdiff_t((b + 1) * len), 0.0) /
                  double(len);
    std::vector<double> late(mean.begin() + 50, mean.end());
    const double centre = median_of(late);
    std::vector<double> dev;
    for (double m : late) dev.push_back(std::abs(m - centre));
    const double sigma = 1.4826 * median_of(dev);
    if (!(sigma > 0)) return std::nullopt;
    auto off = [&](std::size_t b) { return std::abs(mean[b] - centre); };
    if (!(off(0) > 8.0 * sigma) || !(off(10) < 0.5 * off(0))) return std::nullopt;
    std::size_t last = 0;
    for (std::size_t b = 0; b < 20; ++b)
        if (off(b) > 4.0 * sigma) last = b;
    return double((last + 1) * len) / fs;
}

}   // namespace

SensorFeatures detect_sensor_features(std::span<const double> rate, double sample_rate_hz,
                                      RateUnit unit) {
    const std::string u(unit_name(unit));
    SensorFeatures f;
    if (rate.size() < 64 || !(sample_rate_hz > 0)) return f;
    f.lsb = detect_lsb(rate);
    if (f.lsb)
        f.warnings.push_back("samples are quantised in steps of " + fmt("%.6g", *f.lsb) + " " + u +
                             " (the output LSB); the quantization Q it implies is " +
                             fmt("%.3g", IeeeUnits::Q_arcsec(quantization_from_lsb(
                                             *f.lsb * to_rad_per_s(unit), 1.0 / sample_rate_hz))) +
                             " arcsec");
    f.tones = detect_tones(rate, sample_rate_hz);
    for (const auto& t : f.tones)
        f.warnings.push_back("tone at " + fmt("%.4g", t.freq_hz) + " Hz, amplitude " +
                             fmt("%.4g", t.amplitude) + " " + u +
                             ": the noise estimate leaves out the taus where it carries more "
                             "than 3 % of the Allan variance");
    f.warmup_s = detect_warmup(rate, sample_rate_hz);
    if (f.warmup_s)
        f.warnings.push_back("warm-up transient: the first " + fmt("%.4g", *f.warmup_s) +
                             " s settle towards the later mean; trim them for the long-tau terms");
    double mean = 0;
    for (double v : rate) mean += v;
    mean /= double(rate.size());
    double c0 = 0, c1 = 0;
    for (std::size_t i = 0; i < rate.size(); ++i) {
        const double a = rate[i] - mean;
        c0 += a * a;
        if (i > 0) c1 += a * (rate[i - 1] - mean);
    }
    f.lag1_autocorrelation = c0 > 0 ? c1 / c0 : 0.0;
    return f;
}

double quantization_from_lsb(double lsb, double tau0) { return lsb * tau0 / std::sqrt(12.0); }

}   // namespace gp
