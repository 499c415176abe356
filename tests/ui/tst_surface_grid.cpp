// The surface adapters without a window: surfaceFromResult puts log10 AV on the (level, log10
// tau) grid in display units, leaves NaN where a level has no value, and carries the ridge;
// differenceSurface is log10 of the AV ratio on the first grid, the second interpolated in
// log-log; finiteRange ignores the holes.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "session/surface_grid.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

// Two levels on a 3-tau grid in deg/s: level 0 has dev = 1, 0.5, 0.25; level 1 lacks the last.
EmdavResult result() {
    EmdavResult r;
    r.unit = RateUnit::DegPerSec;
    r.taus = {1, 10, 100};
    r.ms = {1, 10, 100};
    LevelResult l0, l1;
    l0.level = 0;
    l1.level = 1;
    const double dev0[] = {1.0, 0.5, 0.25};
    for (int i = 0; i < 3; ++i) l0.curve.push_back({r.taus[i], r.ms[i], 100, dev0[i]});
    for (int i = 0; i < 2; ++i) l1.curve.push_back({r.taus[i], r.ms[i], 100, 0.1});
    l1.ridge_tau_s = 10.0;
    r.levels = {l0, l1};
    return r;
}

}   // namespace

class TestSurfaceGrid : public QObject {
    Q_OBJECT
private slots:
    void gridInDisplayUnits() {
        const EmdavResult r = result();
        const SurfaceGrid si = surfaceFromResult(r, DisplayUnits::Si);
        QCOMPARE(si.levels, 2);
        QCOMPARE(si.log10_tau.size(), std::size_t(3));
        QCOMPARE(si.log10_tau[2], 2.0);
        // deg/s -> rad/s: AV scales with (pi/180)^2.
        const double k = std::log10(std::pow(std::numbers::pi / 180, 2));
        QVERIFY(std::abs(si.at(0, 0) - (0.0 + k)) < 1e-12);
        QVERIFY(std::abs(si.at(0, 2) - (std::log10(0.0625) + k)) < 1e-12);
        QVERIFY(std::isnan(si.at(1, 2)));   // level 1 has no value at tau = 100 s
        const SurfaceGrid ieee = surfaceFromResult(r, DisplayUnits::Ieee);
        // deg/s -> deg/h: AV scales with 3600^2.
        QVERIFY(std::abs(ieee.at(0, 1) - (std::log10(0.25) + 2 * std::log10(3600.0))) < 1e-12);
        QCOMPARE(ieee.ridge.size(), std::size_t(1));
        QCOMPARE(ieee.ridge[0].first, 1);
        QCOMPARE(ieee.ridge[0].second, 1.0);
        QVERIFY(!ieee.diverging);
    }

    void differenceIsTheLogRatio() {
        const SurfaceGrid a = surfaceFromResult(result(), DisplayUnits::Si);
        EmdavResult rb = result();
        for (auto& p : rb.levels[0].curve) p.dev *= 2;   // 4x the AV everywhere
        SurfaceGrid b = surfaceFromResult(rb, DisplayUnits::Si);
        const SurfaceGrid d = differenceSurface(a, b);
        QVERIFY(d.diverging);
        QCOMPARE(d.levels, 2);
        for (std::size_t t = 0; t < 3; ++t)
            QVERIFY(std::abs(d.at(0, t) - std::log10(0.25)) < 1e-12);
        QVERIFY(std::abs(d.at(1, 0)) < 1e-12);   // same level 1
        QVERIFY(std::isnan(d.at(1, 2)));
        // b on a coarser grid: interpolated linearly in log-log between its taus.
        b.log10_tau = {0, 2};
        b.log10_avar = {0, -2, 0, 0};   // level 0: log10 AV falls 1 per decade
        const SurfaceGrid e = differenceSurface(a, b);
        QVERIFY(std::abs(e.at(0, 1) - (a.at(0, 1) - (-1.0))) < 1e-12);
    }

    void rangeSkipsHoles() {
        const SurfaceGrid g = surfaceFromResult(result(), DisplayUnits::Si);
        const auto [lo, hi] = finiteRange(g);
        QVERIFY(std::isfinite(lo) && std::isfinite(hi));
        QCOMPARE(hi, g.at(0, 0));
        QCOMPARE(lo, g.at(1, 0));   // 0.01 is the smallest AV
        SurfaceGrid empty;
        QVERIFY(std::isnan(finiteRange(empty).first));
    }
};

QTEST_GUILESS_MAIN(TestSurfaceGrid)
#include "tst_surface_grid.moc"
