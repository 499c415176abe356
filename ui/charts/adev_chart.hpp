#pragma once
// Allan deviation log-log chart (the paper's Figure 4): one curve per level, level 0 with
// its confidence bars and the IEEE-952 slope lines with their read-off points. In compare
// mode, the curves of several datasets overlaid, one hue per dataset.
#include <QHash>
#include <vector>

#include "charts/chart_style.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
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

signals:
    void levelSelected(int level);

private:
    void rebuild();
    void applyHighlight();
    std::vector<DatasetPtr> datasets_;
    DisplayUnits units_ = DisplayUnits::Ieee;
    bool compare_ = false;
    int highlighted_ = -1;
    struct Curve { int dataset; int level; QLineSeries* series; };
    std::vector<Curve> curves_;
};

} // namespace gp::ui
