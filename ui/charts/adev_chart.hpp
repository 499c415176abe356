#pragma once
// Allan deviation log-log chart (the paper's Figure 4): one curve per level, level 0 with
// its confidence bars, and the IEEE-952 term lines of the level shown (the selected one, else
// level 0): each reported term's model deviation over the taus it came from (solid, one colour
// per term, "N = 2.47 °/√h (fit)"), each bounded term's bound near the tau that sets it
// (dashed, "B < 0.05 °/h"). In compare mode, the curves of several datasets overlaid, one hue
// per dataset.
#include <QHash>
#include <QStringList>
#include <vector>

#include "charts/chart_style.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QAbstractAxis;
class QLineSeries;
QT_END_NAMESPACE

namespace gp::ui {

class AdevChart : public ChartView {
    Q_OBJECT
public:
    explicit AdevChart(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds, DisplayUnits u);
    void setComparison(const std::vector<DatasetPtr>& ds, DisplayUnits u);
    void setHighlightedLevel(int level);
    int highlightedLevel() const { return highlighted_; }
    void clearData();

    // For tests and exports: the pen width of a level's curve (first dataset), 0 if absent.
    double levelPenWidth(int level) const;
    int curveCount() const { return int(curves_.size()); }
    // The term lines drawn (single mode): their full legend names (a narrow chart's legend shows
    // them compact: "N=2.47 °/√h"), and the level they belong to (-1 when none are drawn).
    QStringList termLineNames() const { return termNames_; }
    // The term line series (for tests: their points are the term's model deviation).
    const std::vector<QLineSeries*>& termLines() const { return termLines_; }
    int termLinesLevel() const { return termLevel_; }
    // The names the legend shows (single mode: level 0, the fastest and the slowest IMF, then
    // the term lines), in order.
    QStringList legendNames() const;
    // A level's curve name: "L0 (original)", "L1 (fastest IMF)", "L12 (slowest IMF)", "L5 (IMF)".
    static QString levelName(int level, int levels);

signals:
    void levelSelected(int level);

private:
    void rebuild();
    void applyHighlight();
    void rebuildTermLines();   // the term lines of the level shown
    void forgetTermLines();
    void setCompactNames(bool compact);
    void fitTermNames(const QSizeF& chartSize);   // compact names when the full ones would elide
    std::vector<DatasetPtr> datasets_;
    DisplayUnits units_ = DisplayUnits::Ieee;
    bool compare_ = false;
    int highlighted_ = -1;
    struct Curve { int dataset; int level; QLineSeries* series; };
    std::vector<Curve> curves_;
    QAbstractAxis *axisX_ = nullptr, *axisY_ = nullptr;
    double axisLo_ = 0, axisHi_ = 0;                      // y range of the axis (display unit)
    std::vector<QAbstractSeries*> termSeries_;            // lines and read-off markers
    std::vector<QLineSeries*> termLines_;
    QStringList termNames_;                               // plain text (the series' names are HTML)
    QStringList termCompact_;                             // the same for a narrow chart
    bool compactNames_ = false;
    int termLevel_ = -1;
};

} // namespace gp::ui
