#pragma once
// Allan deviation log-log chart (the paper's Figure 4): one curve per level, level 0 with
// its confidence bars, and the IEEE-952 term lines of the level shown (the selected one, else
// level 0): each reported term's model deviation over the taus it came from (solid, one colour
// per term, "N = 2.47 °/√h (fit)"), each bounded term's bound near the tau that sets it
// (dashed, "B < 0.05 °/h"). In compare mode, the curves of several datasets overlaid, one hue
// per dataset. Single mode also has two vertical handles at the coefficient tau limits (the
// settings panel's "Coeff. τ min/max"; when automatic, lighter, at the taus the level-0 estimate
// used): dragging one emits tauLimitDragged on release, double-clicking it resets it to automatic.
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

    // The coefficient tau limits of the settings panel (s, 0 = automatic) the handles show.
    void setTauLimits(double minS, double maxS);
    // For tests: a handle's x in viewport pixels (0 = τ min, 1 = τ max; -1 when not drawn), the
    // viewport x of a tau, and the plot area in viewport pixels.
    double handleX(int which) const;
    double tauToViewportX(double tau) const;
    QRectF plotAreaInViewport() const;

signals:
    void levelSelected(int level);
    // A handle released after a drag (tau in s) or double-clicked (tau 0 = automatic).
    void tauLimitDragged(int which, double tauS);

protected:
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;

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
    struct Curve {
        int dataset;
        int level;
        QLineSeries* series;
    };
    std::vector<Curve> curves_;
    QAbstractAxis *axisX_ = nullptr, *axisY_ = nullptr;
    double axisLo_ = 0, axisHi_ = 0;             // y range of the axis (display unit)
    std::vector<QAbstractSeries*> termSeries_;   // lines and read-off markers
    std::vector<QLineSeries*> termLines_;
    QStringList termNames_;     // plain text (the series' names are HTML)
    QStringList termCompact_;   // the same for a narrow chart
    bool compactNames_ = false;
    int termLevel_ = -1;
    // Tau-limit handles.
    double handleTau(int which, bool* automatic) const;   // 0 when there is none
    double tauToSceneX(double tau) const;
    int handleAt(const QPointF& viewportPos) const;   // -1 when none is near
    double limit_[2] = {0, 0};
    int drag_ = -1;      // the handle being dragged
    double dragX_ = 0;   // its scene x
    bool dragMoved_ = false;
};

}   // namespace gp::ui
