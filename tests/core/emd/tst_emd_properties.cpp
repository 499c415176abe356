// EMD properties: completeness, true IMFs, tone separation, dyadic filter bank on white noise,
// scale invariance, sift counts, sink/keep_imfs, cancellation.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gyroprint/emd/emd.hpp"
#include "gyroprint/emd/extrema.hpp"
#include "synthetic.hpp"

namespace {

double max_abs(const std::vector<double>& x) {
    double m = 0;
    for (double v : x) m = std::max(m, std::fabs(v));
    return m;
}

double reconstruction_error(const gp::Decomposition& d, const std::vector<double>& x) {
    double e = 0;
    for (std::size_t t = 0; t < x.size(); ++t) {
        double s = d.residue[t];
        for (const auto& imf : d.imfs) s += imf[t];
        e = std::max(e, std::fabs(s - x[t]));
    }
    return e / max_abs(x);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b, std::size_t lo,
                   std::size_t hi) {
    double ma = 0, mb = 0;
    for (std::size_t t = lo; t < hi; ++t) ma += a[t], mb += b[t];
    ma /= double(hi - lo);
    mb /= double(hi - lo);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t t = lo; t < hi; ++t) {
        sab += (a[t] - ma) * (b[t] - mb);
        saa += (a[t] - ma) * (a[t] - ma);
        sbb += (b[t] - mb) * (b[t] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

std::vector<double> noise_with_trend(std::size_t n) {
    auto x = gp::test::white_noise(n, 42);
    for (std::size_t t = 0; t < n; ++t) x[t] += 1e-3 * double(t) + std::sin(double(t) * 0.002);
    return x;
}

gp::EmdSettings rule(gp::StopRule r) {
    gp::EmdSettings s;
    s.rule = r;
    return s;
}

bool is_imf(std::span<const double> imf) {
    const auto e = gp::count_extrema(imf), z = gp::count_zero_crossings(imf);
    return (e > z ? e - z : z - e) <= 1;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Median over k of period(IMF k+1) / period(IMF k), the last two IMFs left out (too few
// oscillations to measure); period = 2N / count (count = zero crossings or extrema).
double median_period_ratio(const gp::Decomposition& d, std::size_t n, bool extrema) {
    std::vector<double> period, ratio;
    for (const auto& imf : d.imfs)
        period.push_back(2.0 * double(n) /
                         double(extrema ? gp::count_extrema(imf) : gp::count_zero_crossings(imf)));
    for (std::size_t k = 1; k + 2 < period.size(); ++k) ratio.push_back(period[k] / period[k - 1]);
    return median(ratio);
}

}   // namespace

class TstEmdProperties : public QObject {
    Q_OBJECT
private slots:
    void completenessEveryRule();
    void defaultRuleGivesTrueImfs();
    void defaultRuleDyadicTrueImfs_data();
    void defaultRuleDyadicTrueImfs();
    void defaultRuleSiftsBoundedInN();
    void sdAloneIsNotEnough();
    void twoToneSeparates();
    void whiteNoiseDyadic_data();
    void whiteNoiseDyadic();
    void scaleInvariance_data();
    void scaleInvariance();
    void fixedSiftsExact();
    void siftCapFlagged();
    void imfCapFlagged();
    void sinkWithoutKeeping();
    void quantizedInput();
    void cancellation();
    void defaultMaxImfs();
    void describeNamesParameters();
    void rejectsBadInput();
};

void TstEmdProperties::completenessEveryRule() {
    const auto x = noise_with_trend(5000);
    for (auto r : {gp::StopRule::SdWithImfCondition, gp::StopRule::Sd, gp::StopRule::SNumber,
                   gp::StopRule::FixedSifts, gp::StopRule::Rilling, gp::StopRule::FixedThenImf}) {
        for (auto kind : {gp::SplineKind::Natural, gp::SplineKind::NotAKnot}) {
            auto s = rule(r);
            s.spline = kind;
            const auto d = gp::emd(x, s);
            QVERIFY(d.imf_count() >= 5);
            QCOMPARE(d.imfs.size(), d.info.size());
            QVERIFY2(reconstruction_error(d, x) < 1e-12,
                     qPrintable(QString::fromStdString(s.describe())));
        }
    }
}

void TstEmdProperties::defaultRuleGivesTrueImfs() {
    for (std::size_t n : {std::size_t(10000), std::size_t(100000)}) {
        const auto x = gp::test::white_noise(n, 5);
        const auto d = gp::emd(x, gp::EmdSettings{});
        QVERIFY(d.imf_count() >= 8);
        for (std::size_t k = 0; k < d.imf_count(); ++k) {
            QVERIFY2(is_imf(d.imfs[k]), qPrintable(QString("n=%1 IMF %2").arg(n).arg(k + 1)));
            QVERIFY(!d.info[k].hit_sift_cap);
            QCOMPARE(std::size_t(d.info[k].extrema), gp::count_extrema(d.imfs[k]));
            QCOMPARE(std::size_t(d.info[k].zero_crossings), gp::count_zero_crossings(d.imfs[k]));
        }
    }
}

void TstEmdProperties::defaultRuleDyadicTrueImfs_data() {
    QTest::addColumn<int>("seed");
    for (int seed : {1, 2, 3, 4, 5})
        QTest::newRow(qPrintable(QString("seed %1").arg(seed))) << seed;
}

void TstEmdProperties::defaultRuleDyadicTrueImfs() {
    // The default rule on white noise: true IMFs AND the dyadic filter bank (Flandrin, Wu &
    // Huang: each IMF's mean period twice the previous one). Measured over seeds 1..5 at 1e5:
    // ratios 1.99-2.03 (zero crossings and extrema alike); SD + IMF condition gives 2.40 and
    // 10 fixed sifts 2.00 with half the IMFs failing the IMF condition.
    QFETCH(int, seed);
    const std::size_t n = 100000;
    const auto x = gp::test::white_noise(n, std::uint64_t(seed));
    const auto d = gp::emd(x, gp::EmdSettings{});
    QVERIFY(d.imf_count() >= 12);
    for (std::size_t k = 0; k < d.imf_count(); ++k) {
        QVERIFY2(is_imf(d.imfs[k]), qPrintable(QString("IMF %1: %2 extrema, %3 zero crossings")
                                                   .arg(k + 1)
                                                   .arg(gp::count_extrema(d.imfs[k]))
                                                   .arg(gp::count_zero_crossings(d.imfs[k]))));
        QVERIFY(!d.info[k].hit_sift_cap);
    }
    for (bool extrema : {false, true}) {
        const double r = median_period_ratio(d, n, extrema);
        QVERIFY2(r >= 1.9 && r <= 2.1, qPrintable(QString("median period ratio (%1) %2")
                                                      .arg(extrema ? "extrema" : "zero crossings")
                                                      .arg(r)));
    }
}

void TstEmdProperties::defaultRuleSiftsBoundedInN() {
    // Cost per sample flat in N: the local sifts after the fixed ones must not grow with N.
    // Measured (seeds 1-3): 10.0 sifts/IMF at 1e4, 11.8 at 1e6, at most 16 for one IMF;
    // SD + IMF condition: 4.2 at 1e4, 17.4 at 1e6.
    const gp::EmdSettings s;
    auto sifts = [&s](std::size_t n, int* most) {
        const auto d = gp::emd(gp::test::white_noise(n, 3), s, nullptr, {}, false);
        long total = 0;
        *most = 0;
        for (const auto& i : d.info) {
            total += i.sifts;
            *most = std::max(*most, i.sifts);
            if (i.hit_sift_cap) return -1.0;
        }
        return double(total) / double(d.imf_count());
    };
    int most_small = 0, most_large = 0;
    const double small = sifts(10000, &most_small), large = sifts(1000000, &most_large);
    QVERIFY2(small > 0 && large > 0, "an IMF hit the sift cap");
    QVERIFY2(large / small <= 1.5,
             qPrintable(QString("sifts/IMF %1 at 1e4, %2 at 1e6").arg(small).arg(large)));
    QVERIFY2(most_large <= 3 * s.fixed_sifts,
             qPrintable(QString("%1 sifts for one IMF at 1e6").arg(most_large)));
}

void TstEmdProperties::sdAloneIsNotEnough() {
    // Documents the measured fact the default is designed around: SD < 0.2 alone stops after a
    // few sifts and leaves IMF1 with many riding waves.
    const auto x = gp::test::white_noise(20000, 8);
    auto s = rule(gp::StopRule::Sd);
    s.max_imfs = 1;
    const auto d = gp::emd(x, s);
    QVERIFY(d.info[0].sifts <= 5);
    QVERIFY(!is_imf(d.imfs[0]));
}

void TstEmdProperties::twoToneSeparates() {
    const double fs = 100;
    const std::size_t n = 2000;   // 20 s
    std::vector<double> x(n), slow(n), fast(n);
    for (std::size_t t = 0; t < n; ++t) {
        const double tt = double(t) / fs;
        slow[t] = std::sin(2 * std::numbers::pi * 1.0 * tt);
        fast[t] = 0.3 * std::sin(2 * std::numbers::pi * 13.0 * tt);
        x[t] = slow[t] + fast[t];
    }
    for (auto r : {gp::StopRule::SdWithImfCondition, gp::StopRule::Rilling, gp::StopRule::SNumber,
                   gp::StopRule::FixedThenImf}) {
        const auto d = gp::emd(x, rule(r));
        QVERIFY(d.imf_count() >= 2);
        const std::size_t lo = n / 10, hi = n - n / 10;
        const double c1 = correlation(d.imfs[0], fast, lo, hi);
        const double c2 = correlation(d.imfs[1], slow, lo, hi);
        QVERIFY2(c1 > 0.99, qPrintable(QString("IMF1 vs 13 Hz: %1").arg(c1)));
        QVERIFY2(c2 > 0.99, qPrintable(QString("IMF2 vs 1 Hz: %1").arg(c2)));
    }
}

void TstEmdProperties::whiteNoiseDyadic_data() {
    QTest::addColumn<int>("n");
    QTest::newRow("1e4") << 10000;
    QTest::newRow("3e4") << 30000;
    QTest::newRow("1e5") << 100000;
}

void TstEmdProperties::whiteNoiseDyadic() {
    // Flandrin / Wu & Huang: with ~10 sifts per IMF, EMD acts on white noise as a dyadic filter
    // bank: mean periods roughly double and about log2(N) IMFs come out.
    QFETCH(int, n);
    const auto x = gp::test::white_noise(std::size_t(n), 99);
    auto s = rule(gp::StopRule::FixedSifts);
    s.fixed_sifts = 10;
    const auto d = gp::emd(x, s);
    const double l2 = std::log2(double(n));
    QVERIFY2(std::fabs(double(d.imf_count()) - l2) <= 3,
             qPrintable(QString("%1 IMFs, log2 N = %2").arg(d.imf_count()).arg(l2)));
    std::vector<double> period;
    for (const auto& imf : d.imfs)
        period.push_back(2.0 * double(n) / double(gp::count_zero_crossings(imf)));
    // Ratios over IMFs with at least ~40 zero crossings (the last ones are too short to measure).
    int checked = 0;
    for (std::size_t k = 1; k < period.size(); ++k) {
        if (gp::count_zero_crossings(d.imfs[k]) < 40) break;
        const double ratio = period[k] / period[k - 1];
        QVERIFY2(ratio > 1.6 && ratio < 2.6,
                 qPrintable(QString("IMF %1/%2: %3").arg(k + 1).arg(k).arg(ratio)));
        ++checked;
    }
    QVERIFY(checked >= 5);
}

void TstEmdProperties::scaleInvariance_data() {
    QTest::addColumn<double>("a");
    QTest::addColumn<int>("ruleIndex");
    for (double a : {1e-4, 1e4, 0.125}) {
        for (int r : {0, 1, 2, 3, 4, 5})
            QTest::newRow(qPrintable(QString("a=%1 rule=%2").arg(a).arg(r))) << a << r;
    }
}

void TstEmdProperties::scaleInvariance() {
    QFETCH(double, a);
    QFETCH(int, ruleIndex);
    const auto x = noise_with_trend(8000);
    std::vector<double> ax(x.size());
    for (std::size_t t = 0; t < x.size(); ++t) ax[t] = a * x[t];
    const auto s = rule(static_cast<gp::StopRule>(ruleIndex));
    const auto d = gp::emd(x, s), da = gp::emd(ax, s);
    QCOMPARE(da.imf_count(), d.imf_count());
    const double scale = max_abs(x);
    for (std::size_t k = 0; k < d.imf_count(); ++k) {
        QCOMPARE(da.info[k].sifts, d.info[k].sifts);
        for (std::size_t t = 0; t < x.size(); ++t)
            QVERIFY(std::fabs(da.imfs[k][t] / a - d.imfs[k][t]) <= 1e-9 * scale);
    }
}

void TstEmdProperties::fixedSiftsExact() {
    const auto x = gp::test::white_noise(6000, 3);
    auto s = rule(gp::StopRule::FixedSifts);
    s.fixed_sifts = 7;
    s.max_sifts = 3;   // the fixed count wins over the generic cap
    const auto d = gp::emd(x, s);
    QVERIFY(d.imf_count() >= 8);
    for (const auto& i : d.info) {
        QCOMPARE(i.sifts, 7);
        QVERIFY(!i.hit_sift_cap);
    }
}

void TstEmdProperties::siftCapFlagged() {
    const auto x = gp::test::white_noise(3000, 4);
    auto s = rule(gp::StopRule::Sd);
    s.sd_threshold = 1e-30;
    s.max_sifts = 3;
    const auto d = gp::emd(x, s);
    QVERIFY(d.imf_count() >= 5);
    for (const auto& i : d.info) {
        QCOMPARE(i.sifts, 3);
        QVERIFY(i.hit_sift_cap);
    }
}

void TstEmdProperties::imfCapFlagged() {
    const auto x = gp::test::white_noise(4000, 5);
    auto s = rule(gp::StopRule::FixedSifts);
    s.max_imfs = 3;
    const auto d = gp::emd(x, s);
    QCOMPARE(d.imf_count(), std::size_t(3));
    QVERIFY(d.hit_imf_cap);
    QVERIFY(reconstruction_error(d, x) < 1e-12);
    s.max_imfs = 0;
    const auto full = gp::emd(x, s);
    QVERIFY(!full.hit_imf_cap);
    QVERIFY(int(full.imf_count()) <= gp::default_max_imfs(x.size()));
}

void TstEmdProperties::sinkWithoutKeeping() {
    const auto x = noise_with_trend(7000);
    const gp::EmdSettings s;
    const auto kept = gp::emd(x, s);
    int calls = 0;
    bool same = true;
    const auto d = gp::emd(
        x, s, nullptr,
        [&](int level, std::span<const double> imf) {
            ++calls;
            same = same && level == calls &&
                   std::equal(imf.begin(), imf.end(), kept.imfs[std::size_t(level - 1)].begin());
        },
        false);
    QVERIFY(d.imfs.empty());
    QCOMPARE(d.info.size(), kept.info.size());
    QCOMPARE(std::size_t(calls), kept.imf_count());
    QVERIFY(same);
    QVERIFY(d.residue == kept.residue);
}

void TstEmdProperties::quantizedInput() {
    // Integer counts: many plateaus and exact zeros (general extrema path).
    auto x = gp::test::white_noise(5000, 6);
    for (double& v : x) v = std::round(2.0 * v);
    const auto d = gp::emd(x, gp::EmdSettings{});
    QVERIFY(d.imf_count() >= 5);
    QVERIFY(reconstruction_error(d, x) < 1e-12);
}

void TstEmdProperties::cancellation() {
    const auto x = gp::test::white_noise(20000, 1);
    gp::CancelToken token;
    token.cancel();
    gp::Progress p;
    p.cancel = &token;
    QVERIFY_THROWS_EXCEPTION(gp::Cancelled, gp::emd(x, gp::EmdSettings{}, &p));
    // Cancelled from the progress callback after the first IMF.
    gp::CancelToken t2;
    gp::Progress p2;
    p2.cancel = &t2;
    std::vector<double> fractions;
    p2.report = [&](std::string_view stage, double f) {
        QCOMPARE(stage, std::string_view("EMD"));
        fractions.push_back(f);
        if (f > 0) t2.cancel();
    };
    QVERIFY_THROWS_EXCEPTION(gp::Cancelled, gp::emd(x, gp::EmdSettings{}, &p2));
    QCOMPARE(fractions.size(), std::size_t(2));
    // Uncancelled run reports increasing fractions ending at 1.
    gp::Progress p3;
    std::vector<double> f3;
    p3.report = [&](std::string_view, double f) { f3.push_back(f); };
    gp::emd(x, gp::EmdSettings{}, &p3);
    QVERIFY(std::is_sorted(f3.begin(), f3.end()));
    QCOMPARE(f3.back(), 1.0);
}

void TstEmdProperties::defaultMaxImfs() {
    QCOMPARE(gp::default_max_imfs(0), 0);
    QCOMPARE(gp::default_max_imfs(1), 0);
    QCOMPARE(gp::default_max_imfs(2), 1);
    QCOMPARE(gp::default_max_imfs(1023), 9);
    QCOMPARE(gp::default_max_imfs(1024), 10);
    QCOMPARE(gp::default_max_imfs(1000000), 19);
}

void TstEmdProperties::describeNamesParameters() {
    gp::EmdSettings s;
    const auto d = s.describe();
    QVERIFY2(d.find("10 sifts, then local sifts") != std::string::npos, d.c_str());
    QVERIFY(d.find("IMF condition") != std::string::npos);
    QVERIFY(d.find("100") != std::string::npos);
    s.rule = gp::StopRule::Sd;
    QVERIFY(s.describe().find("SD<0.2 only (the paper's criterion") != std::string::npos);
    s.rule = gp::StopRule::SdWithImfCondition;
    QVERIFY(s.describe().find("SD<0.2 + IMF condition") != std::string::npos);
    s.rule = gp::StopRule::Rilling;
    QVERIFY(s.describe().find("theta1=0.05") != std::string::npos);
    s.rule = gp::StopRule::FixedSifts;
    s.fixed_sifts = 12;
    QVERIFY(s.describe().find("fixed 12") != std::string::npos);
}

void TstEmdProperties::rejectsBadInput() {
    std::vector<double> x(100, 1.0);
    x[10] = std::nan("");
    QVERIFY_THROWS_EXCEPTION(gp::InputError, gp::emd(x, gp::EmdSettings{}));
    gp::EmdSettings s;
    s.rule = gp::StopRule::SdWithImfCondition;
    s.sd_threshold = 0;
    QVERIFY_THROWS_EXCEPTION(gp::SettingsError, gp::emd(std::vector<double>(10, 0.0), s));
    gp::EmdSettings f;
    f.fixed_sifts = 0;   // the default rule's fixed count
    QVERIFY_THROWS_EXCEPTION(gp::SettingsError, gp::emd(std::vector<double>(10, 0.0), f));
    // Short or flat signals: no IMF, residue is the input.
    const std::vector<double> flat(50, 3.0);
    const auto d = gp::emd(flat, gp::EmdSettings{});
    QCOMPARE(d.imf_count(), std::size_t(0));
    QVERIFY(d.residue == flat);
    QCOMPARE(gp::emd(std::vector<double>{}, gp::EmdSettings{}).imf_count(), std::size_t(0));
}

QTEST_APPLESS_MAIN(TstEmdProperties)
#include "tst_emd_properties.moc"
