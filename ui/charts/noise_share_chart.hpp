#pragma once
// Each noise term's share of the fitted AV model per level (the paper's Table 1): a 100 %
// stacked bar per level; ARW dominates the first IMFs, RRW the last ones.
#include "charts/chart_style.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

class NoiseShareChart : public ChartView {
    Q_OBJECT
public:
    explicit NoiseShareChart(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds);
    void setHighlightedLevel(int level);
    int highlightedLevel() const { return highlighted_; }
    // share[level][term] as plotted (0..1), for tests and the CSV export.
    const std::vector<std::vector<double>>& shares() const { return shares_; }

signals:
    void levelSelected(int level);

private:
    DatasetPtr ds_;
    int highlighted_ = -1;
    std::vector<std::vector<double>> shares_;
};

}   // namespace gp::ui
