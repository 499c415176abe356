// run_emdav overlaps the Allan variance of IMF k with the sifting of IMF k+1 (a task per
// level). Each level's curve must still be exactly the deviation of that IMF, in level order,
// whether the IMFs are kept or not, and a cancelled run must throw cleanly.
#include <QtTest>

#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "synthetic.hpp"
#include "team_guard.hpp"

using namespace gp;
using test::TeamThreshold;

class TstEmdavPipeline : public QObject {
    Q_OBJECT
private slots:
    void levelsMatchTheirImfsBitForBit() {
        test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = 1e-4;
        g.K = 1e-6;
        const auto x = test::synthesize_rate(g, 30000, 9);
        EmdavSettings s;
        s.keep_imfs = true;
        const EmdavResult kept = run_emdav(x, 100, RateUnit::RadPerSec, s);
        QVERIFY(kept.decomposition.imfs.size() >= 8);
        QCOMPARE(kept.levels.size(), kept.decomposition.imfs.size() + 1);
        DeviationOptions o;
        o.estimator = s.estimator;
        o.kind = DataKind::Rate;
        o.tau0 = 1.0 / 100;
        for (std::size_t k = 0; k < kept.decomposition.imfs.size(); ++k) {
            const auto& lv = kept.levels[k + 1];
            QCOMPARE(lv.level, int(k) + 1);
            const auto ref = compute_deviation(kept.decomposition.imfs[k], kept.ms, o);
            QCOMPARE(lv.curve.size(), ref.size());
            for (std::size_t i = 0; i < ref.size(); ++i) {
                QCOMPARE(lv.curve[i].m, ref[i].m);
                QVERIFY2(lv.curve[i].dev == ref[i].dev,
                         qPrintable(QString("level %1 tau %2").arg(k + 1).arg(i)));
            }
        }
        s.keep_imfs = false;
        const EmdavResult streamed = run_emdav(x, 100, RateUnit::RadPerSec, s);
        QCOMPARE(streamed.levels.size(), kept.levels.size());
        for (std::size_t k = 0; k < kept.levels.size(); ++k) {
            QCOMPARE(streamed.levels[k].level, kept.levels[k].level);
            QCOMPARE(streamed.levels[k].curve.size(), kept.levels[k].curve.size());
            for (std::size_t i = 0; i < kept.levels[k].curve.size(); ++i)
                QVERIFY(streamed.levels[k].curve[i].dev == kept.levels[k].curve[i].dev);
            QVERIFY(streamed.levels[k].mean_freq_hz == kept.levels[k].mean_freq_hz);
        }
        QCOMPARE(streamed.recommended_level, kept.recommended_level);
    }

    // Cancel after the third IMF: the in-flight level task is waited for, Cancelled escapes.
    void cancelMidwayThrows() {
        const auto x = test::white_noise(50000, 4);
        CancelToken token;
        Progress p;
        p.cancel = &token;
        int reports = 0;
        p.report = [&](std::string_view stage, double) {
            if (stage == "EMD" && ++reports == 4) token.cancel();
        };
        EmdavSettings s;
        s.keep_imfs = false;
        QVERIFY_THROWS_EXCEPTION(Cancelled, run_emdav(x, 100, RateUnit::RadPerSec, s, &p));
    }

    // Two-thread sifts inside the pipeline (the helper competes with the level tasks for the
    // arena's worker): every level's curve and the decomposition bits as with one-thread sifts,
    // for the default rule and fixed 10 sifts.
    void twoThreadSiftsGiveTheSameLevels() {
        const auto x = test::white_noise(40000, 12);
        for (int rule = 0; rule < 2; ++rule) {
            EmdavSettings s;
            s.keep_imfs = true;
            if (rule == 1) s.emd.rule = StopRule::FixedSifts;
            TeamThreshold serial(~std::size_t(0));
            const EmdavResult a = run_emdav(x, 100, RateUnit::RadPerSec, s);
            detail::force_team_min_samples(0);
            const EmdavResult b = run_emdav(x, 100, RateUnit::RadPerSec, s);
            QCOMPARE(b.levels.size(), a.levels.size());
            for (std::size_t k = 0; k < a.levels.size(); ++k) {
                QCOMPARE(b.levels[k].curve.size(), a.levels[k].curve.size());
                for (std::size_t i = 0; i < a.levels[k].curve.size(); ++i)
                    QVERIFY(b.levels[k].curve[i].dev == a.levels[k].curve[i].dev);
            }
            const auto& da = a.decomposition;
            const auto& db = b.decomposition;
            QCOMPARE(db.imfs.size(), da.imfs.size());
            for (std::size_t k = 0; k < da.imfs.size(); ++k) QVERIFY(db.imfs[k] == da.imfs[k]);
            QVERIFY(db.residue == da.residue);
        }
    }

    // A cancel while the sifts run on two threads: the helper is stopped, Cancelled escapes.
    void cancelMidwayWithTwoThreadSifts() {
        TeamThreshold all(0);
        cancelMidwayThrows();
    }
};

QTEST_APPLESS_MAIN(TstEmdavPipeline)
#include "tst_emdav_pipeline.moc"
