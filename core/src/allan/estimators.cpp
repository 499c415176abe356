// Allan-family deviations (NIST SP 1065 definitions), O(N) per averaging factor.
#include "gyroprint/allan/estimators.hpp"

#include <algorithm>
#include <cctype>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>

#include <sys/mman.h>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/huge_pages.hpp"
#include "extended_estimators.hpp"
#include "sum_squares.hpp"
#include "gyroprint/allan/confidence.hpp"
#include "gyroprint/common/error.hpp"

namespace gp {

std::string_view estimator_name(Estimator e) {
    switch (e) {
        case Estimator::Adev:
            return "adev";
        case Estimator::Oadev:
            return "oadev";
        case Estimator::Mdev:
            return "mdev";
        case Estimator::Tdev:
            return "tdev";
        case Estimator::Hdev:
            return "hdev";
        case Estimator::Ohdev:
            return "ohdev";
        case Estimator::Totdev:
            return "totdev";
        case Estimator::Mtotdev:
            return "mtotdev";
        case Estimator::Ttotdev:
            return "ttotdev";
        case Estimator::Htotdev:
            return "htotdev";
        case Estimator::Theo1:
            return "theo1";
        case Estimator::Theoh:
            return "theoh";
    }
    return "?";
}

std::optional<Estimator> parse_estimator(std::string_view s) {
    std::string t(s);
    for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (Estimator e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Tdev,
                        Estimator::Hdev, Estimator::Ohdev, Estimator::Totdev, Estimator::Mtotdev,
                        Estimator::Ttotdev, Estimator::Htotdev, Estimator::Theo1, Estimator::Theoh})
        if (t == estimator_name(e)) return e;
    return std::nullopt;
}

std::size_t max_averaging_factor(Estimator e, std::size_t n_phase) {
    if (n_phase < 3) return 0;
    switch (e) {
        case Estimator::Adev:
        case Estimator::Oadev:
            return (n_phase - 1) / 2;
        case Estimator::Mdev:
        case Estimator::Tdev:
            return n_phase / 3;
        case Estimator::Hdev:
        case Estimator::Ohdev:
            return n_phase >= 4 ? (n_phase - 1) / 3 : 0;
        case Estimator::Totdev:
            return n_phase - 1;
        case Estimator::Mtotdev:
        case Estimator::Ttotdev:
            return n_phase / 3;
        case Estimator::Htotdev:
            return n_phase >= 4 ? (n_phase - 1) / 3 : 0;
        case Estimator::Theo1:
        case Estimator::Theoh:
            return (n_phase - 1) / 2 * 2;
    }
    return 0;
}

namespace {

// theoh: oadev for 1 <= m < k, k = floor(0.1 (N-1)) (tau below 10 % of the record);
// bias-removed Thêo1 for even m with 0.75 m >= k. The bias ratio needs N >= 90.
std::size_t theoh_avar_limit(std::size_t n_phase) { return (n_phase - 1) / 10; }
bool theoh_is_avar(std::size_t m, std::size_t n_phase) { return m < theoh_avar_limit(n_phase); }
long theobr_ratio_count(std::size_t n_phase) {   // SP 1065: n = floor(0.1 N / 3 - 3)
    return static_cast<long>(std::floor(0.1 * static_cast<double>(n_phase) / 3.0 - 3.0));
}

}   // namespace

std::size_t number_of_terms(Estimator e, std::size_t m, std::size_t n_phase) {
    if (m == 0 || m > max_averaging_factor(e, n_phase)) return 0;
    const std::size_t N = n_phase;
    switch (e) {
        case Estimator::Adev:
            return (N - 1) / m - 1;
        case Estimator::Oadev:
            return N - 2 * m;
        case Estimator::Mdev:
        case Estimator::Tdev:
            return N - 3 * m + 1;
        case Estimator::Hdev:
            return (N - 1) / m - 2;
        case Estimator::Ohdev:
            return N - 3 * m;
        case Estimator::Totdev:
            return N - 2;
        case Estimator::Mtotdev:
        case Estimator::Ttotdev:
            return N - 3 * m + 1;
        case Estimator::Htotdev:
            return N - 3 * m;
        case Estimator::Theo1:
            return m % 2 == 0 ? N - m : 0;
        case Estimator::Theoh:
            if (theoh_is_avar(m, N)) return N - 2 * m;
            if (m % 2 != 0 || 3 * m < 4 * theoh_avar_limit(N) || theobr_ratio_count(N) < 0)
                return 0;
            return N - m;
    }
    return 0;
}

namespace {

// x[0] = 0, x[i+1] = x[i] + rate[i] tau0 with an extended accumulator (the phase does not
// drift by rounding); x holds rate.size() + 1 values.
void integrate_rate(std::span<const double> rate, double tau0, double* x) {
    long double acc = 0;
    x[0] = 0.0;
    double* out = x + 1;
    for (std::size_t i = 0; i < rate.size(); ++i) {
        acc += static_cast<long double>(rate[i]) * tau0;
        out[i] = static_cast<double>(acc);
    }
}

// Phase buffer of compute_deviation: not zero-filled, and backed by transparent huge pages
// when long (80 MB at 1e7 samples is 20,000 page faults with 4 KiB pages, which cost more
// than the deviations themselves on a loaded machine).
class PhaseBuffer {
public:
    explicit PhaseBuffer(std::size_t n) : n_(n) {
        constexpr std::size_t kHuge = std::size_t(2) << 20;
        const std::size_t bytes = n * sizeof(double);
        if (bytes >= 2 * kHuge) {
            const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
            p_ = static_cast<double*>(std::aligned_alloc(kHuge, rounded));
            if (p_) advise_huge_pages(p_, rounded);
        }
        if (!p_) p_ = static_cast<double*>(std::malloc(bytes ? bytes : 1));
        if (!p_) throw std::bad_alloc();
    }
    ~PhaseBuffer() { std::free(p_); }
    PhaseBuffer(const PhaseBuffer&) = delete;
    PhaseBuffer& operator=(const PhaseBuffer&) = delete;
    double* data() { return p_; }
    std::span<const double> span() const { return {p_, n_}; }

private:
    double* p_ = nullptr;
    std::size_t n_;
};

}   // namespace

std::vector<double> rate_to_phase(std::span<const double> rate, double tau0) {
    std::vector<double> x(rate.size() + 1);
    integrate_rate(rate, tau0, x.data());
    return x;
}

namespace {

using detail::sum_squares;

// Oadev terms (x[i+2m] - x[i+m]) - (x[i+m] - x[i]) for i in [i0, i1) (at most one block):
// sum of squares in the order of sum_squares (four interleaved accumulators, tail into the
// first, then (a0 + a1) + (a2 + a3)), so the value is the same whichever path calls it. The
// four accumulators are one AVX2 register in the avx2 clone (no FMA: same rounding).
__attribute__((target_clones("avx2", "default"))) double oadev_block(const double* __restrict x,
                                                                     std::size_t m, std::size_t i0,
                                                                     std::size_t i1) {
    const double* __restrict x1 = x + m;
    const double* __restrict x2 = x + 2 * m;
    typedef double v4 __attribute__((vector_size(32)));   // lane k: the terms i = k mod 4
    v4 acc = {0, 0, 0, 0};
    std::size_t i = i0;
    for (; i + 4 <= i1; i += 4) {
        v4 a, b, c;
        std::memcpy(&a, x + i, sizeof a);
        std::memcpy(&b, x1 + i, sizeof b);
        std::memcpy(&c, x2 + i, sizeof c);
        const v4 d = (c - b) - (b - a);
        acc += d * d;
    }
    double a[4] = {acc[0], acc[1], acc[2], acc[3]};
    for (; i < i1; ++i) {
        const double d = (x2[i] - x1[i]) - (x1[i] - x[i]);
        a[0] += d * d;
    }
    return (a[0] + a[1]) + (a[2] + a[3]);
}

constexpr std::size_t kSumBlock = 2048;   // block of sum_squares

// oadev sum of squares over n terms at m, block by block (= sum_squares of the terms).
long double oadev_sum(const double* x, std::size_t m, std::size_t n) {
    long double total = 0;
    for (std::size_t i = 0; i < n; i += kSumBlock)
        total += static_cast<long double>(oadev_block(x, m, i, std::min(n, i + kSumBlock)));
    return total;
}

// All oadev sums of `ms` (ascending) in one cache-blocked pass over the phase: chunks of
// kChunkBlocks blocks; within a chunk every m is summed in turn, so x[i..], which all m
// read, and x[i+2m..], which the next octave reads as its x[i+m..], come from cache. Block
// results are kept and added per m in block order afterwards: the same sums as oadev_sum,
// whatever the number of threads.
std::vector<long double> oadev_sums_blocked(const double* x, std::size_t N,
                                            const std::vector<std::size_t>& ms) {
    constexpr std::size_t kChunkBlocks = 8;
    std::vector<std::size_t> terms(ms.size());
    for (std::size_t k = 0; k < ms.size(); ++k) terms[k] = N - 2 * ms[k];
    const std::size_t nblocks = (terms.front() + kSumBlock - 1) / kSumBlock;
    std::vector<double> part(ms.size() * nblocks, 0.0);
    const std::size_t nchunks = (nblocks + kChunkBlocks - 1) / kChunkBlocks;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nchunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t ch = r.begin(); ch != r.end(); ++ch) {
                              const std::size_t b0 = ch * kChunkBlocks,
                                                b1 = std::min(nblocks, b0 + kChunkBlocks);
                              for (std::size_t k = 0; k < ms.size(); ++k) {
                                  const std::size_t n = terms[k];
                                  for (std::size_t b = b0; b < b1; ++b) {
                                      const std::size_t i = b * kSumBlock;
                                      if (i >= n) break;
                                      part[k * nblocks + b] =
                                          oadev_block(x, ms[k], i, std::min(n, i + kSumBlock));
                                  }
                              }
                          }
                      });
    std::vector<long double> out(ms.size(), 0.0L);
    for (std::size_t k = 0; k < ms.size(); ++k) {
        const std::size_t nb = (terms[k] + kSumBlock - 1) / kSumBlock;
        long double total = 0;
        for (std::size_t b = 0; b < nb; ++b)
            total += static_cast<long double>(part[k * nblocks + b]);
        out[k] = total;
    }
    return out;
}

struct Context {
    std::span<const double> x;         // phase
    std::vector<long double> prefix;   // mdev/tdev: prefix sums of detrended phase
    double tau0 = 1;
    Estimator est = Estimator::Oadev;
    std::vector<long double> oadev_sums;   // oadev, sparse grids: from oadev_sums_blocked
    std::vector<double> xd;                // total/Theo: phase minus its end-point line
    std::vector<double> rate;              // htotdev: rate (frequency) samples
    double theobr_ratio = 1;               // theoh: mean Avar/Theo1 (bias removal)
    bool bias_correction = false;
};

// SP 1065 bias of the total variances for noise exponent alpha: E[total]/E[classic].
double total_bias(Estimator e, int alpha) {
    if (e == Estimator::Htotdev) {   // Htotvar / Hvar = 1 + a (Howe et al., PTTI 2000)
        static constexpr double a[] = {-0.321, -0.283, -0.229, -0.149, -0.005};   // alpha -4..0
        return alpha > 0 ? 1.0 : 1.0 + a[std::clamp(alpha, -4, 0) + 4];
    }
    // Mod Totvar / Mod var, also Ttot / Tvar (SP 1065 MTOT bias table)
    static constexpr double r[] = {0.69, 0.70, 0.73, 0.83, 0.94};   // alpha -2..2
    return r[std::clamp(alpha, -2, 2) + 2];
}

double oadev_variance(std::span<const double> x, std::size_t m, double tau0) {
    const std::size_t n = x.size() - 2 * m;
    const long double tau = static_cast<long double>(m) * tau0;
    return static_cast<double>(oadev_sum(x.data(), m, n) /
                               (2 * static_cast<long double>(n) * tau * tau));
}

// The total and Theo variances at m (alpha: noise exponent for the bias correction).
long double extended_variance(const Context& c, std::size_t m, int alpha) {
    const long double tau = static_cast<long double>(m) * c.tau0;
    long double var = 0;
    switch (c.est) {
        case Estimator::Mtotdev:
        case Estimator::Ttotdev:
            var = detail::total_mean_square(c.xd, m) / (2 * tau * tau);
            if (c.est == Estimator::Ttotdev) var *= tau * tau / 3.0L;
            break;
        case Estimator::Htotdev:
            // m = 1 is the overlapping Hadamard variance (the 3-sample window leaves nothing
            // after its slope is removed): Stable32's and SP 1065's tabulated convention.
            if (m == 1) {
                const double* x = c.x.data();
                const std::size_t n = c.x.size() - 3;
                // Not bias-corrected either: SP 1065 tabulates the plain ohdev value at m = 1.
                return sum_squares(n,
                                   [x](std::size_t i) {
                                       return (x[i + 3] - x[i]) - 3.0 * (x[i + 2] - x[i + 1]);
                                   }) /
                       (6 * static_cast<long double>(n) * tau * tau);
            } else {
                var = detail::total_mean_square(c.rate, m) / 6.0L;
            }
            break;
        case Estimator::Theo1:
            var = detail::theo1_variance(c.xd, m, c.tau0);
            if (c.bias_correction) var *= detail::theo1_bias_ratio(alpha, m);
            return var;
        case Estimator::Theoh:
            if (theoh_is_avar(m, c.x.size())) return oadev_variance(c.x, m, c.tau0);
            return detail::theo1_variance(c.xd, m, c.tau0) * c.theobr_ratio;
        default:
            return 0;
    }
    if (c.bias_correction) var /= total_bias(c.est, alpha);
    return var;
}

// Variance-like sum for one m; returns the deviation.
double deviation_at(const Context& c, std::size_t idx, std::size_t m, std::size_t n, int alpha) {
    const double* x = c.x.data();
    const std::size_t N = c.x.size();
    const double tau = static_cast<double>(m) * c.tau0;
    const long double tau2 = static_cast<long double>(tau) * tau;
    const long double nn = static_cast<long double>(n);
    long double var = 0;
    switch (c.est) {
        case Estimator::Adev: {
            const long double s = sum_squares(n, [x, m](std::size_t i) {
                const std::size_t k = i * m;
                return x[k + 2 * m] - 2.0 * x[k + m] + x[k];
            });
            var = s / (2 * nn * tau2);
            break;
        }
        case Estimator::Oadev: {
            const long double s = c.oadev_sums.empty() ? oadev_sum(x, m, n) : c.oadev_sums[idx];
            var = s / (2 * nn * tau2);
            break;
        }
        case Estimator::Hdev: {
            const long double s = sum_squares(n, [x, m](std::size_t i) {
                const std::size_t k = i * m;
                return x[k + 3 * m] - 3.0 * x[k + 2 * m] + 3.0 * x[k + m] - x[k];
            });
            var = s / (6 * nn * tau2);
            break;
        }
        case Estimator::Ohdev: {
            const double* x1 = x + m;
            const double* x2 = x + 2 * m;
            const double* x3 = x + 3 * m;
            const long double s = sum_squares(n, [x, x1, x2, x3](std::size_t i) {
                return (x3[i] - x[i]) - 3.0 * (x2[i] - x1[i]);
            });
            var = s / (6 * nn * tau2);
            break;
        }
        case Estimator::Mdev:
        case Estimator::Tdev: {
            // inner sum_{i=j}^{j+m-1} (x[i+2m] - 2x[i+m] + x[i]) = S[j+3m] - 3S[j+2m] + 3S[j+m] - S[j]
            const long double* S = c.prefix.data();
            const long double s = sum_squares(n, [S, m](std::size_t j) {
                return static_cast<double>((S[j + 3 * m] - S[j]) -
                                           3.0L * (S[j + 2 * m] - S[j + m]));
            });
            const long double mm = static_cast<long double>(m);
            var = s / (2 * mm * mm * nn * tau2);
            if (c.est == Estimator::Tdev) var *= tau2 / 3.0L;
            break;
        }
        case Estimator::Totdev: {
            // SP 1065 total variance: phase extended by reflection about both end points,
            // x*[-j] = 2x[0] - x[j], x*[N-1+j] = 2x[N-1] - x[N-1-j] (j = 1..N-2);
            // sum over the N-2 interior points i = 1..N-2 of (x*[i-m] - 2x[i] + x*[i+m])^2.
            const double x0 = x[0], xl = x[N - 1];
            const std::ptrdiff_t sm = static_cast<std::ptrdiff_t>(m);
            const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(N - 1);
            auto ext = [x, x0, xl, last](std::ptrdiff_t k) {
                if (k < 0) return 2.0 * x0 - x[-k];
                if (k > last) return 2.0 * xl - x[2 * last - k];
                return x[k];
            };
            const long double s = sum_squares(n, [&](std::size_t ii) {
                const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(ii) + 1;
                return (ext(i + sm) - x[i]) - (x[i] - ext(i - sm));
            });
            var = s / (2 * nn * tau2);
            break;
        }
        case Estimator::Mtotdev:
        case Estimator::Ttotdev:
        case Estimator::Htotdev:
        case Estimator::Theo1:
        case Estimator::Theoh:
            var = extended_variance(c, m, alpha);
            break;
    }
    return static_cast<double>(std::sqrt(var));
}

}   // namespace

std::vector<DeviationPoint> compute_deviation(std::span<const double> data,
                                              const std::vector<std::size_t>& ms,
                                              const DeviationOptions& opts,
                                              const Progress* progress) {
    if (!(opts.tau0 > 0) || !std::isfinite(opts.tau0))
        throw SettingsError(
            "Allan deviation: tau0 must be a positive finite number of seconds (got " +
            std::to_string(opts.tau0) + ")");
    if (opts.confidence && !(opts.ci_probability > 0 && opts.ci_probability < 1))
        throw SettingsError("Allan deviation: confidence probability must be in (0, 1) (got " +
                            std::to_string(opts.ci_probability) + ")");

    std::unique_ptr<PhaseBuffer> own_phase;
    Context c;
    c.tau0 = opts.tau0;
    c.est = opts.estimator;
    if (opts.kind == DataKind::Rate) {
        if (data.empty()) return {};
        own_phase = std::make_unique<PhaseBuffer>(data.size() + 1);
        integrate_rate(data, opts.tau0, own_phase->data());
        c.x = own_phase->span();
    } else {
        c.x = data;
    }
    const std::size_t N = c.x.size();
    const std::size_t max_m = max_averaging_factor(opts.estimator, N);

    std::vector<std::size_t> use;
    use.reserve(ms.size());
    for (std::size_t m : ms)
        if (m >= 1 && m <= max_m) use.push_back(m);
    std::sort(use.begin(), use.end());
    use.erase(std::unique(use.begin(), use.end()), use.end());
    if (use.empty()) return {};

    if (opts.estimator == Estimator::Mdev || opts.estimator == Estimator::Tdev) {
        // Prefix sums of the phase minus its end-point line (second differences are blind
        // to a line, and removing it keeps the prefix sums small, so the differences of
        // prefix sums do not cancel catastrophically for long biased gyro records).
        const long double a = c.x[0];
        const long double b =
            (static_cast<long double>(c.x[N - 1]) - a) / static_cast<long double>(N - 1);
        c.prefix.resize(N + 1);
        long double acc = 0;
        c.prefix[0] = 0;
        for (std::size_t i = 0; i < N; ++i) {
            acc += static_cast<long double>(c.x[i]) - a - b * static_cast<long double>(i);
            c.prefix[i + 1] = acc;
        }
    }

    // oadev on a sparse grid of a long record: one cache-blocked pass for all m (each m alone
    // would stream the whole phase three times). Dense grids (all taus) go per m: there the
    // phase stays in cache anyway and parallelism over m is the better split.
    if (opts.estimator == Estimator::Oadev && use.size() > 1 && N >= (std::size_t(1) << 16) &&
        use.size() * 64 < N)
        c.oadev_sums = oadev_sums_blocked(c.x.data(), N, use);

    const Estimator est = opts.estimator;
    c.bias_correction = opts.bias_correction;
    std::erase_if(use, [&](std::size_t m) { return number_of_terms(est, m, N) == 0; });
    if (use.empty()) return {};
    if (est >= Estimator::Mtotdev) {
        // Every total/Theo term is blind to a line in the phase; removing the end-point line
        // keeps the window sums small for a biased gyro record.
        const long double a = c.x[0];
        const long double b =
            (static_cast<long double>(c.x[N - 1]) - a) / static_cast<long double>(N - 1);
        c.xd.resize(N);
        for (std::size_t i = 0; i < N; ++i)
            c.xd[i] = static_cast<double>(static_cast<long double>(c.x[i]) - a -
                                          b * static_cast<long double>(i));
    }
    if (est == Estimator::Htotdev) {
        if (opts.kind == DataKind::Rate) {
            c.rate.assign(data.begin(), data.end());
        } else {
            c.rate.resize(N - 1);
            for (std::size_t i = 0; i + 1 < N; ++i) c.rate[i] = (c.x[i + 1] - c.x[i]) / opts.tau0;
        }
    }
    if (est == Estimator::Theoh && !theoh_is_avar(use.back(), N)) {
        // TheoBR (SP 1065): Theo1 scaled by the mean of Avar(9+3i) / Theo1(12+4i), i = 0..n,
        // equal effective taus. For n + 1 > 32 an evenly spaced subset of 32 i is averaged
        // (the full mean costs O(N n^2)).
        const long nr = theobr_ratio_count(N);
        constexpr long kMaxTerms = 32;
        std::vector<long> is;
        for (long k = 0; k < std::min(nr + 1, kMaxTerms); ++k)
            is.push_back(nr + 1 <= kMaxTerms ? k : k * nr / (kMaxTerms - 1));
        long double sum = 0;
        for (long i : is) {
            check_cancel(progress);
            const std::size_t ma = static_cast<std::size_t>(9 + 3 * i),
                              mt = static_cast<std::size_t>(12 + 4 * i);
            sum += oadev_variance(c.x, ma, opts.tau0) / detail::theo1_variance(c.xd, mt, opts.tau0);
        }
        c.theobr_ratio = static_cast<double>(sum / static_cast<long double>(is.size()));
    }

    std::vector<DeviationPoint> out(use.size());
    std::atomic<std::size_t> done{0};
    const double total = static_cast<double>(use.size());
    check_cancel(progress);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, use.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                check_cancel(progress);
                const std::size_t m = use[k];
                DeviationPoint p;
                p.m = m;
                const bool theo_row =
                    est == Estimator::Theo1 || (est == Estimator::Theoh && !theoh_is_avar(m, N));
                // theo1 rows are listed at their averaging time m tau0, as Stable32 and allantools
                // list them; theoh puts its Thêo rows at the Allan-equivalent 0.75 m tau0 (SP 1065)
                // so that they continue its oadev rows on one axis.
                p.tau = static_cast<double>(m) * opts.tau0 *
                        (est == Estimator::Theoh && theo_row ? 0.75 : 1.0);
                p.n = number_of_terms(est, m, N);
                int alpha = 0;
                if (opts.confidence || (opts.bias_correction && est >= Estimator::Mtotdev))
                    alpha = identify_noise_alpha(
                        c.x, theo_row ? std::max<std::size_t>(1, 3 * m / 4) : m, est);
                p.dev = deviation_at(c, k, m, p.n, alpha);
                if (opts.confidence) {
                    p.alpha = alpha;
                    p.edf = greenhall_edf(opts.estimator, p.alpha, m, N);
                    if (p.edf > 0 && std::isfinite(p.edf)) {
                        const double q = (1 - opts.ci_probability) / 2;
                        p.dev_lo = p.dev * std::sqrt(p.edf / chi2_quantile(1 - q, p.edf));
                        p.dev_hi = p.dev * std::sqrt(p.edf / chi2_quantile(q, p.edf));
                    } else {
                        p.dev_lo = p.dev_hi = p.dev;
                    }
                }
                out[k] = p;
                const std::size_t d = done.fetch_add(1, std::memory_order_relaxed) + 1;
                report(progress, "allan", static_cast<double>(d) / total);
            }
        });
    check_cancel(progress);
    return out;
}

}   // namespace gp
