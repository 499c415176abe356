#include "charts/noise_share_chart.hpp"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QPercentBarSeries>
#include <QtCharts/QValueAxis>

#include "session/display_units.hpp"
#include "session/surface_grid.hpp"

namespace gp::ui {

NoiseShareChart::NoiseShareChart(QWidget* parent) : ChartView(parent) {
    showMessage(tr("Noise share per level — run an analysis"));
}

void NoiseShareChart::setDataset(const DatasetPtr& ds) {
    ds_ = ds && ds->result ? ds : nullptr;
    shares_.clear();
    if (!ds_) {
        showMessage(tr("Noise share per level — run an analysis"));
        return;
    }
    const auto& r = *ds_->result;
    auto* chart = new QChart;
    styleChart(chart);
    chart->setTitle(tr("Share of each noise term in the AV model, per level"));
    auto* series = new QPercentBarSeries;
    static const QColor cols[] = {QColor(150, 150, 150), QColor(214, 39, 40), QColor(44, 160, 44),
                                  QColor(148, 103, 189), QColor(140, 86, 75)};
    std::vector<QBarSet*> sets;
    for (int t = 0; t < kTermCount; ++t) {
        // Short legend names: five full names ("Q (Quantization)") elided in narrow docks.
        static const char* shortName[] = {"quant.", "ARW", "bias", "RRW", "ramp"};
        auto* set = new QBarSet(
            QStringLiteral("%1 %2").arg(termSymbol(Term(t)), QString::fromLatin1(shortName[t])));
        set->setColor(cols[t]);
        set->setBorderColor(cols[t].darker(120));
        set->setSelectedColor(cols[t].lighter(150));
        sets.push_back(set);
    }
    QStringList cats;
    for (int l = 0; l < int(r.levels.size()); ++l) {
        auto sh = noiseShares(r.levels[l]);
        if (sh.empty()) sh.assign(kTermCount, 0.0);
        shares_.push_back(sh);
        for (int t = 0; t < kTermCount; ++t) *sets[t] << sh[t] * 100.0;
        cats << QString::number(l);
    }
    for (auto* s : sets) series->append(s);
    series->setBarWidth(0.8);
    chart->addSeries(series);
    auto* ax = new QBarCategoryAxis;
    ax->append(cats);
    ax->setTitleText(tr("level (0 = original)"));
    auto* ay = new QValueAxis;
    ay->setRange(0, 100);
    ay->setLabelFormat(QStringLiteral("%d %%"));
    ay->setTickCount(6);
    for (QAbstractAxis* a : {static_cast<QAbstractAxis*>(ax), static_cast<QAbstractAxis*>(ay)}) {
        QFont lf = a->labelsFont();
        lf.setPointSizeF(8);
        a->setLabelsFont(lf);
        QFont tf = a->titleFont();
        tf.setPointSizeF(8);
        a->setTitleFont(tf);
    }
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    series->attachAxis(ax);
    series->attachAxis(ay);
    chart->legend()->setAlignment(Qt::AlignBottom);
    connect(series, &QPercentBarSeries::clicked, this,
            [this](int index, QBarSet*) { emit levelSelected(index); });
    QChart* old = this->chart();
    setChart(chart);
    delete old;
    setHighlightedLevel(highlighted_);
}

void NoiseShareChart::setHighlightedLevel(int level) {
    highlighted_ = level;
    if (!ds_ || !chart()) return;
    for (auto* s : chart()->series()) {
        auto* bs = qobject_cast<QPercentBarSeries*>(s);
        if (!bs) continue;
        for (auto* set : bs->barSets()) {
            set->deselectAllBars();
            if (level >= 0 && level < set->count()) set->selectBar(level);
        }
    }
}

}   // namespace gp::ui
