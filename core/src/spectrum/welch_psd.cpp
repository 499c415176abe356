#include "gyroprint/spectrum/welch_psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <unsupported/Eigen/FFT>

#include "gyroprint/common/error.hpp"

namespace gp {

PowerSpectrum welch_psd(std::span<const double> x, double sample_rate_hz, std::size_t segment) {
    if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz))
        throw SettingsError("sample rate must be a positive number of Hz");
    if (x.size() < 16)
        throw SettingsError("a power spectrum needs at least 16 samples, got " +
                            std::to_string(x.size()));
    std::size_t L = 16;
    while (L * 2 <= std::min(segment, x.size())) L *= 2;

    std::vector<double> w(L);
    double w2 = 0;
    for (std::size_t i = 0; i < L; ++i) {
        w[i] =
            0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(i) / double(L));   // periodic Hann
        w2 += w[i] * w[i];
    }
    PowerSpectrum out;
    out.bin_hz = sample_rate_hz / double(L);
    const std::size_t bins = L / 2;
    out.psd.assign(bins, 0.0);
    for (std::size_t k = 1; k <= bins; ++k) out.freq_hz.push_back(double(k) * out.bin_hz);

    Eigen::FFT<double> fft;
    std::vector<double> seg(L);
    std::vector<std::complex<double>> spec;
    const std::size_t step = L / 2;
    for (std::size_t start = 0; start + L <= x.size(); start += step) {
        double mean = 0;
        for (std::size_t i = 0; i < L; ++i) mean += x[start + i];
        mean /= double(L);
        for (std::size_t i = 0; i < L; ++i) seg[i] = (x[start + i] - mean) * w[i];
        fft.fwd(spec, seg);
        for (std::size_t k = 1; k <= bins; ++k) out.psd[k - 1] += std::norm(spec[k]);
        ++out.segments;
    }
    // One-sided: twice the two-sided density except at Nyquist.
    const double scale = 1.0 / (sample_rate_hz * w2 * double(out.segments));
    for (std::size_t k = 1; k <= bins; ++k) out.psd[k - 1] *= (k == bins ? 1.0 : 2.0) * scale;
    return out;
}

}   // namespace gp
