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

    // Display decimation. A signal of at most 2*buckets samples is drawn as it is (`upper` only,
    // `lower` empty). A longer one becomes the band between its minimum (`lower`) and maximum
    // (`upper`) over each of `buckets` equal time slices, plotted at the slice's start. A filled
    // band of ~one bucket per logical pixel looks like the dense line; the 4000-point zigzag it
    // replaces took 1.05 s to paint per 1600x1000 export (its self-overlapping stroke), the
    // band 0.1 s, so rendering the chart no longer blocks the window long enough to miss a Cancel.
    struct Band {
        std::vector<QPointF> upper, lower;
    };
    static Band band(const std::vector<double>& y, double dt, int buckets);

signals:
    void levelSelected(int level);

private:
    void showLevel(int index);
    QComboBox* combo_;
    ChartView* view_;
    DatasetPtr ds_;
    DisplayUnits units_ = DisplayUnits::Ieee;
};

}   // namespace gp::ui
