#pragma once
// IEEE-952 coefficients per level in IEEE units (arcsec, °/√h, °/h, °/h/√h, °/h²) and in SI.
#include <QTableWidget>

#include "session/dataset.hpp"

namespace gp::ui {

class CoefficientTable : public QTableWidget {
    Q_OBJECT
public:
    explicit CoefficientTable(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds);
    void setHighlightedLevel(int level);
    int highlightedLevel() const;
    // Same content as CSV text (header + one row per level), for export.
    QString toCsv() const;

signals:
    void levelSelected(int level);

private:
    bool updating_ = false;
};

// Two datasets' coefficients side by side (level 0 and a chosen level) with their ratio A/B.
class ComparisonTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ComparisonTable(QWidget* parent = nullptr);
    void setDatasets(const DatasetPtr& a, const DatasetPtr& b, DisplayUnits u, int level);
};

} // namespace gp::ui
