#include "charts/imf_viewer.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "session/display_units.hpp"

namespace gp::ui {

ImfViewer::ImfViewer(QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(2, 2, 2, 2);
    auto* h = new QHBoxLayout;
    h->addWidget(new QLabel(tr("Level:"), this));
    combo_ = new QComboBox(this);
    combo_->setObjectName(QStringLiteral("imfLevelCombo"));
    combo_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    h->addWidget(combo_);
    h->addStretch(1);
    v->addLayout(h);
    view_ = new ChartView(this);
    view_->showMessage(tr("IMF viewer — run an analysis"));
    v->addWidget(view_, 1);
    connect(combo_, &QComboBox::activated, this, [this](int i) {
        showLevel(i);
        const int level = combo_->itemData(i).toInt();
        if (level >= 0) emit levelSelected(level);
    });
}

ImfViewer::Band ImfViewer::band(const std::vector<double>& y, double dt, int buckets) {
    Band out;
    const std::size_t n = y.size();
    if (n <= std::size_t(2 * buckets)) {
        out.upper.reserve(n);
        for (std::size_t i = 0; i < n; ++i) out.upper.emplace_back(i * dt, y[i]);
        return out;
    }
    out.upper.reserve(std::size_t(buckets) + 1);
    out.lower.reserve(std::size_t(buckets) + 1);
    for (int b = 0; b < buckets; ++b) {
        const std::size_t a = n * b / buckets, e = n * (b + 1) / buckets;
        const auto [lo, hi] =
            std::minmax_element(y.begin() + std::ptrdiff_t(a), y.begin() + std::ptrdiff_t(e));
        out.upper.emplace_back(a * dt, *hi);
        out.lower.emplace_back(a * dt, *lo);
    }
    // Close the band at the last sample's time, so the plot spans the whole record.
    out.upper.emplace_back((n - 1) * dt, out.upper.back().y());
    out.lower.emplace_back((n - 1) * dt, out.lower.back().y());
    return out;
}

void ImfViewer::setDataset(const DatasetPtr& ds, DisplayUnits u) {
    const int keep = combo_->currentIndex();
    ds_ = ds && ds->result ? ds : nullptr;
    units_ = u;
    combo_->clear();
    if (!ds_) {
        view_->showMessage(tr("IMF viewer — run an analysis"));
        return;
    }
    const auto& r = *ds_->result;
    for (int l = 0; l < int(r.levels.size()); ++l)
        combo_->addItem(l == 0 ? tr("0 — original") : tr("%1 — IMF %1").arg(l), l);
    if (!r.decomposition.residue.empty()) combo_->addItem(tr("residue"), -1);
    const int idx = keep >= 0 && keep < combo_->count() ? keep : std::min(1, combo_->count() - 1);
    combo_->setCurrentIndex(idx);
    showLevel(idx);
}

int ImfViewer::shownLevel() const { return combo_->count() ? combo_->currentData().toInt() : -1; }

void ImfViewer::setHighlightedLevel(int level) {
    const int i = combo_->findData(level);
    if (i >= 0 && i != combo_->currentIndex()) {
        combo_->setCurrentIndex(i);
        showLevel(i);
    }
}

void ImfViewer::showLevel(int index) {
    if (!ds_ || index < 0) return;
    const auto& r = *ds_->result;
    const int level = combo_->itemData(index).toInt();
    const std::vector<double>* y = nullptr;
    const int axis = ds_->analysed_axis >= 0 ? ds_->analysed_axis : ds_->axis;
    if (level == 0 && axis < int(ds_->recording.channels.size()))
        y = &ds_->recording.channels[axis].samples;
    else if (level > 0 && level - 1 < int(r.decomposition.imfs.size()))
        y = &r.decomposition.imfs[level - 1];
    else if (level < 0)
        y = &r.decomposition.residue;
    if (!y || y->empty()) {
        view_->showMessage(tr("Level %1: IMF not kept").arg(level));
        return;
    }
    const double f = inputToDisplay(r.unit, units_);
    const double dt = 1.0 / r.sample_rate_hz;
    Band band = ImfViewer::band(*y, dt, 640);   // ~ one bucket per logical pixel of a docked plot
    double lo = 1e300, hi = -1e300;
    for (auto* line : {&band.upper, &band.lower})
        for (auto& p : *line) {
            p.setY(p.y() * f);
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
    auto* chart = new QChart;
    styleChart(chart);
    chart->legend()->hide();
    QString title;
    if (level < 0)
        title = tr("Residue");
    else if (level == 0)
        title = tr("Level 0 — original signal (mean frequency %1 Hz)")
                    .arg(formatValue(r.levels[0].mean_freq_hz, 3));
    else
        title = tr("Level %1 — IMF %1, mean frequency %2 Hz")
                    .arg(level)
                    .arg(formatValue(r.levels[level].mean_freq_hz, 3));
    chart->setTitle(title);
    const QColor colour = level > 0 ? levelColor(level, int(r.levels.size())) : levelColor(0, 1);
    QPen pen(colour);
    pen.setWidthF(1.0);
    auto* upper = new QLineSeries;
    upper->replace(QList<QPointF>(band.upper.begin(), band.upper.end()));
    QAbstractSeries* s = upper;
    if (band.lower.empty()) {
        upper->setPen(pen);
    } else {
        auto* lower = new QLineSeries;
        lower->replace(QList<QPointF>(band.lower.begin(), band.lower.end()));
        auto* area = new QAreaSeries(upper, lower);
        area->setPen(Qt::NoPen);   // stroking the jagged band outline cost as much as the zigzag
        area->setBrush(colour);
        s = area;
    }
    chart->addSeries(s);
    auto* ax = new QValueAxis;
    ax->setRange(0, y->size() * dt);
    ax->setTitleText(tr("time [s]"));
    ax->setLabelFormat(QStringLiteral("%g"));
    auto* ay = new QValueAxis;
    const double pad = (hi - lo) * 0.05 + 1e-300;
    ay->setRange(lo - pad, hi + pad);
    ay->setTitleText(tr("rate [%1]").arg(rateUnitName(units_)));
    ay->setLabelFormat(QStringLiteral("%.3g"));
    for (auto* a : {ax, ay}) {
        QFont lf = a->labelsFont();
        lf.setPointSizeF(8);
        a->setLabelsFont(lf);
        QFont tf = a->titleFont();
        tf.setPointSizeF(8);
        a->setTitleFont(tf);
    }
    ax->applyNiceNumbers();
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    s->attachAxis(ax);
    s->attachAxis(ay);
    QChart* old = view_->chart();
    view_->setChart(chart);
    delete old;
}

}   // namespace gp::ui
