#pragma once
// Per-level IEEE-952 coefficients (the paper's Figure 5): ARW N, bias instability B, rate
// random walk K and rate ramp R against the decomposition level, the level-0 (plain AV)
// value marked by a red diamond and a dashed reference line. A level that only bounds a term
// (Coefficient::upper_95, no value) shows the bound as a hollow triangle pointing down (red at
// level 0); each point's tooltip says "value ± sigma" or "< bound" and where it came from.
#include <QWidget>
#include <array>

#include "charts/chart_style.hpp"
#include "session/dataset.hpp"
#include "session/display_units.hpp"

QT_BEGIN_NAMESPACE
class QScatterSeries;
QT_END_NAMESPACE

namespace gp::ui {

// Tick step (1, 2, 5, 10, ...) of a level axis from 0 to levels-1 so that every label fits
// between its ticks at the plot width in pixels (Qt Charts elides labels that do not).
double levelTickStep(int levels, double plotWidth, const QFont& font);

class CoefficientCharts : public QWidget {
    Q_OBJECT
public:
    explicit CoefficientCharts(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds, DisplayUnits u);
    void setHighlightedLevel(int level);
    int highlightedLevel() const { return highlighted_; }
    QImage renderImage(QSize size);
    ChartView* view(int i) const { return views_[i]; }
    // For tests: the IMF levels' bounds of chart i (x = level, y = bound in display units), and
    // the tooltip of the point of chart i at a level.
    QScatterSeries* boundSeries(int i) const { return bounds_[i]; }
    QString pointToolTip(int term, int level) const;
    static constexpr std::array<Term, 4> kTerms{Term::N, Term::B, Term::K, Term::R};

signals:
    void levelSelected(int level);

private:
    void rebuild();
    void applyHighlight();
    std::array<ChartView*, 4> views_{};
    std::array<QScatterSeries*, 4> marks_{};
    std::array<QScatterSeries*, 4> bounds_{};
    DatasetPtr ds_;
    DisplayUnits units_ = DisplayUnits::Ieee;
    int highlighted_ = -1;
};

}   // namespace gp::ui
