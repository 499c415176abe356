#pragma once
// IEEE-952 coefficients per level in IEEE units (arcsec, °/√h, °/h, °/h/√h, °/h²) and in SI:
// "value ± sigma", "< bound" for a term the curve only bounds; each cell's tooltip says where
// the number came from. CoefficientNotes, under the table, gives what the level-0 estimate saw.
#include <QLabel>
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

// The facts behind level 0's numbers: the curve's minimum (the datasheet "in-run bias
// stability"), the taus the coefficients used, the recording's LSB (and the Q it implies),
// tones, warm-up, and the estimate's warnings; plus the selected IMF level's warnings; and what
// the reader said about the file (recordingNotes), already before the analysis.
class CoefficientNotes : public QLabel {
    Q_OBJECT
public:
    explicit CoefficientNotes(QWidget* parent = nullptr);
    void setDataset(const DatasetPtr& ds, DisplayUnits u);
    void setLevel(int level);   // -1 or 0: level 0 only

private:
    void refresh();
    DatasetPtr ds_;    // with a result
    DatasetPtr rec_;   // the dataset shown, analysed or not
    DisplayUnits units_ = DisplayUnits::Ieee;
    int level_ = -1;
};

// Two datasets' coefficients side by side (level 0 and a chosen level) with their ratio A/B.
class ComparisonTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ComparisonTable(QWidget* parent = nullptr);
    void setDatasets(const DatasetPtr& a, const DatasetPtr& b, DisplayUnits u, int level);
};

}   // namespace gp::ui
