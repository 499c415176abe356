#include "charts/adev_chart.hpp"

#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QScatterSeries>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "session/display_units.hpp"

namespace gp::ui {

AdevChart::AdevChart(QWidget* parent) : ChartView(parent) {
    showMessage(tr("Allan deviation — run an analysis"));
}

void AdevChart::clearData() {
    datasets_.clear();
    curves_.clear();
    showMessage(tr("Allan deviation — run an analysis"));
}

void AdevChart::setDataset(const DatasetPtr& ds, DisplayUnits u) {
    datasets_.clear();
    if (ds && ds->result) datasets_.push_back(ds);
    units_ = u;
    compare_ = false;
    rebuild();
}

void AdevChart::setComparison(const std::vector<DatasetPtr>& ds, DisplayUnits u) {
    datasets_.clear();
    for (const auto& d : ds)
        if (d && d->result) datasets_.push_back(d);
    units_ = u;
    compare_ = true;
    rebuild();
}

void AdevChart::setHighlightedLevel(int level) {
    highlighted_ = level;
    applyHighlight();
}

double AdevChart::levelPenWidth(int level) const {
    for (const auto& c : curves_)
        if (c.dataset == 0 && c.level == level) return c.series->pen().widthF();
    return 0;
}

static QString levelName(int level) {
    return level == 0 ? QObject::tr("L0 (original)") : QObject::tr("L%1").arg(level);
}

void AdevChart::rebuild() {
    curves_.clear();
    if (datasets_.empty()) {
        showMessage(tr("Allan deviation — run an analysis"));
        return;
    }
    auto* chart = new QChart;
    styleChart(chart);
    const QString est = QString::fromUtf8(estimator_name(datasets_[0]->analysed_with.estimator).data());
    chart->setTitle(compare_ ? tr("Allan deviation — comparison (%1)").arg(est.toUpper())
                             : tr("Allan deviation per level — %1 (%2)").arg(datasets_[0]->label(), est.toUpper()));
    double xlo = std::numeric_limits<double>::infinity(), xhi = 0, ylo = xlo, yhi = 0;
    std::vector<QAbstractSeries*> all;
    std::vector<QAbstractSeries*> noLegend;

    for (int di = 0; di < int(datasets_.size()); ++di) {
        const auto& ds = datasets_[di];
        const auto& r = *ds->result;
        const double f = inputToDisplay(r.unit, units_);
        const int nlev = int(r.levels.size());
        for (int l = 0; l < nlev; ++l) {
            auto* s = new QLineSeries;
            for (const auto& p : r.levels[l].curve) {
                if (!(p.dev > 0) || !(p.tau > 0)) continue;
                s->append(p.tau, p.dev * f);
                xlo = std::min(xlo, p.tau); xhi = std::max(xhi, p.tau);
                ylo = std::min(ylo, p.dev * f); yhi = std::max(yhi, p.dev * f);
            }
            QColor col;
            if (compare_) {
                col = datasetColor(di);
                if (l > 0) col.setAlphaF(0.35);
                s->setName(l == 0 ? tr("%1 L0").arg(ds->label()) : QString());
            } else {
                col = levelColor(l, nlev);
                s->setName(levelName(l));
            }
            QPen pen(col);
            pen.setWidthF(l == 0 ? 2.2 : 1.2);
            s->setPen(pen);
            s->setPointsVisible(l == 0);
            s->setMarkerSize(5);
            connect(s, &QLineSeries::clicked, this, [this, l] { emit levelSelected(l); });
            all.push_back(s);
            // Legend: level 0, the first and the last IMF (the colour ramp in between).
            if ((compare_ && l > 0) || (!compare_ && l > 1 && l < nlev - 1)) noLegend.push_back(s);
            if (!compare_ && l == nlev - 1 && l > 1) s->setName(tr("L%1 (ramp from L1)").arg(l));
            curves_.push_back({di, l, s});
        }
        // Level 0: confidence bars.
        if (!r.levels.empty()) {
            QColor barCol = compare_ ? datasetColor(di) : levelColor(0, nlev);
            for (const auto& p : r.levels[0].curve) {
                if (!(p.dev_lo > 0) || !(p.dev_hi > p.dev_lo)) continue;
                auto* bar = new QLineSeries;
                bar->append(p.tau, p.dev_lo * f);
                bar->append(p.tau, p.dev_hi * f);
                QPen bp(barCol);
                bp.setWidthF(1.0);
                bar->setPen(bp);
                all.push_back(bar);
                noLegend.push_back(bar);
                ylo = std::min(ylo, p.dev_lo * f);
            }
        }
        // IEEE-952 slope lines with read-off points (single mode, level 0).
        if (!compare_ && !r.levels.empty() && xhi > xlo) {
            const auto& c = r.levels[0].coefficients;
            const double rf = rateFactor(units_);
            struct Line { Term t; std::function<double(double)> fn; double tau_read; };
            std::vector<Line> lines;
            if (c.Q.value && *c.Q.value > 0) {
                double q = *c.Q.value;
                lines.push_back({Term::Q, [q](double t) { return std::sqrt(3.0) * q / t; }, std::sqrt(3.0)});
            }
            if (c.N.value && *c.N.value > 0) {
                double n = *c.N.value;
                lines.push_back({Term::N, [n](double t) { return n / std::sqrt(t); }, 1.0});
            }
            if (c.B.value && *c.B.value > 0) {
                double b = *c.B.value * std::sqrt(2 * std::numbers::ln2 / std::numbers::pi);
                double tr_ = c.B.tau_s > 0 ? c.B.tau_s : std::sqrt(xlo * xhi);
                lines.push_back({Term::B, [b](double) { return b; }, tr_});
            }
            if (c.K.value && *c.K.value > 0) {
                double k = *c.K.value;
                lines.push_back({Term::K, [k](double t) { return k * std::sqrt(t / 3.0); }, 3.0});
            }
            if (c.R.value && *c.R.value > 0) {
                double rr = *c.R.value;
                lines.push_back({Term::R, [rr](double t) { return rr * t / std::sqrt(2.0); }, std::sqrt(2.0)});
            }
            static const QColor termCols[] = {QColor(150, 150, 150), QColor(214, 39, 40), QColor(44, 160, 44),
                                              QColor(148, 103, 189), QColor(140, 86, 75)};
            for (const auto& ln : lines) {
                auto* s = new QLineSeries;
                const int steps = 24;
                for (int i = 0; i <= steps; ++i) {
                    double t = xlo * std::pow(xhi / xlo, double(i) / steps);
                    double y = ln.fn(t) * rf;
                    if (y > 0 && y >= ylo / 3 && y <= yhi * 3) s->append(t, y);
                }
                QPen pen(termCols[int(ln.t)]);
                pen.setStyle(Qt::DashLine);
                pen.setWidthF(1.2);
                s->setPen(pen);
                {
                    auto v = displayValue(c, ln.t, units_);
                    s->setName(QStringLiteral("%1 = %2 %3").arg(termSymbol(ln.t),
                        v ? formatValue(*v, 3) : QStringLiteral("?"), termUnit(ln.t, units_)));
                }
                if (s->count() < 2) { delete s; continue; }
                all.push_back(s);
                const double yr = ln.fn(ln.tau_read) * rf;
                if (ln.tau_read >= xlo && ln.tau_read <= xhi && yr > 0) {
                    auto* pt = new QScatterSeries;
                    pt->append(ln.tau_read, yr);
                    pt->setMarkerSize(9);
                    pt->setColor(termCols[int(ln.t)]);
                    pt->setBorderColor(termCols[int(ln.t)].darker());
                    auto v = displayValue(c, ln.t, units_);
                    pt->setPointLabelsFormat(QStringLiteral("%1=%2 %3").arg(termSymbol(ln.t),
                        v ? formatValue(*v, 3) : QStringLiteral("?"), termUnit(ln.t, units_)));
                    pt->setPointLabelsVisible(false);   // the value is in the legend
                    pt->setPointLabelsClipping(false);
                    QFont lf = pt->pointLabelsFont();
                    lf.setPointSizeF(8);
                    pt->setPointLabelsFont(lf);
                    pt->setPointLabelsColor(termCols[int(ln.t)].darker(130));
                    all.push_back(pt);
                    noLegend.push_back(pt);
                }
            }
        }
    }
    for (auto* s : all) chart->addSeries(s);
    auto* ax = makeLogAxis(tr("τ [s]"), xlo, xhi);
    auto* ay = makeLogAxis(tr("σ(τ) [%1]").arg(rateUnitName(units_)), ylo, yhi);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    for (auto* s : all) { s->attachAxis(ax); s->attachAxis(ay); }
    for (auto* s : noLegend) hideFromLegend(chart, s);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->legend()->setMarkerShape(QLegend::MarkerShapeRectangle);
    chart->legend()->setShowToolTips(true);
    QChart* old = this->chart();
    setChart(chart);
    delete old;
    applyHighlight();
}

void AdevChart::applyHighlight() {
    for (const auto& c : curves_) {
        QPen p = c.series->pen();
        const bool hl = c.level == highlighted_;
        const double base = c.level == 0 ? 2.2 : 1.2;
        p.setWidthF(hl ? base + 2.3 : base);
        c.series->setPen(p);
        if (compare_ && c.level > 0) {
            QColor col = datasetColor(c.dataset);
            col.setAlphaF(hl ? 1.0 : 0.3);
            p.setColor(col);
            c.series->setPen(p);
        }
        if (hl) c.series->setPointsVisible(true);
        else c.series->setPointsVisible(c.level == 0);
    }
}

} // namespace gp::ui
