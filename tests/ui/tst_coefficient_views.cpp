// What the coefficient table and the ADEV chart say about each number, on the FOG demo
// (N reported, B, K and R only bounded by its 600 s): "value ± sigma" or "< bound" cells with
// their source and tau range in the tooltip, the notes under the table (curve minimum, LSB,
// tones), one chart line per reported term over its taus drawn from the level shown, and the
// coefficient tau limits of the settings panel reaching the engine and set by dragging the ADEV
// chart's handles; the per-level coefficient
// charts drawing a bounded term's bound (so B, K and R are not empty) with a "< bound" tooltip;
// the ADEV legend naming its level curves in words.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include <QtCharts/QScatterSeries>
#include "main/main_window.hpp"
#include "session/display_units.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;
using namespace gp::ui::test;

namespace {

// Columns: level, f mean, Q N B K R in IEEE units, then in SI.
int column(Term t, DisplayUnits u) { return 2 + int(t) + (u == DisplayUnits::Si ? kTermCount : 0); }

int reportedTerms(const NoiseCoefficients& c) {
    int n = 0;
    for (int t = 0; t < kTermCount; ++t) n += coefficient(c, Term(t)).value ? 1 : 0;
    return n;
}

}   // namespace

class TestCoefficientViews : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void tableSaysValueOrBound();
    void notesShowCurveMinimum();
    void notesShowLsbAndTone();
    void chartDrawsTermLinesOfTheLevelShown();
    void tauLimitsReachTheEngine();
    void tauHandlesSetTheLimits();
    void coefficientChartsDrawBounds();
    void adevLegendNamesTheLevels();
};

void TestCoefficientViews::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY2(QFile::exists(kFog), qPrintable(kFog));
}

void TestCoefficientViews::tableSaysValueOrBound() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    const auto& c = d->result->levels[0].coefficients;
    // The demo: N reported, B, K, R bounded.
    QVERIFY(c.N.value && c.N.sigma);
    for (Term t : {Term::B, Term::K, Term::R}) {
        QVERIFY(!coefficient(c, t).value);
        QVERIFY(coefficient(c, t).upper_95);
    }
    auto* table = w.coefficientTable();
    for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si}) {
        for (int t = 0; t < kTermCount; ++t) {
            const auto& k = coefficient(c, Term(t));
            auto* it = table->item(0, column(Term(t), u));
            QVERIFY(it);
            const QString text = it->text(), tip = it->toolTip();
            QVERIFY2(!text.isEmpty() && text != QStringLiteral("—") &&
                         !text.contains(QStringLiteral("n/a")),
                     qPrintable(text));
            if (k.value) {
                // "value ± sigma" in the column's units.
                QVERIFY2(text.contains(QStringLiteral(" ± ")), qPrintable(text));
                const double shown = text.section(QStringLiteral(" ± "), 0, 0).toDouble();
                QVERIFY(std::abs(shown / toDisplay(Term(t), *k.value, u) - 1) < 1e-3);
                QVERIFY2(tip.contains(QStringLiteral("source: ")), qPrintable(tip));
            } else {
                // "< bound": the 95 % upper bound in the same units.
                QVERIFY2(text.startsWith(QStringLiteral("< ")), qPrintable(text));
                const double shown = text.mid(2).toDouble();
                QVERIFY(std::abs(shown / toDisplay(Term(t), *k.upper_95, u) - 1) < 0.05);
                QVERIFY2(tip.contains(QStringLiteral("95 % upper bound")), qPrintable(tip));
                QVERIFY2(tip.contains(QString::fromStdString(k.note)), qPrintable(tip));
            }
            // The tau range the number came from.
            QVERIFY2(tip.contains(tauRangeText(k.tau_lo, k.tau_hi)) &&
                         tip.contains(QStringLiteral("τ = ")),
                     qPrintable(tip));
        }
    }
    const QString nTip = table->item(0, column(Term::N, DisplayUnits::Ieee))->toolTip();
    QVERIFY2(nTip.contains(QStringLiteral("from τ = ")) && nTip.contains(QStringLiteral(" … ")),
             qPrintable(nTip));
    QVERIFY2(nTip.contains(QStringLiteral("source: fit")), qPrintable(nTip));
    // The IMF levels: every cell a value or a bound too.
    for (int l = 1; l < table->rowCount(); ++l)
        for (int col = 2; col < table->columnCount(); ++col) {
            const QString text = table->item(l, col)->text();
            bool number = false;
            text.toDouble(&number);
            QVERIFY2(
                text.contains(QStringLiteral(" ± ")) || text.startsWith(QStringLiteral("< ")) ||
                    number,
                qPrintable(QStringLiteral("level %1 column %2: '%3'").arg(l).arg(col).arg(text)));
        }
}

void TestCoefficientViews::notesShowCurveMinimum() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    const auto& c = w.currentDataset()->result->levels[0].coefficients;
    QVERIFY(c.adev_min);
    auto* notes = w.coefficientNotes();
    QVERIFY(notes && notes->isVisible());
    const QString text = notes->text();
    // In display units (IEEE: °/h) at its tau.
    QVERIFY2(
        text.contains(QStringLiteral("min ADEV %1 °/h")
                          .arg(formatValue(c.adev_min->dev * rateFactor(DisplayUnits::Ieee), 3))),
        qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("at τ = %1 s").arg(formatValue(c.adev_min->tau_s, 3))),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("coefficients from ") + tauRangeText(c.tau_lo, c.tau_hi)),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Recording: ")), qPrintable(text));
    // A selected IMF level adds its own warnings (its coefficients come from above its band).
    w.selectLevel(3);
    const auto& c3 = w.currentDataset()->result->levels[3].coefficients;
    QVERIFY(!c3.warnings.empty());
    QVERIFY2(notes->text().contains(QStringLiteral("Level 3: ")), qPrintable(notes->text()));
}

void TestCoefficientViews::notesShowLsbAndTone() {
    // 100 Hz x 300 s of white rate noise (0.05 deg/s) with a 7 Hz tone of 0.2 deg/s, quantised
    // in steps of 0.01 deg/s.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("quantised_tone.csv"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
        QTextStream out(&f);
        out << "time [s],gyro_x [deg/s]\n";
        std::mt19937_64 rng(7);
        std::normal_distribution<double> noise(0.0, 0.05);
        constexpr double kLsb = 0.01;
        for (int i = 0; i < 30000; ++i) {
            const double t = i / 100.0;
            const double x = 0.3 + noise(rng) + 0.2 * std::sin(2 * std::numbers::pi * 7.0 * t);
            out << QString::number(t, 'f', 2) << ','
                << QString::number(std::round(x / kLsb) * kLsb, 'f', 2) << '\n';
        }
    }
    MainWindow w(testOptions());
    w.setSuppressDialogs(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFiles({path}, false);
    QVERIFY(waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d && d->result);
    const auto& f = d->result->levels[0].features;
    QVERIFY(f.lsb);
    QVERIFY(!f.tones.empty());
    const QString text = w.coefficientNotes()->text();
    QVERIFY2(
        text.contains(QStringLiteral("LSB %1 deg/s (implies Q = ").arg(formatValue(*f.lsb, 4))),
        qPrintable(text));
    QVERIFY2(text.contains(
                 QStringLiteral("tone %1 Hz, amplitude ").arg(formatValue(f.tones[0].freq_hz, 4))),
             qPrintable(text));
    QVERIFY(std::abs(f.tones[0].freq_hz - 7.0) < 0.2);
    // The feature warnings are the notes' tooltip.
    QVERIFY(!f.warnings.empty());
    QVERIFY(w.coefficientNotes()->toolTip().contains(QString::fromStdString(f.warnings[0])));
}

void TestCoefficientViews::chartDrawsTermLinesOfTheLevelShown() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    const auto& r = *w.currentDataset()->result;
    auto* chart = w.adevChart();
    QCOMPARE(chart->curveCount(), int(r.levels.size()));   // the level curves are still all there
    QCOMPARE(chart->termLinesLevel(), 0);
    auto check = [&](int level) {
        const auto& c = r.levels[level].coefficients;
        QCOMPARE(chart->termLinesLevel(), level);
        const QStringList names = chart->termLineNames();
        QCOMPARE(int(names.size()), int(chart->termLines().size()));
        const QString prefix = level > 0 ? QStringLiteral("L%1 ").arg(level) : QString();
        int reported = 0;
        for (int i = 0; i < names.size(); ++i) {
            const QString& name = names[i];
            QVERIFY2(name.startsWith(prefix), qPrintable(name));
            const Term t = Term(QStringLiteral("QNBKR").indexOf(name.mid(prefix.size(), 1)));
            QVERIFY(int(t) >= 0);
            const auto& k = coefficient(c, t);
            auto* s = chart->termLines()[std::size_t(i)];
            QVERIFY(s->count() >= 2);
            // Only over the taus the estimate used.
            for (const QPointF& p : s->points())
                QVERIFY(p.x() >= c.tau_lo * (1 - 1e-9) && p.x() <= c.tau_hi * (1 + 1e-9));
            if (name.contains(QStringLiteral(" < "))) {
                QVERIFY2(!k.value && k.upper_95, qPrintable(name));
                QCOMPARE(s->pen().style(), Qt::DashLine);
                continue;
            }
            ++reported;
            QVERIFY2(k.value, qPrintable(name));
            QVERIFY2(name.contains(termUnit(t, DisplayUnits::Ieee)), qPrintable(name));
            QVERIFY2(name.contains(QStringLiteral("(%1)").arg(sourceLabel(k.source))),
                     qPrintable(name));
            QCOMPARE(s->pen().style(), Qt::SolidLine);
            // The term's own model deviation, over the taus it came from (a short stretch
            // around a single tau).
            const double lo = k.tau_lo, hi = k.tau_hi;
            const bool single = hi / lo < 1.5;
            for (const QPointF& p : s->points()) {
                QVERIFY(p.x() >= (single ? std::sqrt(lo * hi) / 2.01 : lo * (1 - 1e-9)));
                QVERIFY(p.x() <= (single ? std::sqrt(lo * hi) * 2.01 : hi * (1 + 1e-9)));
                const double model =
                    termDeviation(t, *k.value, p.x()) * rateFactor(DisplayUnits::Ieee);
                QVERIFY(std::abs(p.y() / model - 1) < 1e-9);
            }
        }
        QCOMPARE(reported, reportedTerms(c));
    };
    check(0);
    QVERIFY(chart->termLineNames().filter(QStringLiteral("N = ")).size() == 1);
    QVERIFY(chart->termLineNames().filter(QStringLiteral("(fit)")).size() >= 1);
    QCOMPARE(chart->termLineNames().filter(QStringLiteral(" < ")).size(), 3);   // B, K, R bounds
    // The level shown: its own coefficients (an IMF's, fitted above its band).
    int withTerms = -1;
    for (int l = 1; l < int(r.levels.size()) && withTerms < 0; ++l)
        if (reportedTerms(r.levels[l].coefficients) > 0) withTerms = l;
    QVERIFY(withTerms > 0);
    w.selectLevel(withTerms);
    check(withTerms);
    w.selectLevel(-1);
    check(0);
    // Display units: the lines and names follow them.
    auto* units = w.settingsPanel()->findChild<QComboBox*>(QStringLiteral("unitsCombo"));
    QVERIFY(units);
    units->setCurrentIndex(units->findData(int(DisplayUnits::Si)));
    QCOMPARE(chart->termLinesLevel(), 0);
    QVERIFY2(chart->termLineNames()
                 .filter(QStringLiteral("N = "))
                 .value(0)
                 .contains(QStringLiteral("rad/√s")),
             qPrintable(chart->termLineNames().join(QLatin1Char('|'))));
}

void TestCoefficientViews::tauLimitsReachTheEngine() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    auto* lo = w.settingsPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("tauMinSpin"));
    auto* hi = w.settingsPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("tauMaxSpin"));
    QVERIFY(lo && hi);
    QCOMPARE(lo->value(), 0.0);
    QCOMPARE(lo->text(), QStringLiteral("automatic"));
    const double before = w.currentDataset()->result->levels[0].coefficients.tau_hi;
    QVERIFY(before > 20);
    lo->setValue(0.05);
    hi->setValue(20);
    QCOMPARE(w.analysisSettings().emdav.tau_min_s, 0.05);
    QCOMPARE(w.analysisSettings().emdav.tau_max_s, 20.0);
    w.runCurrent();
    QVERIFY(waitIdle(w));
    const auto& c = w.currentDataset()->result->levels[0].coefficients;
    QVERIFY2(c.tau_lo >= 0.05 * (1 - 1e-9) && c.tau_hi <= 20 * (1 + 1e-9),
             qPrintable(QStringLiteral("%1 … %2").arg(c.tau_lo).arg(c.tau_hi)));
    QCOMPARE(w.currentDataset()->analysed_with.emdav.tau_max_s, 20.0);
    // The notes say which taus were used.
    QVERIFY(w.coefficientNotes()->text().contains(QStringLiteral("coefficients from ") +
                                                  tauRangeText(c.tau_lo, c.tau_hi)));
}

// The ADEV chart's tau-limit handles: at the estimate's taus while automatic; dragging the τ min
// handle with the mouse sets "Coeff. τ min" to the tau under the mouse, double-clicking it sets
// it back to automatic; the same for τ max.
void TestCoefficientViews::tauHandlesSetTheLimits() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    auto* lo = w.settingsPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("tauMinSpin"));
    auto* hi = w.settingsPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("tauMaxSpin"));
    QVERIFY(lo && hi);
    AdevChart* chart = w.adevChart();
    QTRY_VERIFY(chart->isVisible() && chart->plotAreaInViewport().width() > 100);
    const auto& c = w.currentDataset()->result->levels[0].coefficients;
    QVERIFY(c.tau_hi > c.tau_lo && c.tau_lo > 0);
    // Automatic: at the taus the estimate used.
    QVERIFY(std::abs(chart->handleX(0) - chart->tauToViewportX(c.tau_lo)) < 1);
    QVERIFY(std::abs(chart->handleX(1) - chart->tauToViewportX(c.tau_hi)) < 1);
    QWidget* vp = chart->viewport();
    const int y = int(chart->plotAreaInViewport().center().y());
    auto drag = [&](int which, double target) {
        const QPoint from(qRound(chart->handleX(which)), y);
        const QPoint to(qRound(chart->tauToViewportX(target)), y);
        QTest::mousePress(vp, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 5; ++i) QTest::mouseMove(vp, from + (to - from) * i / 5);
        QTest::mouseRelease(vp, Qt::LeftButton, {}, to);
    };
    for (int which : {0, 1}) {
        QDoubleSpinBox* box = which == 0 ? lo : hi;
        QCOMPARE(box->value(), 0.0);
        const double target = which == 0 ? c.tau_lo * 4 : c.tau_hi / 4;
        drag(which, target);
        QVERIFY2(std::abs(box->value() / target - 1) < 0.1,
                 qPrintable(QStringLiteral("%1 s for %2 s").arg(box->value()).arg(target)));
        QCOMPARE(which == 0 ? w.analysisSettings().emdav.tau_min_s
                            : w.analysisSettings().emdav.tau_max_s,
                 box->value());
        // The handle stays where it was dropped.
        QVERIFY(std::abs(chart->handleX(which) - chart->tauToViewportX(target)) < 3);
        QTest::mouseDClick(vp, Qt::LeftButton, {}, QPoint(qRound(chart->handleX(which)), y));
        QCOMPARE(box->value(), 0.0);
        QCOMPARE(box->text(), QStringLiteral("automatic"));
        QVERIFY(std::abs(chart->handleX(which) -
                         chart->tauToViewportX(which == 0 ? c.tau_lo : c.tau_hi)) < 1);
    }
    // A click without a drag changes nothing.
    QTest::mouseClick(vp, Qt::LeftButton, {}, QPoint(qRound(chart->handleX(0)), y));
    QCOMPARE(lo->value(), 0.0);
}

// The demo's IMF levels mostly only bound B, K and R (and N at the slow levels): each such level
// is a point at its bound, in display units, whose tooltip says "< bound"; a level with a value
// is not among them.
void TestCoefficientViews::coefficientChartsDrawBounds() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    const auto& r = *w.currentDataset()->result;
    auto* charts = w.coefficientCharts();
    QVERIFY(charts);
    for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si}) {
        charts->setDataset(w.currentDataset(), u);
        for (int i = 0; i < 4; ++i) {
            const Term t = CoefficientCharts::kTerms[i];
            auto* bounds = charts->boundSeries(i);
            QVERIFY(bounds);
            std::vector<QPointF> want;
            for (int l = 1; l < int(r.levels.size()); ++l) {
                const auto& k = coefficient(r.levels[l].coefficients, t);
                if (!k.value && k.upper_95) want.emplace_back(l, toDisplay(t, *k.upper_95, u));
            }
            if (t != Term::N)
                QVERIFY2(want.size() >= 5, qPrintable(termSymbol(t)));   // the panels are not empty
            const auto got = bounds->points();
            QCOMPARE(std::size_t(got.size()), want.size());
            for (std::size_t j = 0; j < want.size(); ++j) {
                QCOMPARE(got[qsizetype(j)].x(), want[j].x());
                QVERIFY(std::abs(got[qsizetype(j)].y() / want[j].y() - 1) < 1e-12);
                const int l = int(want[j].x());
                const QString tip = charts->pointToolTip(i, l);
                const auto& k = coefficient(r.levels[l].coefficients, t);
                QVERIFY2(tip.contains(QStringLiteral("Level %1").arg(l)), qPrintable(tip));
                QVERIFY2(tip.contains(QStringLiteral("< %1 %2").arg(
                             formatBound(toDisplay(t, *k.upper_95, u)), termUnit(t, u))),
                         qPrintable(tip));
                QVERIFY2(tip.contains(QStringLiteral("95 % upper bound")), qPrintable(tip));
            }
            // Level 0 bounds B, K and R too: its tooltip says so.
            if (t != Term::N) {
                const QString tip0 = charts->pointToolTip(i, 0);
                QVERIFY2(tip0.contains(QStringLiteral("original signal")) &&
                             tip0.contains(QStringLiteral(" < ")),
                         qPrintable(tip0));
            }
        }
    }
    // The pictures are not blank where the bounds are: the B panel has blue marker pixels.
    charts->setDataset(w.currentDataset(), DisplayUnits::Ieee);
    const QImage b = charts->view(1)->renderImage(QSize(500, 350));
    int blue = 0;
    for (int y = 0; y < b.height(); ++y)
        for (int x = 0; x < b.width(); ++x) {
            const QColor c = b.pixelColor(x, y);
            blue += c.blue() > 140 && c.red() < 90 && c.blue() - c.red() > 80;
        }
    QVERIFY2(blue > 100, qPrintable(QStringLiteral("%1 blue pixels in the B chart").arg(blue)));
}

// The level curves' legend: the original, the fastest and the slowest IMF in words (not
// "L12 (ramp from L1)").
void TestCoefficientViews::adevLegendNamesTheLevels() {
    MainWindow w(testOptions());
    QVERIFY(showWithFog(w, QSize(1400, 900)));
    const int n = int(w.currentDataset()->result->levels.size());
    QVERIFY(n > 3);
    const QStringList names = w.adevChart()->legendNames();
    QVERIFY2(names.size() >= 3, qPrintable(names.join(" | ")));
    QCOMPARE(names.mid(0, 3),
             QStringList({QStringLiteral("L0 (original)"), QStringLiteral("L1 (fastest IMF)"),
                          QStringLiteral("L%1 (slowest IMF)").arg(n - 1)}));
    for (const auto& s : names) QVERIFY2(!s.contains(QStringLiteral("ramp")), qPrintable(s));
    QCOMPARE(AdevChart::levelName(1, 2), QStringLiteral("L1 (IMF)"));
}

QTEST_MAIN(TestCoefficientViews)
#include "tst_coefficient_views.moc"
