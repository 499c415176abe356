#include "widgets/coefficient_table.hpp"

#include "session/display_text.hpp"

#include <QHeaderView>
#include <cmath>

#include "gyroprint/noise/sensor_features.hpp"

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
        horizontalHeaderItem(c)->setToolTip(
            termName(Term((c - 2) % kTermCount)) +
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
        const QColor text = palette().color(QPalette::Text), base = palette().color(QPalette::Base);
        const QColor dim((text.red() * 3 + base.red() * 2) / 5,
                         (text.green() * 3 + base.green() * 2) / 5,
                         (text.blue() * 3 + base.blue() * 2) / 5);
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
                    auto* it = new QTableWidgetItem(coefficientText(k, Term(t), u));
                    it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                    it->setToolTip(coefficientExplanation(k, Term(t), u));
                    if (!k.value) it->setForeground(dim);   // a bound, not a measurement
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
        for (int c = 0; c < columnCount(); ++c)
            cells << (item(r, c) ? item(r, c)->text() : QString());
        lines << cells.join(QLatin1Char(','));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

CoefficientNotes::CoefficientNotes(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("coefficientNotes"));
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setAlignment(Qt::AlignLeft | Qt::AlignTop);
    setContentsMargins(4, 2, 4, 2);
    refresh();
}

void CoefficientNotes::setDataset(const DatasetPtr& ds, DisplayUnits u) {
    rec_ = ds;
    ds_ = ds && ds->result ? ds : nullptr;
    units_ = u;
    refresh();
}

void CoefficientNotes::setLevel(int level) {
    if (level == level_) return;
    level_ = level;
    refresh();
}

static QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

void CoefficientNotes::refresh() {
    // What the reader said about the file (rate from a comment, columns not read, jitter):
    // shown as soon as it is loaded, analysed or not.
    QString file;
    if (rec_) {
        QStringList notes;
        for (const auto& n : recordingNotes(rec_->recording, rec_->unread_accelerometers))
            notes << n.toHtmlEscaped();
        if (!notes.isEmpty()) file = tr("File: ") + notes.join(QStringLiteral(" · "));
    }
    QStringList fileTip;
    if (rec_)
        for (const auto& w : rec_->recording.timing.warnings) fileTip << QString::fromStdString(w);
    if (!ds_ || ds_->result->levels.empty()) {
        const QString run =
            tr("<i>Run an analysis: the coefficients and what they rest on appear here.</i>");
        setText(file.isEmpty() ? run : file + QStringLiteral("<br>") + run);
        setToolTip(plainToolTip(fileTip.join(QLatin1Char('\n'))));
        return;
    }
    const auto& r = *ds_->result;
    const auto& l0 = r.levels[0];
    const auto& c = l0.coefficients;
    const auto un = unit_name(r.unit);
    const QString inUnit = QString::fromUtf8(un.data(), int(un.size()));
    QStringList facts;
    if (c.adev_min)
        facts << tr("<b>min ADEV %1 %2</b> at τ = %3 s (in-run bias stability)")
                     .arg(formatValue(c.adev_min->dev * rateFactor(units_), 3),
                          rateUnitName(units_), formatValue(c.adev_min->tau_s, 3));
    if (const QString range = tauRangeText(c.tau_lo, c.tau_hi); !range.isEmpty())
        facts << tr("coefficients from %1").arg(range);
    QStringList sensor;
    const auto& f = l0.features;
    if (f.lsb) {
        const double q =
            quantization_from_lsb(*f.lsb * to_rad_per_s(r.unit), 1.0 / r.sample_rate_hz);
        sensor << tr("LSB %1 %2 (implies Q = %3 %4)")
                      .arg(formatValue(*f.lsb, 4), inUnit,
                           formatValue(toDisplay(Term::Q, q, units_), 3),
                           termUnit(Term::Q, units_));
    }
    for (const auto& t : f.tones)
        sensor << tr("tone %1 Hz, amplitude %2 %3")
                      .arg(formatValue(t.freq_hz, 4), formatValue(t.amplitude, 3), inUnit);
    if (f.warmup_s)
        sensor
            << tr("warm-up %1 s (trim it for the long-τ terms)").arg(formatValue(*f.warmup_s, 3));
    QString html;
    if (facts.isEmpty() && ds_->from_session) {
        // A results file of an older Gyroprint keeps values and sigmas, not what they rested on.
        html =
            tr("Level 0: this results file stores no curve minimum, τ ranges, bounds or sensor "
               "features; "
               "run the analysis (F5) to see them");
    } else {
        html = tr("Level 0: ") +
               (facts.isEmpty() ? tr("no curve minimum") : facts.join(QStringLiteral(" · ")));
        html += QStringLiteral("<br>") + tr("Recording: ") +
                (sensor.isEmpty() ? tr("no output quantum (LSB), tone or warm-up found")
                                  : sensor.join(QStringLiteral(" · ")));
    }
    QStringList warnings;
    for (const auto& w : c.warnings) warnings << esc(w);
    if (level_ > 0 && level_ < int(r.levels.size())) {
        const auto& lc = r.levels[level_].coefficients;
        QStringList lf;
        if (const QString range = tauRangeText(lc.tau_lo, lc.tau_hi); !range.isEmpty())
            lf << tr("coefficients from %1").arg(range);
        for (const auto& w : lc.warnings) lf << esc(w);
        if (!lf.isEmpty())
            warnings << tr("Level %1: %2").arg(level_).arg(lf.join(QStringLiteral("; ")));
    }
    if (!file.isEmpty()) html += QStringLiteral("<br>") + file;
    for (const auto& w : warnings) html += QStringLiteral("<br>⚠ ") + w;
    setText(html);
    QStringList tip = fileTip;
    for (const auto& w : f.warnings) tip << QString::fromStdString(w);
    setToolTip(plainToolTip(tip.join(QLatin1Char('\n'))));
}

ComparisonTable::ComparisonTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName(QStringLiteral("comparisonTable"));
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(true);
    setAlternatingRowColors(true);
}

void ComparisonTable::setDatasets(const DatasetPtr& a, const DatasetPtr& b, DisplayUnits u,
                                  int level) {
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
            setItem(row, 0,
                    new QTableWidgetItem(QStringLiteral("%1 %2 (level %3)")
                                             .arg(termSymbol(Term(t)), termName(Term(t)))
                                             .arg(l)));
            setItem(row, 1, new QTableWidgetItem(termUnit(Term(t), u)));
            // A bounded term reads "< bound" here too; the ratio needs two values.
            const auto& ca = a->result->levels[l].coefficients;
            const auto& cb = b->result->levels[l].coefficients;
            setItem(row, 2, new QTableWidgetItem(valueOrBound(ca, Term(t), u)));
            setItem(row, 3, new QTableWidgetItem(valueOrBound(cb, Term(t), u)));
            item(row, 2)->setToolTip(coefficientExplanation(coefficient(ca, Term(t)), Term(t), u));
            item(row, 3)->setToolTip(coefficientExplanation(coefficient(cb, Term(t)), Term(t), u));
            QString ratio = va && vb && *vb != 0 ? formatValue(*va / *vb, 3) : QStringLiteral("—");
            setItem(row, 4, new QTableWidgetItem(ratio));
            for (int c = 2; c < 5; ++c)
                item(row, c)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        }
    }
}

}   // namespace gp::ui
