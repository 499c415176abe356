// EEMD (Wu & Huang 2009) and improved CEEMDAN (Colominas, Schlotthauer & Torres 2014).
// Determinism: trial i's noise comes from its own generator seeded by (seed, i); trials are
// computed in parallel but accumulated strictly in trial order (serial_in_order pipeline stage),
// so the floating-point sums, hence the outputs, do not depend on the number of threads.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <unistd.h>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "emd/emd_detail.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emd/extrema.hpp"

namespace gp {
namespace {

// ---- noise: splitmix64-seeded xoshiro256**, Box-Muller -------------------------------------
std::uint64_t splitmix64(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

class TrialRng {
public:
    TrialRng(std::uint64_t seed, std::uint64_t trial) {
        std::uint64_t sm = seed;
        const std::uint64_t a = splitmix64(sm);
        std::uint64_t st = a ^ (0xD1B54A32D192ED03ull * (trial + 1));
        for (auto& v : s_) v = splitmix64(st);
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    // Unit-variance Gaussian samples, two per Box-Muller step.
    void gaussian(double* out, std::size_t n) {
        std::size_t i = 0;
        while (i < n) {
            const double u1 = (double(next() >> 11) + 1.0) * 0x1.0p-53;   // (0, 1]
            const double u2 = double(next() >> 11) * 0x1.0p-53;           // [0, 1)
            const double rad = std::sqrt(-2.0 * std::log(u1));
            const double ang = 2.0 * std::numbers::pi * u2;
            out[i++] = rad * std::cos(ang);
            if (i < n) out[i++] = rad * std::sin(ang);
        }
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

double stddev(std::span<const double> x) {
    if (x.empty()) return 0;
    double mean = 0;
    for (double v : x) mean += v;
    mean /= double(x.size());
    double ss = 0;
    for (double v : x) ss += (v - mean) * (v - mean);
    return std::sqrt(ss / double(x.size()));
}

void validate_ensemble(const EnsembleSettings& e) {
    if (e.trials < 1) throw SettingsError("ensemble EMD: trials must be at least 1");
    if (e.trials > kMaxEnsembleTrials)
        throw SettingsError("ensemble EMD: " + std::to_string(e.trials) +
                            " trials are more than the " + std::to_string(kMaxEnsembleTrials) +
                            " allowed (each trial is one whole EMD; 50 to 1000 are usual)");
    if (!(e.noise_amplitude >= 0) || !std::isfinite(e.noise_amplitude))
        throw SettingsError("ensemble EMD: noise amplitude must be >= 0");
}

void check_input(std::span<const double> x) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]))
            throw InputError("EMD", "sample " + std::to_string(i) + " is not a finite number");
}

struct Worker {
    detail::EmdWorkspace ws;
    std::vector<double> y, imf;
    void prepare(std::size_t n) {
        ws.prepare(n);
        if (y.size() < n) {
            y.resize(n);
            imf.resize(n);
        }
    }
};

// Runs compute(trial, buffer, worker) for trials 0..T-1 in parallel and accumulate(trial,
// buffer) strictly in trial order. At most max_concurrency()+1 buffers are alive.
template <class Buffer, class MakeBuffer, class Compute, class Accumulate>
void ordered_trials(int trials, MakeBuffer make_buffer, Compute compute, Accumulate accumulate) {
    tbb::enumerable_thread_specific<Worker> workers;
    std::mutex pool_mutex;
    std::vector<std::unique_ptr<Buffer>> pool;
    struct Job {
        int trial = 0;
        std::unique_ptr<Buffer> buf;
    };
    const std::size_t tokens = std::size_t(tbb::this_task_arena::max_concurrency()) + 1;
    // The jobs in flight are at most `tokens` consecutive trials (the last stage is serial in
    // order), so trial % tokens names a free slot. The slots own everything: when a trial
    // throws (cancellation) and TBB drops the items in flight, nothing leaks.
    std::vector<Job> slots(tokens);
    int next = 0;
    tbb::parallel_pipeline(
        tokens, tbb::make_filter<void, Job*>(tbb::filter_mode::serial_in_order,
                                             [&](tbb::flow_control& fc) -> Job* {
                                                 if (next >= trials) {
                                                     fc.stop();
                                                     return nullptr;
                                                 }
                                                 Job* job = &slots[std::size_t(next) % tokens];
                                                 job->trial = next++;
                                                 if (!job->buf) {
                                                     std::lock_guard lock(pool_mutex);
                                                     if (!pool.empty()) {
                                                         job->buf = std::move(pool.back());
                                                         pool.pop_back();
                                                     }
                                                 }
                                                 if (!job->buf) job->buf = make_buffer();
                                                 return job;
                                             }) &
                    tbb::make_filter<Job*, Job*>(tbb::filter_mode::parallel,
                                                 [&](Job* job) -> Job* {
                                                     compute(job->trial, *job->buf,
                                                             workers.local());
                                                     return job;
                                                 }) &
                    tbb::make_filter<Job*, void>(tbb::filter_mode::serial_in_order, [&](Job* job) {
                        accumulate(job->trial, *job->buf);
                        std::lock_guard lock(pool_mutex);
                        pool.push_back(std::move(job->buf));
                    }));
}

}   // namespace

// ---- EEMD -------------------------------------------------------------------------------------
// Each trial decomposes x + a*std(x)*w_i with the given settings, capped at K = imf_cap levels.
// Output IMF k is the mean over trials of their IMF k; a trial with fewer IMFs contributes zero
// there. The number of output IMFs is the largest trial IMF count. Output residue is the mean of
// the trial residues, so sum(IMFs) + residue = x + mean noise (approximately x).
Decomposition eemd(std::span<const double> x, const EmdSettings& settings,
                   const EnsembleSettings& ensemble, const Progress* progress) {
    detail::validate(settings);
    validate_ensemble(ensemble);
    check_input(x);
    const std::size_t n = x.size();
    const int K = detail::imf_cap(settings, n);
    const double amp = ensemble.noise_amplitude * stddev(x);
    const int T = ensemble.trials;
    Progress inner;
    if (progress) inner.cancel = progress->cancel;

    struct TrialOut {
        std::vector<double> rows;   // (K + 1) x n : IMFs then residue
        std::vector<ImfInfo> info;
    };
    std::vector<double> acc(std::size_t(K + 1) * n, 0.0);
    std::vector<double> sifts(std::size_t(K), 0.0);
    std::vector<char> capped(std::size_t(K), 0);
    int levels = 0;
    report(progress, "EEMD", 0.0);

    ordered_trials<TrialOut>(
        T,
        [&] {
            auto b = std::make_unique<TrialOut>();
            b->rows.resize(std::size_t(K + 1) * n);
            b->info.reserve(std::size_t(K));
            return b;
        },
        [&](int trial, TrialOut& out, Worker& w) {
            w.prepare(n);
            TrialRng rng(ensemble.seed, std::uint64_t(trial));
            double* y = w.y.data();
            rng.gaussian(y, n);
            for (std::size_t t = 0; t < n; ++t) y[t] = x[t] + amp * y[t];
            out.info.clear();
            std::span<const double> r(y, n);
            for (int level = 0; level < K; ++level) {
                ImfInfo info;
                std::span<double> row(out.rows.data() + std::size_t(level) * n, n);
                if (!detail::extract_imf(r, settings, w.ws, row, info, &inner)) break;
                for (std::size_t t = 0; t < n; ++t) y[t] -= row[t];
                out.info.push_back(info);
            }
            std::copy(y, y + n, out.rows.data() + std::size_t(K) * n);
        },
        [&](int trial, const TrialOut& out) {
            const int got = int(out.info.size());
            levels = std::max(levels, got);
            for (int level = 0; level < got; ++level) {
                double* a = acc.data() + std::size_t(level) * n;
                const double* b = out.rows.data() + std::size_t(level) * n;
                for (std::size_t t = 0; t < n; ++t) a[t] += b[t];
                sifts[std::size_t(level)] += out.info[std::size_t(level)].sifts;
                capped[std::size_t(level)] |= out.info[std::size_t(level)].hit_sift_cap;
            }
            double* a = acc.data() + std::size_t(K) * n;
            const double* b = out.rows.data() + std::size_t(K) * n;
            for (std::size_t t = 0; t < n; ++t) a[t] += b[t];
            report(progress, "EEMD", double(trial + 1) / double(T));
        });

    Decomposition d;
    d.settings_description = settings.describe() + "; EEMD " + std::to_string(T) +
                             " trials, noise " + std::to_string(ensemble.noise_amplitude) +
                             " x std, seed " + std::to_string(ensemble.seed);
    const double inv = 1.0 / double(T);
    d.residue.assign(acc.begin() + std::ptrdiff_t(std::size_t(K) * n), acc.end());
    for (double& v : d.residue) v *= inv;
    for (int level = 0; level < levels; ++level) {
        std::vector<double> imf(acc.begin() + std::ptrdiff_t(std::size_t(level) * n),
                                acc.begin() + std::ptrdiff_t(std::size_t(level + 1) * n));
        for (double& v : imf) v *= inv;
        ImfInfo info;
        info.sifts = int(std::lround(sifts[std::size_t(level)] * inv));
        info.hit_sift_cap = capped[std::size_t(level)] != 0;
        const auto c = detail::scan_extrema(imf, nullptr, nullptr, nullptr, nullptr);
        info.extrema = int(c.extrema());
        info.zero_crossings = int(c.zero_crossings);
        d.info.push_back(info);
        d.imfs.push_back(std::move(imf));
    }
    d.hit_imf_cap = levels == K && detail::has_enough_extrema(d.residue);
    report(progress, "EEMD", 1.0);
    return d;
}

// ---- CEEMDAN (improved, Colominas et al. 2014) -----------------------------------------------
//   r_0 = x;  r_k = < M(r_{k-1} + eps * std(r_{k-1}) * E_k(w_i) / std(E_1(w_i))) >_i,
//   d_k = r_{k-1} - r_k,
// where E_k(w) is the k-th EMD mode of trial i's white noise w_i and M(y) = y - E_1(y) is the
// local mean of y (y itself when y has too few extrema). Stops when r_k has fewer than 2 maxima
// or 2 minima, or at the IMF cap. Sum of d_k plus r_K telescopes to x.
Decomposition ceemdan(std::span<const double> x, const EmdSettings& settings,
                      const EnsembleSettings& ensemble, const Progress* progress) {
    detail::validate(settings);
    validate_ensemble(ensemble);
    check_input(x);
    const std::size_t n = x.size();
    const int K = detail::imf_cap(settings, n);
    const int T = ensemble.trials;
    Progress inner;
    if (progress) inner.cancel = progress->cancel;

    Decomposition d;
    d.settings_description = settings.describe() + "; CEEMDAN (Colominas 2014) " +
                             std::to_string(T) + " trials, noise " +
                             std::to_string(ensemble.noise_amplitude) + " x std, seed " +
                             std::to_string(ensemble.seed);
    // Per-trial state of the noise decomposition: the residue of w_i after the modes used so far.
    // T x N doubles at once: more than the machine's memory is said before it is asked for.
    const double need = double(T) * double(n) * sizeof(double);
    const double have = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
    if (have > 0 && need > have)
        throw InputError("CEEMDAN",
                         std::to_string(T) + " trials x " + std::to_string(n) + " samples need " +
                             std::to_string(static_cast<long long>(need / 1e6)) +
                             " MB for the noise realisations, more than this machine's " +
                             std::to_string(static_cast<long long>(have / 1e6)) +
                             " MB; use fewer trials or a shorter recording");
    std::vector<double> noise(std::size_t(T) * n);
    std::vector<double> noise_scale(std::size_t(T), 0.0);
    std::vector<char> noise_done(std::size_t(T), 0);
    for (int i = 0; i < T; ++i)
        TrialRng(ensemble.seed, std::uint64_t(i)).gaussian(noise.data() + std::size_t(i) * n, n);

    std::vector<double> r(x.begin(), x.end()), rnext(n);
    report(progress, "CEEMDAN", 0.0);
    for (int level = 1;; ++level) {
        check_cancel(progress);
        if (!detail::has_enough_extrema(r)) break;
        if (level > K) {
            d.hit_imf_cap = true;
            break;
        }
        const double beta = ensemble.noise_amplitude * stddev(r);
        std::fill(rnext.begin(), rnext.end(), 0.0);
        double sifts = 0;
        bool capped = false;
        struct Buf {
            std::vector<double> v;
            ImfInfo info;
            bool sifted = false;
        };
        ordered_trials<Buf>(
            T,
            [&] {
                auto b = std::make_unique<Buf>();
                b->v.resize(n);
                return b;
            },
            [&](int trial, Buf& out, Worker& w) {
                w.prepare(n);
                double* state = noise.data() + std::size_t(trial) * n;
                double* e = w.imf.data();
                bool have_mode = false;
                if (!noise_done[std::size_t(trial)]) {
                    ImfInfo ni;
                    have_mode = detail::extract_imf({state, n}, settings, w.ws, {e, n}, ni, &inner);
                    if (have_mode) {
                        for (std::size_t t = 0; t < n; ++t) state[t] -= e[t];
                        if (level == 1) {
                            const double s = stddev({e, n});
                            noise_scale[std::size_t(trial)] = s > 0 ? 1.0 / s : 0.0;
                        }
                    } else {
                        noise_done[std::size_t(trial)] = 1;
                    }
                }
                const double g = beta * noise_scale[std::size_t(trial)];
                double* y = w.y.data();
                for (std::size_t t = 0; t < n; ++t) y[t] = r[t] + (have_mode ? g * e[t] : 0.0);
                out.sifted = detail::extract_imf({y, n}, settings, w.ws, out.v, out.info, &inner);
                if (out.sifted)
                    for (std::size_t t = 0; t < n; ++t) out.v[t] = y[t] - out.v[t];
                else
                    std::copy(y, y + n, out.v.begin());
            },
            [&](int, const Buf& out) {
                for (std::size_t t = 0; t < n; ++t) rnext[t] += out.v[t];
                if (out.sifted) {
                    sifts += out.info.sifts;
                    capped |= out.info.hit_sift_cap;
                }
            });
        const double inv = 1.0 / double(T);
        std::vector<double> imf(n);
        for (std::size_t t = 0; t < n; ++t) {
            rnext[t] *= inv;
            imf[t] = r[t] - rnext[t];
        }
        ImfInfo info;
        info.sifts = int(std::lround(sifts * inv));
        info.hit_sift_cap = capped;
        const auto c = detail::scan_extrema(imf, nullptr, nullptr, nullptr, nullptr);
        info.extrema = int(c.extrema());
        info.zero_crossings = int(c.zero_crossings);
        d.info.push_back(info);
        d.imfs.push_back(std::move(imf));
        std::swap(r, rnext);
        report(progress, "CEEMDAN", std::min(0.99, double(level) / std::max(1, K - 1)));
    }
    d.residue = std::move(r);
    report(progress, "CEEMDAN", 1.0);
    return d;
}

}   // namespace gp
