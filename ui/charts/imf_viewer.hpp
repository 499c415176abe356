#pragma once
// Time series of one level (the paper's Figure 3): level 0 = the original signal, levels
// 1..K the IMFs, and the residue; the title gives the level's mean frequency.
#include <QWidget>

#include "charts/chart_style.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
QT_END_NAMESPACE

namespace gp::ui {

class ImfViewer : public QWidget {
    Q_OBJECT
public:
    explicit ImfViewer(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds, DisplayUnits u);
    void setHighlightedLevel(int level);   // shows that level
    int shownLevel() const;                // -1 = residue / none
    QImage renderImage(QSize size) { return view_->renderImage(size); }
    ChartView* view() const { return view_; }

    // Display decimation: min/max per bucket, at most 2*buckets points.
    static std::vector<QPointF> envelope(const std::vector<double>& y, double dt, int buckets);

signals:
    void levelSelected(int level);

private:
    void showLevel(int index);
    QComboBox* combo_;
    ChartView* view_;
    DatasetPtr ds_;
    DisplayUnits units_ = DisplayUnits::Ieee;
};

} // namespace gp::ui
