// Monte-Carlo audit of the IEEE-952 coefficients: seeded known-truth gyro signals through the
// pipelines whose numbers users read (the CLI's `noise`: OADEV, 10 taus per decade, Greenhall
// EDF; EMDAV level 0: OADEV, octave grid, Greenhall EDF), both methods. For each coefficient:
// bias and spread of est/truth, spread against the reported sigma, the false-positive rate
// of absent terms and the false-null rate of terms the data clearly show.
//
// CI rows (the test slots) are small: a few short records each. The larger sweep is run by
// hand (docs/noise-coefficients.md, "Monte-Carlo sweep"):
//   GYROPRINT_NOISE_SWEEP=1 [GYROPRINT_NOISE_SWEEP_SEEDS=40] [GYROPRINT_NOISE_SWEEP_CACHE=DIR]
//   [GYROPRINT_NOISE_SWEEP_CASES=substring] build-noise/tests/tst_noise_montecarlo sweep
// The cache holds the curves (they do not depend on the decision rules), so a rerun after a
// change to core/src/noise only re-estimates.
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/noise/noise_coefficients.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

// ------------------------------------------------------------------ truth, IEEE units

// Independent unit factors (not IeeeUnits): 1 deg = pi/180 rad, 1 h = 3600 s.
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kArcsec = kDeg / 3600.0;
double q_si(double arcsec) { return arcsec * kArcsec; }
double n_si(double deg_sqrt_h) { return deg_sqrt_h * kDeg / 60.0; }   // /sqrt(h) = /(60 sqrt s)
double b_si(double deg_h) { return deg_h * kDeg / 3600.0; }
double k_si(double deg_h_sqrt_h) { return deg_h_sqrt_h * kDeg / (3600.0 * 60.0); }
double r_si(double deg_h2) { return deg_h2 * kDeg / (3600.0 * 3600.0); }

struct Case {
    const char* name;
    double rate_hz, duration_s;
    // Truth in IEEE units: arcsec, deg/sqrt(h), deg/h, deg/h/sqrt(h), deg/h^2 (0 = absent).
    double Q, N, B, K, R;
    // A sensor's internal filter on the whole rate (unit DC gain, so the truth is kept):
    // a moving average of ma_taps samples, and/or lp_order first-order low-passes at
    // lowpass_fs x the sample rate.
    int ma_taps = 0;
    double lowpass_fs = 0;
    int lp_order = 1;
};

constexpr const char* kTermNames[5] = {"Q", "N", "B", "K", "R"};

std::array<double, 5> truth_si(const Case& c) {
    return {q_si(c.Q), n_si(c.N), b_si(c.B), k_si(c.K), r_si(c.R)};
}

std::array<double, 5> truth_ieee(const Case& c) { return {c.Q, c.N, c.B, c.K, c.R}; }

double ieee_of(int j, double si) {
    switch (j) {
        case 0:
            return IeeeUnits::Q_arcsec(si);
        case 1:
            return IeeeUnits::N_deg_per_sqrt_h(si);
        case 2:
            return IeeeUnits::B_deg_per_h(si);
        case 3:
            return IeeeUnits::K_deg_per_h_per_sqrt_h(si);
        default:
            return IeeeUnits::R_deg_per_h2(si);
    }
}

const Coefficient& coef(const NoiseCoefficients& c, int j) { return noise_term(c, j); }

// IEEE 952 Allan variance of term j of the truth (the flicker term flat at (2 ln2/pi) B^2).
double term_avar(int j, const std::array<double, 5>& x, double tau) {
    switch (j) {
        case 0:
            return 3 * x[0] * x[0] / (tau * tau);
        case 1:
            return x[1] * x[1] / tau;
        case 2:
            return 2 * std::numbers::ln2 / std::numbers::pi * x[2] * x[2];
        case 3:
            return x[3] * x[3] * tau / 3;
        default:
            return x[4] * x[4] * tau * tau / 2;
    }
}

// What the data can show of a present term: its largest share of the true Allan variance
// over the taus with useful statistics, 3 tau0 .. T/8. >= 2/3: the term dominates a part
// of the curve ("visible": it must be reported); < 1/4: hidden under the others (a null is
// right, a number is judged by its error); in between: marginal (no requirement).
enum class Visibility { Absent, Hidden, Marginal, Visible };

Visibility visibility(const Case& c, int j) {
    const auto x = truth_si(c);
    if (x[std::size_t(j)] == 0) return Visibility::Absent;
    double best = 0;
    for (double tau = 3 / c.rate_hz; tau <= c.duration_s / 8; tau *= 1.05) {
        double total = 0;
        for (int t = 0; t < 5; ++t) total += term_avar(t, x, tau);
        best = std::max(best, term_avar(j, x, tau) / total);
    }
    return best >= 2.0 / 3 ? Visibility::Visible
           : best < 0.25   ? Visibility::Hidden
                           : Visibility::Marginal;
}

const char* visibility_name(Visibility v) {
    switch (v) {
        case Visibility::Absent:
            return "absent";
        case Visibility::Hidden:
            return "hidden";
        case Visibility::Marginal:
            return "marginal";
        default:
            return "visible";
    }
}

// ------------------------------------------------------------------ signals and curves

// Rate in rad/s: Q, N, K, R from synthesize_rate (each by its defining process), B from
// flicker_rate (a Gauss-Markov sum with a 1/f PSD, flat Allan deviation 0.664 B from
// 30 x 0.01 s to a tenth of 10 T, i.e. over the whole record), plus a constant bias.
std::vector<double> make_signal(const Case& c, std::uint64_t seed) {
    const auto x = truth_si(c);
    gp::test::SyntheticGyro g;
    g.rate_hz = c.rate_hz;
    g.Q = x[0];
    g.N = x[1];
    g.K = x[3];
    g.R = x[4];
    g.bias = 1e-3;
    const auto n = std::size_t(std::llround(c.rate_hz * c.duration_s));
    auto rate = gp::test::synthesize_rate(g, n, seed);
    if (x[2] > 0) {
        const auto fl =
            gp::test::flicker_rate(x[2], c.rate_hz, n, seed, 0.01, 10 * c.duration_s, 2);
        for (std::size_t i = 0; i < n; ++i) rate[i] += fl[i];
    }
    if (c.ma_taps > 1) {
        std::vector<double> y(n);
        double s = 0;
        for (std::size_t i = 0; i < n; ++i) {
            s += rate[i];
            if (i >= std::size_t(c.ma_taps)) s -= rate[i - std::size_t(c.ma_taps)];
            y[i] = s / double(std::min<std::size_t>(i + 1, std::size_t(c.ma_taps)));
        }
        rate.swap(y);
    }
    if (c.lowpass_fs > 0)
        for (int k = 0; k < c.lp_order; ++k) {
            const double a = std::exp(-2 * std::numbers::pi * c.lowpass_fs);
            double s = rate[0];
            for (double& v : rate) v = s = a * s + (1 - a) * v;
        }
    return rate;
}

enum class Pipeline { Cli, Emdav0 };
constexpr Pipeline kPipelines[2] = {Pipeline::Cli, Pipeline::Emdav0};
const char* pipeline_name(Pipeline p) { return p == Pipeline::Cli ? "cli" : "emdav0"; }

struct Curves {
    std::vector<DeviationPoint> cli, emdav0;   // rad/s
    NoiseOptions options;                      // the series' rounding floor
};

Curves compute_curves(const std::vector<double>& rate, double rate_hz) {
    Curves out;
    // The CLI path: analyse_series_noise's curve (10 per decade, confidence on).
    out.cli = analyse_series_noise(rate, rate_hz, RateUnit::RadPerSec, NoiseMethod::Fit).curve;
    // EMDAV level 0: the default (octave) grid, confidence on.
    DeviationOptions o{Estimator::Oadev, DataKind::Rate, 1.0 / rate_hz};
    o.confidence = true;
    out.emdav0 = compute_deviation(
        rate, make_tau_grid(TauGridSpec{}, max_averaging_factor(Estimator::Oadev, rate.size() + 1)),
        o);
    out.options = noise_options_for_series(rate, RateUnit::RadPerSec);
    return out;
}

void write_curve(std::ostream& s, const std::vector<DeviationPoint>& c) {
    s << c.size() << '\n';
    char buf[256];
    for (const auto& p : c) {
        std::snprintf(buf, sizeof buf, "%.17g %zu %zu %.17g %.17g %.17g %.17g %d\n", p.tau, p.m,
                      p.n, p.dev, p.dev_lo, p.dev_hi, p.edf, p.alpha);
        s << buf;
    }
}

bool read_curve(std::istream& s, std::vector<DeviationPoint>& c) {
    std::size_t k = 0;
    if (!(s >> k)) return false;
    c.resize(k);
    for (auto& p : c)
        if (!(s >> p.tau >> p.m >> p.n >> p.dev >> p.dev_lo >> p.dev_hi >> p.edf >> p.alpha))
            return false;
    return true;
}

// Curves of one realization, from the cache directory when given (and filled there).
Curves curves_for(const Case& c, std::uint64_t seed, const char* cache_dir) {
    std::string path;
    if (cache_dir && *cache_dir) {
        path = std::string(cache_dir) + "/" + c.name + "-" + std::to_string(seed) + ".curve";
        std::ifstream in(path);
        Curves k;
        if (in >> k.options.rate_abs_max >> k.options.samples && read_curve(in, k.cli) &&
            read_curve(in, k.emdav0))
            return k;
    }
    Curves k = compute_curves(make_signal(c, seed), c.rate_hz);
    if (!path.empty()) {
        std::ofstream out(path);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g %zu\n", k.options.rate_abs_max, k.options.samples);
        out << buf;
        write_curve(out, k.cli);
        write_curve(out, k.emdav0);
    }
    return k;
}

// ------------------------------------------------------------------ statistics

struct TermStats {
    int trials = 0, reported = 0;
    std::vector<double> rel;    // est / truth - 1 (present terms, when reported)
    std::vector<double> pull;   // (est - truth) / sigma
    std::vector<double> srel;   // sigma / truth
    int within_2sigma = 0, with_sigma = 0;
    double worst_fp_ieee = 0;   // largest spurious value (absent terms), IEEE units
};

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean(const std::vector<double>& v) {
    if (v.empty()) return std::nan("");
    double s = 0;
    for (double x : v) s += x;
    return s / double(v.size());
}

double stdev(const std::vector<double>& v) {
    if (v.size() < 2) return std::nan("");
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size() - 1));
}

// Robust spread (1.4826 x median absolute deviation): one wild trial does not hide the rest.
double mad_sigma(const std::vector<double>& v) {
    if (v.size() < 2) return std::nan("");
    const double m = median(v);
    std::vector<double> d;
    for (double x : v) d.push_back(std::abs(x - m));
    return 1.4826 * median(d);
}

struct CaseResult {
    // [pipeline][method][term]
    TermStats s[2][2][5];
};

CaseResult run_case(const Case& c, int seeds, std::uint64_t seed0, const char* cache_dir) {
    CaseResult out;
    const auto x = truth_si(c);
    for (int k = 0; k < seeds; ++k) {
        const std::uint64_t seed = seed0 + std::uint64_t(k);
        const Curves cv = curves_for(c, seed, cache_dir);
        for (int p = 0; p < 2; ++p) {
            for (int m = 0; m < 2; ++m) {
                const auto method = m == 0 ? NoiseMethod::Fit : NoiseMethod::Slope;
                NoiseOptions opt = cv.options;
                // Tuning: GYROPRINT_NOISE_SWEEP_OPTIONS="octave_correlation term_penalty
                // max_relative_sigma neighbour_z min_bias_share neighbour_z_walk max_slope_sigma".
                if (const char* e = std::getenv("GYROPRINT_NOISE_SWEEP_OPTIONS")) {
                    std::istringstream is(e);
                    is >> opt.octave_correlation >> opt.term_penalty >> opt.max_relative_sigma >>
                        opt.neighbour_z >> opt.min_bias_share >> opt.neighbour_z_walk >>
                        opt.max_slope_sigma;
                }
                // GYROPRINT_NOISE_SWEEP_PREVIOUS=1: the previous rules (the method alone on the
                // whole curve, no automatic taus, no read-off), for before/after tables.
                if (std::getenv("GYROPRINT_NOISE_SWEEP_PREVIOUS")) {
                    opt.auto_range = false;
                    opt.readoff = false;
                }
                const auto r = estimate_noise(p == 0 ? cv.cli : cv.emdav0, method, opt);
                for (int j = 0; j < 5; ++j) {
                    auto& st = out.s[p][m][j];
                    const auto& e = coef(r, j);
                    ++st.trials;
                    if (!e.value) continue;
                    ++st.reported;
                    const double truth = x[std::size_t(j)];
                    if (truth == 0) {
                        st.worst_fp_ieee = std::max(st.worst_fp_ieee, ieee_of(j, *e.value));
                        continue;
                    }
                    // Compared in IEEE units against the truth given in IEEE units.
                    st.rel.push_back(ieee_of(j, *e.value) / truth_ieee(c)[std::size_t(j)] - 1);
                    if (e.sigma && *e.sigma > 0) {
                        ++st.with_sigma;
                        st.pull.push_back((*e.value - truth) / *e.sigma);
                        st.srel.push_back(*e.sigma / truth);
                        if (std::abs(*e.value - truth) <= 2 * *e.sigma) ++st.within_2sigma;
                    }
                }
            }
        }
    }
    return out;
}

// One table row per (pipeline, method, term): see docs/noise-coefficients.md for the columns.
void print_case(const Case& c, const CaseResult& r, std::FILE* f) {
    for (int p = 0; p < 2; ++p)
        for (int m = 0; m < 2; ++m)
            for (int j = 0; j < 5; ++j) {
                const auto& st = r.s[p][m][j];
                const Visibility v = visibility(c, j);
                const double rate = double(st.reported) / std::max(1, st.trials);
                if (v == Visibility::Absent) {
                    std::fprintf(
                        f, "%-22s %-6s %-5s %s absent            reported %5.1f%%  worst %.3g\n",
                        c.name, pipeline_name(kPipelines[p]), m == 0 ? "fit" : "slope",
                        kTermNames[j], 100 * rate, st.worst_fp_ieee);
                    continue;
                }
                std::fprintf(
                    f,
                    "%-22s %-6s %-5s %s %-8s %8.3g reported %5.1f%%  bias(med) %+7.3f mean %+7.3f "
                    "sd %6.3f mad %6.3f  sigma/truth %6.3f  pull sd %6.2f mad %6.2f  in2s "
                    "%5.1f%%\n",
                    c.name, pipeline_name(kPipelines[p]), m == 0 ? "fit" : "slope", kTermNames[j],
                    visibility_name(v), truth_ieee(c)[std::size_t(j)], 100 * rate, median(st.rel),
                    mean(st.rel), stdev(st.rel), mad_sigma(st.rel), median(st.srel), stdev(st.pull),
                    mad_sigma(st.pull),
                    st.with_sigma ? 100.0 * st.within_2sigma / st.with_sigma : 0.0);
            }
    std::fflush(f);
}

// ------------------------------------------------------------------ cases

// Hand sweep: MEMS-like and FOG-like magnitudes, 100 Hz .. 2 kHz, 10 min .. 6 h (at most
// ~2.2e6 samples a record so the sweep stays modest on a shared machine).
const std::vector<Case> kSweep = {
    // name                   rate   duration   Q     N      B     K      R
    {"N-mems-100Hz-1h", 100, 3600, 0, 0.3, 0, 0, 0},
    {"N-fog-2kHz-10min", 2000, 600, 0, 0.005, 0, 0, 0},
    {"N-400Hz-1h", 400, 3600, 0, 0.05, 0, 0, 0},
    {"NK-100Hz-1e6", 100, 10000, 0, 0.1, 0, 2, 0},   // K region ~1.2 decades
    {"NK-fog-100Hz-6h", 100, 21600, 0, 0.005, 0, 0.05, 0},
    {"NK-mems-200Hz-2h", 200, 7200, 0, 0.2, 0, 2, 0},
    {"NK-weakK-100Hz-1h", 100, 3600, 0, 0.1, 0, 0.5, 0},   // K hidden
    {"NB-mems-100Hz-1h", 100, 3600, 0, 0.1, 3, 0, 0},
    {"NB-fog-100Hz-6h", 100, 21600, 0, 0.005, 0.02, 0, 0},
    {"NB-1kHz-30min", 1000, 1800, 0, 0.2, 5, 0, 0},
    {"NBK-fog-100Hz-6h", 100, 21600, 0, 0.005, 0.02, 0.01, 0},
    {"NBK-mems-100Hz-6h", 100, 21600, 0, 0.15, 2, 2, 0},
    {"NBK-mems-200Hz-2h", 200, 7200, 0, 0.05, 0.5, 2, 0},   // B marginal
    {"QN-fog-2kHz-10min", 2000, 600, 0.1, 0.005, 0, 0, 0},
    {"QN-mems-1kHz-30min", 1000, 1800, 1, 0.2, 0, 0, 0},
    {"NR-100Hz-1h", 100, 3600, 0, 0.1, 0, 0, 13},
    {"NR-fog-100Hz-6h", 100, 21600, 0, 0.005, 0, 0, 0.05},
    {"NBK-tactical-100Hz-6h", 100, 21600, 0, 0.01, 0.02, 0.05, 0},
    {"NKR-100Hz-1h", 100, 3600, 0, 0.1, 0, 5, 100},
    // Sensor-realistic: the same noises through internal filters.
    {"N-MA4-100Hz-1h", 100, 3600, 0, 0.3, 0, 0, 0, 4},
    {"N-LP0.05-100Hz-1h", 100, 3600, 0, 0.3, 0, 0, 0, 0, 0.05},
    {"N-LP2x0.4-400Hz-1h", 400, 3600, 0, 0.05, 0, 0, 0, 0, 0.4, 2},
    {"NB-MA8-100Hz-1h", 100, 3600, 0, 0.1, 3, 0, 0, 8},
    {"NB-adis-MA4-100Hz-2.8h", 100, 10000, 0, 2.5, 35, 0, 0, 4, 0.2},
    {"NK-LP0.2-200Hz-2h", 200, 7200, 0, 0.2, 0, 2, 0, 0, 0.2},
    {"NBK-MA2-100Hz-6h", 100, 21600, 0, 0.15, 2, 2, 0, 2},
    {"NR-LP0.1-100Hz-1h", 100, 3600, 0, 0.1, 0, 0, 13, 0, 0.1},
};

// CI rows: short records, same structure (each row a few hundred ms).
const std::vector<Case> kCi = {
    {"ci-N", 100, 1000, 0, 0.1, 0, 0, 0},
    {"ci-NK", 100, 2000, 0, 0.1, 0, 20, 0},   // K dominates from 31 s
    {"ci-NB", 100, 2000, 0, 0.1, 3, 0, 0},
    {"ci-NBK", 100, 2000, 0, 0.1, 3, 8, 0},
    {"ci-QN", 1000, 100, 0.5, 0.1, 0, 0, 0},
    {"ci-NR", 100, 1000, 0, 0.1, 0, 0, 300},
    {"ci-N-MA4", 100, 1000, 0, 0.1, 0, 0, 0, 4},
    {"ci-NB-LP", 100, 2000, 0, 0.1, 3, 0, 0, 0, 0.1},
};
constexpr int kCiSeeds = 6;

}   // namespace

class TstNoiseMonteCarlo : public QObject {
    Q_OBJECT
private slots:
    // The unit factors used here agree with IeeeUnits (a wrong factor would make both sides
    // of every comparison below wrong the same way).
    void independent_units() {
        QVERIFY(std::abs(IeeeUnits::N_deg_per_sqrt_h(n_si(0.1)) / 0.1 - 1) < 1e-14);
        QVERIFY(std::abs(IeeeUnits::B_deg_per_h(b_si(2)) / 2 - 1) < 1e-14);
        QVERIFY(std::abs(IeeeUnits::K_deg_per_h_per_sqrt_h(k_si(0.5)) / 0.5 - 1) < 1e-14);
        QVERIFY(std::abs(IeeeUnits::Q_arcsec(q_si(1)) - 1) < 1e-14);
        QVERIFY(std::abs(IeeeUnits::R_deg_per_h2(r_si(10)) / 10 - 1) < 1e-14);
    }

    // The generators follow IEEE 952: N^2/tau, K^2 tau/3 and the flicker floor 0.664 B, on
    // the mean Allan variance of a few realizations (CI pipeline curve).
    void generators_follow_ieee952() {
        const Case c{"gen", 100, 4000, 0, 0.1, 0, 2, 0};
        const Case b{"genB", 100, 4000, 0, 0, 3, 0, 0};
        for (const Case* k : {&c, &b}) {
            const auto x = truth_si(*k);
            std::vector<double> sum, taus, edf;
            const int reps = 4;
            for (int s = 0; s < reps; ++s) {
                const auto cv = compute_curves(make_signal(*k, 100 + std::uint64_t(s)), k->rate_hz);
                if (sum.empty()) sum.assign(cv.cli.size(), 0.0);
                taus.clear();
                edf.clear();
                for (std::size_t i = 0; i < cv.cli.size(); ++i) {
                    sum[i] += cv.cli[i].dev * cv.cli[i].dev / reps;
                    taus.push_back(cv.cli[i].tau);
                    edf.push_back(cv.cli[i].edf);
                }
            }
            for (std::size_t i = 0; i < taus.size(); ++i) {
                if (taus[i] < 0.5 || taus[i] > 200) continue;
                double model = 0;
                for (int t = 0; t < 5; ++t) model += term_avar(t, x, taus[i]);
                // 4 sigma of the mean of `reps` chi-square estimates (var 2/edf each).
                const double tol = 4 * std::sqrt(2.0 / (reps * edf[i]));
                QVERIFY2(std::abs(sum[i] / model - 1) < tol,
                         qPrintable(QString("%1 tau %2: avar / IEEE-952 model = %3")
                                        .arg(k->name)
                                        .arg(taus[i])
                                        .arg(sum[i] / model)));
            }
        }
    }

    // Small CI sweep: absent terms null (fit, CLI pipeline: at most one false positive per
    // term over all rows), visible terms reported, bias within the spread.
    void ci_rows_data() {
        QTest::addColumn<int>("row");
        for (std::size_t i = 0; i < kCi.size(); ++i) QTest::newRow(kCi[i].name) << int(i);
    }
    void ci_rows() {
        QFETCH(int, row);
        const Case& c = kCi[std::size_t(row)];
        const auto r = run_case(c, kCiSeeds, 1000, nullptr);
        print_case(c, r, stdout);
        for (int p = 0; p < 2; ++p)
            for (int m = 0; m < 2; ++m)
                for (int j = 0; j < 5; ++j) {
                    const auto& st = r.s[p][m][j];
                    const Visibility v = visibility(c, j);
                    const QString what = QString("%1 %2 %3 %4")
                                             .arg(c.name, pipeline_name(kPipelines[p]),
                                                  m == 0 ? "fit" : "slope", kTermNames[j]);
                    if (v == Visibility::Absent) {
                        QVERIFY2(st.reported <= 1,
                                 qPrintable(what + QString(": %1 false positives in %2")
                                                       .arg(st.reported)
                                                       .arg(st.trials)));
                    } else if (v == Visibility::Visible && m == 0) {
                        QVERIFY2(
                            st.reported >= st.trials - 1,
                            qPrintable(
                                what +
                                QString(": reported %1 of %2").arg(st.reported).arg(st.trials)));
                        const double bias = median(st.rel);
                        QVERIFY2(std::abs(bias) < 0.25,
                                 qPrintable(what + QString(": median rel err %1").arg(bias)));
                    }
                }
    }

    // The hand sweep (skipped unless GYROPRINT_NOISE_SWEEP is set).
    void sweep() {
        if (!std::getenv("GYROPRINT_NOISE_SWEEP"))
            QSKIP("set GYROPRINT_NOISE_SWEEP=1 to run the Monte-Carlo sweep");
        const char* s = std::getenv("GYROPRINT_NOISE_SWEEP_SEEDS");
        const int seeds = s ? std::max(1, std::atoi(s)) : 40;
        const char* only = std::getenv("GYROPRINT_NOISE_SWEEP_CASES");
        const char* cache = std::getenv("GYROPRINT_NOISE_SWEEP_CACHE");
        for (const auto& c : kSweep) {
            if (only && std::string(c.name).find(only) == std::string::npos) continue;
            print_case(c, run_case(c, seeds, 1, cache), stdout);
        }
    }
};

QTEST_APPLESS_MAIN(TstNoiseMonteCarlo)
#include "tst_noise_montecarlo.moc"
