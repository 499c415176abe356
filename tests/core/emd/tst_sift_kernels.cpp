// The vectorised sift kernels (core/src/emd/sift_kernels.cpp: AVX-512, AVX2, scalar) against
// each other and against plain loops written here: the extrema scan (every tail length, the
// plateau/zero fallback), and whole decompositions under every stop rule must agree bit for
// bit between all instruction-set levels this CPU offers. tst_emd_reference checks the
// best level against an independent plain EMD; together every level is covered.
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include <tbb/global_control.h>

#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emd/extrema.hpp"
#include "synthetic.hpp"
#include "team_guard.hpp"

namespace gp::detail {
int force_simd_level(int level);   // core/src/emd/emd_detail.hpp (not installed)
}

using namespace gp;
using Vec = std::vector<double>;

namespace {

using TeamGuard = test::TeamThreshold;

// Restores the best level when a test function ends (also on a failed QVERIFY).
struct LevelGuard {
    int best;
    LevelGuard() : best(detail::force_simd_level(99)) { detail::force_simd_level(best); }
    ~LevelGuard() { detail::force_simd_level(best); }
    // The levels available here: the best one and every lower one.
    std::vector<int> levels() const {
        std::vector<int> l;
        for (int k = 0; k <= best; ++k) l.push_back(k);
        return l;
    }
};

bool same_bits(const Vec& a, const Vec& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_decomposition(const Decomposition& a, const Decomposition& b) {
    if (a.imf_count() != b.imf_count() || a.imfs.size() != b.imfs.size()) return false;
    for (std::size_t k = 0; k < a.imfs.size(); ++k)
        if (!same_bits(a.imfs[k], b.imfs[k])) return false;
    for (std::size_t k = 0; k < a.info.size(); ++k)
        if (a.info[k].sifts != b.info[k].sifts || a.info[k].extrema != b.info[k].extrema ||
            a.info[k].zero_crossings != b.info[k].zero_crossings ||
            a.info[k].hit_sift_cap != b.info[k].hit_sift_cap)
            return false;
    return same_bits(a.residue, b.residue);
}

// Strict interior extrema and sign changes, the obvious way (x without plateaus or zeros).
void plain_extrema(const Vec& x, Vec& mp, Vec& mv, Vec& np, Vec& nv, std::size_t& zc) {
    mp.clear();
    mv.clear();
    np.clear();
    nv.clear();
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
        if (x[i] > x[i - 1] && x[i] > x[i + 1]) {
            mp.push_back(double(i));
            mv.push_back(x[i]);
        }
        if (x[i] < x[i - 1] && x[i] < x[i + 1]) {
            np.push_back(double(i));
            nv.push_back(x[i]);
        }
    }
    zc = 0;
    for (std::size_t i = 1; i < x.size(); ++i) zc += (x[i] < 0) != (x[i - 1] < 0);
}

// FNV-1a over the bytes of every IMF and the residue.
std::uint64_t bit_hash(const Decomposition& d) {
    std::uint64_t h = 1469598103934665603ull;
    auto add = [&h](const Vec& v) {
        for (double x : v) {
            std::uint64_t b;
            std::memcpy(&b, &x, 8);
            for (int k = 0; k < 8; ++k) {
                h ^= (b >> (8 * k)) & 0xff;
                h *= 1099511628211ull;
            }
        }
    };
    for (const auto& m : d.imfs) add(m);
    add(d.residue);
    return h;
}

Vec chirp(std::size_t n) {
    Vec x(n);
    for (std::size_t t = 0; t < n; ++t) {
        const double u = double(t) / double(n);
        x[t] = std::sin(2 * std::numbers::pi * (5 + 400 * u) * u) +
               0.3 * std::sin(0.01 * double(t)) + 0.05;
    }
    return x;
}

}   // namespace

class TstSiftKernels : public QObject {
    Q_OBJECT
private slots:
    void levelsAreClamped() {
        LevelGuard g;
        QVERIFY(g.best >= 0 && g.best <= 2);
        QCOMPARE(detail::force_simd_level(-5), g.best);
        QCOMPARE(detail::force_simd_level(g.best), 0);
    }

    // Every length 3..70 (all vector tails of the 4- and 8-wide scans) on noise, and on a
    // signal with alternating up/down steps (an extremum at every interior sample).
    void extremaScanEveryLength() {
        LevelGuard g;
        for (int level : g.levels()) {
            detail::force_simd_level(level);
            for (std::size_t n = 3; n <= 70; ++n) {
                for (int kind = 0; kind < 2; ++kind) {
                    Vec x = test::white_noise(n, 100 + n);
                    if (kind == 1)
                        for (std::size_t t = 0; t < n; ++t)
                            x[t] = (t % 2 ? 1.0 : -1.0) * (1.0 + 0.01 * double(t));
                    Vec mp, mv, np, nv, rp, rv, rq, rw;
                    std::size_t zc = 0;
                    plain_extrema(x, rp, rv, rq, rw, zc);
                    find_extrema(x, mp, mv, np, nv);
                    QVERIFY2(
                        same_bits(mp, rp) && same_bits(mv, rv) && same_bits(np, rq) &&
                            same_bits(nv, rw),
                        qPrintable(QString("level %1 n %2 kind %3").arg(level).arg(n).arg(kind)));
                    QCOMPARE(count_zero_crossings(x), zc);
                    QCOMPARE(count_extrema(x), rp.size() + rq.size());
                }
            }
        }
    }

    // A plateau or an exact zero anywhere (also deep inside a vector block) must send the scan
    // to the plateau-aware path: a plateau maximum sits at the middle of the run.
    void extremaScanFallsBackOnPlateausAndZeros() {
        LevelGuard g;
        for (int level : g.levels()) {
            detail::force_simd_level(level);
            for (std::size_t at : {std::size_t(1), std::size_t(9), std::size_t(37)}) {
                Vec x(50);
                for (std::size_t t = 0; t < x.size(); ++t) x[t] = 1.0 + std::sin(0.3 * double(t));
                // Plateau of three equal samples at a maximum.
                x[at] = 5.0;
                x[at + 1] = 5.0;
                x[at + 2] = 5.0;
                Vec mp, mv, np, nv;
                find_extrema(x, mp, mv, np, nv);
                bool found = false;
                for (std::size_t k = 0; k < mp.size(); ++k)
                    if (mp[k] == double(at) + 1.0 && mv[k] == 5.0) found = true;
                QVERIFY2(found, qPrintable(QString("level %1 plateau at %2").arg(level).arg(at)));
                // An exact zero between a positive and a negative sample is one crossing.
                Vec y = {1, 2, 3, 2, 1, 0.5, 0.0, -1, -2, -1, -0.5, 1, 2, 3, 4, 5, 4, 3, 2, 1};
                QCOMPARE(count_zero_crossings(y), std::size_t(2));
            }
        }
    }

    // Whole decompositions: every stop rule (the SD rules use the SD sums and, with local
    // refinement, the weighted mean), white noise of lengths around the vector widths and a
    // chirp; all levels bit for bit equal to the scalar one.
    void decompositionsIdenticalAtEveryLevel() {
        LevelGuard g;
        std::vector<EmdSettings> rules(6);
        rules[0].rule = StopRule::FixedSifts;
        rules[1].rule = StopRule::SdWithImfCondition;   // local refinement on
        rules[2].rule = StopRule::Sd;
        rules[3].rule = StopRule::SNumber;
        rules[4].rule = StopRule::Rilling;
        rules[5].rule = StopRule::FixedThenImf;   // default: linear-envelope local sifts
        std::vector<Vec> inputs = {test::white_noise(1000, 3), test::white_noise(4099, 4),
                                   test::white_noise(20003, 5), chirp(5000)};
        for (const auto& s : rules) {
            for (const auto& x : inputs) {
                detail::force_simd_level(0);
                const Decomposition ref = emd(x, s);
                for (int level : g.levels()) {
                    detail::force_simd_level(level);
                    const Decomposition d = emd(x, s);
                    QVERIFY2(same_decomposition(d, ref), qPrintable(QString("level %1 rule %2 n %3")
                                                                        .arg(level)
                                                                        .arg(int(s.rule))
                                                                        .arg(x.size())));
                }
            }
        }
    }

    // SD + IMF condition with local refinement (the default when these hashes were taken, pinned
    // here; these cases reach the refinement: the
    // hashes differ with it off) against the scalar implementation before the vector kernels
    // (commit 01840c8, built separately on 2026-12-13): IMF count, sift count and the bits of
    // every IMF and the residue. Guards the SD sums' order and the blocked weights.
    void defaultRuleMatchesPreSimdImplementation() {
        LevelGuard g;
        struct Case {
            std::size_t n;
            std::uint64_t seed;
            std::size_t imfs;
            int sifts;
            std::uint64_t hash;
        };
        const Case cases[] = {{1000, 3, 7, 16, 0x62fd0e31d94f7947ull},
                              {20003, 5, 10, 59, 0xacd1f6b6b7ca90b0ull},
                              {100000, 6, 12, 106, 0xc8e9f0c55398fcdfull}};
        for (int level : g.levels()) {
            detail::force_simd_level(level);
            for (const Case& c : cases) {
                EmdSettings sd_imf;
                sd_imf.rule = StopRule::SdWithImfCondition;
                const Decomposition d = emd(test::white_noise(c.n, c.seed), sd_imf);
                int sifts = 0;
                for (const auto& i : d.info) sifts += i.sifts;
                QCOMPARE(d.imf_count(), c.imfs);
                QCOMPARE(sifts, c.sifts);
                QVERIFY2(bit_hash(d) == c.hash,
                         qPrintable(QString("level %1 n %2").arg(level).arg(c.n)));
            }
        }
    }

    // Two-thread sifts (halves of the signal, the seam samples scanned afterwards, the two
    // envelope solves on two threads) against the one-thread sift, bit for bit: fixed 10 and the
    // default rule (the SD sums stay one chain) plus S-number and Rilling, lengths around the
    // seam and block sizes (odd ones too), signals with an extremum exactly at the seam samples
    // n/2 - 1, n/2 and n/2 + 1, a plateau across the seam (general-scan fallback), at every
    // SIMD level and with one and two TBB threads.
    void twoThreadSiftMatchesSerial() {
        LevelGuard g;
        TeamGuard tg(0);
        std::vector<EmdSettings> rules(5);
        rules[0].rule = StopRule::FixedSifts;
        rules[1].rule = StopRule::SdWithImfCondition;
        rules[2].rule = StopRule::SNumber;
        rules[3].rule = StopRule::Rilling;
        rules[4].rule = StopRule::FixedThenImf;
        std::vector<Vec> inputs;
        for (std::size_t n :
             {std::size_t(4), std::size_t(5), std::size_t(17), std::size_t(1000), std::size_t(2049),
              std::size_t(4099), std::size_t(20003), std::size_t(65537)})
            inputs.push_back(test::white_noise(n, 40 + n));
        for (std::ptrdiff_t shift : {-1, 0, 1}) {
            for (std::size_t n : {std::size_t(10001), std::size_t(10002)}) {
                Vec x = test::white_noise(n, 77);
                const std::size_t at = std::size_t(std::ptrdiff_t(n / 2) + shift);
                x[at] = 10.0;   // a maximum exactly at (or next to) the seam
                x[at + 3] = -10.0;
                inputs.push_back(x);
            }
        }
        {
            Vec x = test::white_noise(8000, 78);
            x[3999] = x[4000] = x[4001] = 7.0;   // a plateau maximum across the seam
            inputs.push_back(x);
        }
        const std::size_t helper0 = detail::team_helper_parts();
        for (int threads : {2, 1}) {
            tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                                   std::size_t(threads));
            for (int level : g.levels()) {
                // Two-thread sifts exist at the vector levels; one thread: the best level.
                if (level == 0 || (threads == 1 && level != g.best)) continue;
                detail::force_simd_level(level);
                for (std::size_t r = 0; r < rules.size(); ++r) {
                    for (const auto& x : inputs) {
                        detail::force_team_min_samples(~std::size_t(0));
                        const Decomposition ref = emd(x, rules[r]);
                        detail::force_team_min_samples(0);
                        const Decomposition d = emd(x, rules[r]);
                        QVERIFY2(same_decomposition(d, ref),
                                 qPrintable(QString("threads %1 level %2 rule %3 n %4")
                                                .arg(threads)
                                                .arg(level)
                                                .arg(r)
                                                .arg(x.size())));
                    }
                }
            }
        }
        // Not asserted (a loaded machine may keep the worker busy): how often the helper ran.
        qInfo("halves run by the helper thread: %zu", detail::team_helper_parts() - helper0);
    }

    // The default-rule hashes above with two-thread sifts from 0 samples on.
    void defaultRuleHashesWithTwoThreadSifts() {
        TeamGuard tg(0);
        defaultRuleMatchesPreSimdImplementation();
    }
};

QTEST_APPLESS_MAIN(TstSiftKernels)
#include "tst_sift_kernels.moc"
