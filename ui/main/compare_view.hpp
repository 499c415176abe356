#pragma once
// Two gyros side by side: both fingerprints with linked cameras and one colour scale, the
// difference surface log10(AV_A / AV_B), overlaid ADEV curves and a coefficient table with
// both columns and their ratio.
#include <QWidget>

#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QCheckBox;
QT_END_NAMESPACE

namespace gp::ui {

class FingerprintPane;
class AdevChart;
class ComparisonTable;
class DatasetModel;

class CompareView : public QWidget {
    Q_OBJECT
public:
    explicit CompareView(DatasetModel* model, QWidget* parent = nullptr);
    void setPair(int idA, int idB);   // dataset ids
    void refresh();                   // after results or units changed
    void setDisplayUnits(DisplayUnits u) {
        units_ = u;
        refresh();
    }
    void setHighlightedLevel(int level);
    std::pair<int, int> pair() const;
    bool ready() const;   // both analysed

    FingerprintPane* paneA() const { return a_; }
    FingerprintPane* paneB() const { return b_; }
    FingerprintPane* paneDiff() const { return diff_; }
    AdevChart* adev() const { return adev_; }
    ComparisonTable* table() const { return table_; }

signals:
    void levelSelected(int level);

protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    void fillCombos();
    // The view links one partner (A <-> B live). The difference surface joins through this
    // relay: while it is dragged it is linked to A live, and after every interaction (release,
    // wheel, preset button) in any pane all three are brought to the pane that moved.
    void syncCameras(FingerprintPane* from);
    FingerprintPane* paneOf(QObject* o) const;
    DatasetModel* model_;
    QComboBox *comboA_, *comboB_;
    QCheckBox* link_;
    FingerprintPane *a_, *b_, *diff_;
    AdevChart* adev_;
    ComparisonTable* table_;
    DisplayUnits units_ = DisplayUnits::Ieee;
    int level_ = -1;
    bool filling_ = false;
};

}   // namespace gp::ui
