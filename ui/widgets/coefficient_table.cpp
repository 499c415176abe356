#include "widgets/coefficient_table.hpp"

#include <QHeaderView>
#include <cmath>

#include "session/display_units.hpp"

namespace gp::ui {

CoefficientTable::CoefficientTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName(QStringLiteral("coefficientTable"));
    QStringList headers{tr("Level"), tr("f mean [Hz]")};
    for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si})
        for (int t = 0; t < kTermCount; ++t)
            headers << QStringLiteral("%1 [%2]").arg(termSymbol(Term(t)), termUnit(Term(t), u));
    setColumnCount(headers.size());
    setHorizontalHeaderLabels(headers);
    for (int c = 2; c < headers.size(); ++c)
        horizontalHeaderItem(c)->setToolTip(termName(Term((c - 2) % kTermCount)) +
                                            (c < 2 + kTermCount ? tr(" (IEEE units)") : tr(" (SI units)")));
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setAlternatingRowColors(true);
    connect(this, &QTableWidget::itemSelectionChanged, this, [this] {
        if (updating_) return;
        const int l = highlightedLevel();
        if (l >= 0) emit levelSelected(l);
    });
}

void CoefficientTable::setDataset(const DatasetPtr& ds) {
    updating_ = true;
    clearContents();
    setRowCount(0);
    if (ds && ds->result) {
        const auto& r = *ds->result;
        setRowCount(int(r.levels.size()));
        for (int l = 0; l < int(r.levels.size()); ++l) {
            const auto& lv = r.levels[l];
            auto* li = new QTableWidgetItem(l == 0 ? tr("0 (AV)") : QString::number(l));
            li->setData(Qt::UserRole, l);
            if (l == r.recommended_level) li->setToolTip(tr("recommended denoising level"));
            setItem(l, 0, li);
            setItem(l, 1, new QTableWidgetItem(formatValue(lv.mean_freq_hz, 4)));
            int col = 2;
            for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si}) {
                for (int t = 0; t < kTermCount; ++t) {
                    const auto& k = coefficient(lv.coefficients, Term(t));
                    auto v = displayValue(lv.coefficients, Term(t), u);
                    auto* it = new QTableWidgetItem(v ? formatValue(*v, 4) : QStringLiteral("—"));
                    it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                    if (k.sigma && v) it->setToolTip(QStringLiteral("± %1").arg(formatValue(toDisplay(Term(t), *k.sigma, u), 3)));
                    setItem(l, col++, it);
                }
            }
        }
    }
    updating_ = false;
}

void CoefficientTable::setHighlightedLevel(int level) {
    if (level == highlightedLevel()) return;
    updating_ = true;
    if (level >= 0 && level < rowCount()) {
        selectRow(level);
        scrollToItem(item(level, 0));
    } else {
        clearSelection();
    }
    updating_ = false;
}

int CoefficientTable::highlightedLevel() const {
    auto rows = selectionModel() ? selectionModel()->selectedRows() : QModelIndexList{};
    return rows.isEmpty() ? -1 : rows.first().row();
}

QString CoefficientTable::toCsv() const {
    QStringList lines;
    QStringList h;
    for (int c = 0; c < columnCount(); ++c) h << horizontalHeaderItem(c)->text();
    lines << h.join(QLatin1Char(','));
    for (int r = 0; r < rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < columnCount(); ++c) cells << (item(r, c) ? item(r, c)->text() : QString());
        lines << cells.join(QLatin1Char(','));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

ComparisonTable::ComparisonTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName(QStringLiteral("comparisonTable"));
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(true);
    setAlternatingRowColors(true);
}

void ComparisonTable::setDatasets(const DatasetPtr& a, const DatasetPtr& b, DisplayUnits u, int level) {
    clear();
    setColumnCount(5);
    setHorizontalHeaderLabels({tr("Coefficient"), tr("Unit"), a ? a->label() : tr("A"),
                               b ? b->label() : tr("B"), tr("Ratio A/B")});
    setRowCount(0);
    if (!a || !b || !a->result || !b->result) return;
    std::vector<int> levels{0};
    if (level > 0 && level < int(a->result->levels.size()) && level < int(b->result->levels.size()))
        levels.push_back(level);
    for (int l : levels) {
        for (int t = 0; t < kTermCount; ++t) {
            const int row = rowCount();
            insertRow(row);
            auto va = displayValue(a->result->levels[l].coefficients, Term(t), u);
            auto vb = displayValue(b->result->levels[l].coefficients, Term(t), u);
            setItem(row, 0, new QTableWidgetItem(QStringLiteral("%1 %2 (level %3)").arg(termSymbol(Term(t)), termName(Term(t))).arg(l)));
            setItem(row, 1, new QTableWidgetItem(termUnit(Term(t), u)));
            setItem(row, 2, new QTableWidgetItem(va ? formatValue(*va) : QStringLiteral("—")));
            setItem(row, 3, new QTableWidgetItem(vb ? formatValue(*vb) : QStringLiteral("—")));
            QString ratio = va && vb && *vb != 0 ? formatValue(*va / *vb, 3) : QStringLiteral("—");
            setItem(row, 4, new QTableWidgetItem(ratio));
            for (int c = 2; c < 5; ++c) item(row, c)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        }
    }
}

} // namespace gp::ui
