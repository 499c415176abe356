#include "charts/adev_chart.hpp"

#include "session/display_text.hpp"

#include <QCursor>
#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QScatterSeries>
#include <cmath>
#include <limits>
#include <tuple>

#include "session/display_units.hpp"

namespace gp::ui {

// Qt Charts gives a right-hand legend at most 0.4 of the chart's width and elides longer names.
// A term line's full name ("N = 2.47 °/√h (fit)") that would not fit is shown compact
// ("N=2.47 °/√h"); the source is in the line's tooltip and the table.
AdevChart::AdevChart(QWidget* parent) : ChartView(parent) {
    showMessage(tr("Allan deviation — run an analysis"));
    setLayoutHook([this](const QSizeF& size) { fitTermNames(size); });
}

void AdevChart::fitTermNames(const QSizeF& size) {
    if (!chart() || termNames_.isEmpty()) return;
    const QFontMetricsF fm(chart()->legend()->font());
    double widest = 0;
    for (const auto& n : termNames_) widest = std::max(widest, fm.horizontalAdvance(n));
    constexpr double kMarkerAndMargins = 34;   // marker, spacing, legend margins (px)
    setCompactNames(widest + kMarkerAndMargins > 0.4 * size.width());
}

void AdevChart::setCompactNames(bool compact) {
    compactNames_ = compact;
    for (std::size_t i = 0; i < termLines_.size(); ++i)
        termLines_[i]->setName((compact ? termCompact_[i] : termNames_[i])
                                   .toHtmlEscaped());   // legends show rich text
}

void AdevChart::clearData() {
    datasets_.clear();
    curves_.clear();
    forgetTermLines();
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

// Legend names: level 0 is the recording itself; the IMFs run from the fastest (L1, purple) to
// the slowest (the last level, yellow), the levels in between on the colour ramp.
QString AdevChart::levelName(int level, int levels) {
    if (level == 0) return tr("L0 (original)");
    if (levels > 2 && level == 1) return tr("L1 (fastest IMF)");
    if (levels > 2 && level == levels - 1) return tr("L%1 (slowest IMF)").arg(level);
    return tr("L%1 (IMF)").arg(level);
}

QStringList AdevChart::legendNames() const {
    QStringList out;
    if (!chart()) return out;
    for (auto* m : chart()->legend()->markers())
        if (m->isVisible()) out << m->label();
    return out;
}

void AdevChart::forgetTermLines() {
    // The chart that owned them is replaced (and deletes them).
    termSeries_.clear();
    termLines_.clear();
    termNames_.clear();
    termCompact_.clear();
    termLevel_ = -1;
    axisX_ = axisY_ = nullptr;
}

void AdevChart::rebuild() {
    curves_.clear();
    forgetTermLines();
    if (datasets_.empty()) {
        showMessage(tr("Allan deviation — run an analysis"));
        return;
    }
    auto* chart = new QChart;
    styleChart(chart);
    const QString est =
        QString::fromUtf8(estimator_name(datasets_[0]->analysed_with.emdav.estimator).data());
    chart->setTitle(compare_ ? tr("Allan deviation — comparison (%1)").arg(est.toUpper())
                             : tr("Allan deviation per level — %1 (%2)")
                                   .arg(richEscaped(datasets_[0]->label()), est.toUpper()));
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
                xlo = std::min(xlo, p.tau);
                xhi = std::max(xhi, p.tau);
                ylo = std::min(ylo, p.dev * f);
                yhi = std::max(yhi, p.dev * f);
            }
            QColor col;
            if (compare_) {
                col = datasetColor(di);
                if (l > 0) col.setAlphaF(0.35);
                s->setName(l == 0 ? tr("%1 L0").arg(richEscaped(ds->label())) : QString());
            } else {
                col = levelColor(l, nlev);
                s->setName(levelName(l, nlev));
            }
            QPen pen(col);
            pen.setWidthF(l == 0 ? 2.2 : 1.2);
            s->setPen(pen);
            s->setPointsVisible(l == 0);
            s->setMarkerSize(5);
            connect(s, &QLineSeries::clicked, this, [this, l] { emit levelSelected(l); });
            all.push_back(s);
            // Legend: level 0, the fastest and the slowest IMF (the colour ramp in between).
            if ((compare_ && l > 0) || (!compare_ && l > 1 && l < nlev - 1)) noLegend.push_back(s);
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
    }
    for (auto* s : all) chart->addSeries(s);
    auto* ax = makeLogAxis(tr("τ [s]"), xlo, xhi);
    auto* ay = makeLogAxis(tr("σ(τ) [%1]").arg(rateUnitName(units_)), ylo, yhi);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    for (auto* s : all) {
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
    for (auto* s : noLegend) hideFromLegend(chart, s);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->legend()->setMarkerShape(QLegend::MarkerShapeRectangle);
    chart->legend()->setShowToolTips(true);
    QChart* old = this->chart();
    setChart(chart);
    delete old;
    axisX_ = ax;
    axisY_ = ay;
    std::tie(axisLo_, axisHi_) = decadeRange(ylo, yhi);
    applyHighlight();
}

// One colour per term, none of them on the level ramp (black, purple … yellow).
static QColor termColor(Term t) {
    static const QColor cols[] = {QColor(127, 127, 127), QColor(214, 39, 40), QColor(255, 127, 14),
                                  QColor(200, 50, 170), QColor(140, 86, 75)};
    return cols[int(t)];
}

void AdevChart::rebuildTermLines() {
    QChart* chart = this->chart();
    for (auto* s : termSeries_) {
        chart->removeSeries(s);
        delete s;
    }
    termSeries_.clear();
    termLines_.clear();
    termNames_.clear();
    termCompact_.clear();
    termLevel_ = -1;
    if (compare_ || datasets_.empty() || !axisX_ || !axisY_) return;
    const auto& r = *datasets_[0]->result;
    const int nlev = int(r.levels.size());
    if (nlev == 0) return;
    const int level = highlighted_ >= 0 && highlighted_ < nlev ? highlighted_ : 0;
    termLevel_ = level;
    const auto& c = r.levels[level].coefficients;
    auto* lx = static_cast<QLogValueAxis*>(axisX_);
    const double xa = lx->min(), xb = lx->max();
    const double rf = rateFactor(units_);
    const DisplayUnits u = units_;
    for (int ti = 0; ti < kTermCount; ++ti) {
        const Term t = Term(ti);
        const auto& k = coefficient(c, t);
        const bool bound = !k.value;
        const double coef = bound ? k.upper_95.value_or(0) : *k.value;
        if (!(coef > 0) || !std::isfinite(coef)) continue;
        double lo = k.tau_lo, hi = k.tau_hi;
        if (!(hi > 0)) {
            // Range not known (a results file of an older Gyroprint): the estimate's taus, else all.
            lo = c.tau_hi > 0 ? c.tau_lo : xa;
            hi = c.tau_hi > 0 ? c.tau_hi : xb;
        }
        if (!(lo > 0)) lo = hi;
        // A term read at one tau (a bound, a flat minimum) gets a short stretch around it.
        if (hi / lo < 1.5) {
            const double mid = std::sqrt(lo * hi), half = bound ? 3.0 : 2.0;
            lo = mid / half;
            hi = mid * half;
        }
        // Within the taus the estimate used (a bound holds there only) and the axis.
        if (c.tau_hi > 0) {
            lo = std::max(lo, c.tau_lo);
            hi = std::min(hi, c.tau_hi);
        }
        lo = std::max(lo, xa);
        hi = std::min(hi, xb);
        if (!(hi > lo)) continue;
        auto* s = new QLineSeries;
        constexpr int kSteps = 16;
        for (int i = 0; i <= kSteps; ++i) {
            const double tau = lo * std::pow(hi / lo, double(i) / kSteps);
            const double y = termDeviation(t, coef, tau) * rf;
            if (y >= axisLo_ && y <= axisHi_) s->append(tau, y);
        }
        if (s->count() < 2) {
            delete s;
            continue;
        }
        QPen pen(termColor(t));
        pen.setWidthF(bound ? 1.3 : 2.4);
        pen.setStyle(bound ? Qt::DashLine : Qt::SolidLine);
        s->setPen(pen);
        const QString prefix = level > 0 ? tr("L%1 ").arg(level) : QString();
        const QString src = sourceLabel(k.source);
        const QString sym = prefix + termSymbol(t), unit = termUnit(t, u);
        const QString v =
            bound ? formatBound(toDisplay(t, coef, u)) : formatValue(toDisplay(t, coef, u), 3);
        const QString name =
            bound ? tr("%1 < %2 %3 (95 %)").arg(sym, v, unit)
                  : tr("%1 = %2 %3%4")
                        .arg(sym, v, unit,
                             src.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(src));
        termNames_ << name;
        termCompact_ << QStringLiteral("%1%2%3 %4")
                            .arg(sym, bound ? QStringLiteral("<") : QStringLiteral("="), v, unit);
        s->setName((compactNames_ ? termCompact_.back() : name).toHtmlEscaped());
        const QString why = coefficientExplanation(k, t, u);
        connect(s, &QLineSeries::hovered, this, [why](const QPointF&, bool on) {
            if (on)
                QToolTip::showText(QCursor::pos(), why);
            else
                QToolTip::hideText();
        });
        chart->addSeries(s);
        s->attachAxis(axisX_);
        s->attachAxis(axisY_);
        termSeries_.push_back(s);
        termLines_.push_back(s);
        // A value read off the curve: its read-off point.
        if (!bound && k.source == CoefficientSource::ReadOff && k.tau_s >= xa && k.tau_s <= xb) {
            const double y = termDeviation(t, coef, k.tau_s) * rf;
            if (y >= axisLo_ && y <= axisHi_) {
                auto* pt = new QScatterSeries;
                pt->append(k.tau_s, y);
                pt->setMarkerSize(9);
                pt->setColor(termColor(t));
                pt->setBorderColor(termColor(t).darker());
                chart->addSeries(pt);
                pt->attachAxis(axisX_);
                pt->attachAxis(axisY_);
                hideFromLegend(chart, pt);
                termSeries_.push_back(pt);
            }
        }
    }
    fitTermNames(QSizeF(size()));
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
        if (hl)
            c.series->setPointsVisible(true);
        else
            c.series->setPointsVisible(c.level == 0);
    }
    if (!compare_ && !datasets_.empty()) {
        const int nlev = int(datasets_[0]->result->levels.size());
        const int shown = highlighted_ >= 0 && highlighted_ < nlev ? highlighted_ : 0;
        if (shown != termLevel_) rebuildTermLines();
    }
}

// ---- Coefficient tau-limit handles (drawn over the chart, not part of its scene: exports
// and reports do not show them).

void AdevChart::setTauLimits(double minS, double maxS) {
    limit_[0] = minS > 0 ? minS : 0;
    limit_[1] = maxS > 0 ? maxS : 0;
    viewport()->update();
}

double AdevChart::handleTau(int which, bool* automatic) const {
    if (compare_ || datasets_.empty() || !axisX_ || curves_.empty() || !chart()) return 0;
    if (automatic) *automatic = !(limit_[which] > 0);
    if (limit_[which] > 0) return limit_[which];
    const auto& r = *datasets_[0]->result;
    if (r.levels.empty()) return 0;
    const auto& c = r.levels[0].coefficients;
    return which == 0 ? c.tau_lo : c.tau_hi;
}

double AdevChart::tauToSceneX(double tau) const {
    if (!(tau > 0) || !axisY_ || curves_.empty() || !chart()) return -1;
    const double y = static_cast<QLogValueAxis*>(axisY_)->min();
    const QPointF p = chart()->mapToPosition(QPointF(tau, y), curves_[0].series);
    const double x = chart()->mapToScene(p).x();
    const QRectF plot = chart()->mapRectToScene(chart()->plotArea());
    return x >= plot.left() - 0.5 && x <= plot.right() + 0.5 ? x : -1;
}

double AdevChart::tauToViewportX(double tau) const {
    const double x = tauToSceneX(tau);
    return x < 0 ? -1 : viewportTransform().map(QPointF(x, 0)).x();
}

QRectF AdevChart::plotAreaInViewport() const {
    if (!chart()) return {};
    return viewportTransform().mapRect(chart()->mapRectToScene(chart()->plotArea()));
}

double AdevChart::handleX(int which) const {
    if (drag_ == which) return viewportTransform().map(QPointF(dragX_, 0)).x();
    return tauToViewportX(handleTau(which, nullptr));
}

int AdevChart::handleAt(const QPointF& pos) const {
    const QRectF plot = plotAreaInViewport();
    if (pos.y() < plot.top() || pos.y() > plot.bottom()) return -1;
    int best = -1;
    double bestD = 6;   // px
    for (int w = 0; w < 2; ++w) {
        const double x = handleX(w);
        if (x >= 0 && std::abs(x - pos.x()) <= bestD) {
            best = w;
            bestD = std::abs(x - pos.x());
        }
    }
    return best;
}

void AdevChart::drawForeground(QPainter* painter, const QRectF& rect) {
    QChartView::drawForeground(painter, rect);
    if (!chart()) return;
    const QRectF plot = chart()->mapRectToScene(chart()->plotArea());
    const QColor base = isDarkPalette() ? QColor(110, 170, 255) : QColor(20, 90, 190);
    for (int w = 0; w < 2; ++w) {
        bool automatic = true;
        const double tau = handleTau(w, &automatic);
        const double x = drag_ == w ? dragX_ : tauToSceneX(tau);
        if (x < 0) continue;
        QColor col = base;
        if (automatic && drag_ != w) col.setAlphaF(0.4);
        QPen pen(col, drag_ == w ? 2.5 : 1.8,
                 automatic && drag_ != w ? Qt::DashLine : Qt::SolidLine);
        painter->save();
        painter->setPen(pen);
        painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        // A grip at the top: a small triangle pointing into the taus the coefficients may use.
        const double d = w == 0 ? 6 : -6;
        painter->setBrush(col);
        painter->setPen(Qt::NoPen);
        const QPointF tri[3] = {{x, plot.top()}, {x + d, plot.top() + 6}, {x, plot.top() + 12}};
        painter->drawPolygon(tri, 3);
        painter->restore();
    }
}

void AdevChart::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) {
        const int w = handleAt(e->position());
        if (w >= 0) {
            dragX_ = tauToSceneX(handleTau(w, nullptr));
            drag_ = w;
            dragMoved_ = false;
            e->accept();
            return;
        }
    }
    ChartView::mousePressEvent(e);
}

void AdevChart::mouseMoveEvent(QMouseEvent* e) {
    if (drag_ >= 0) {
        const QRectF plot = chart()->mapRectToScene(chart()->plotArea());
        double lo = plot.left(), hi = plot.right();
        // τ min stays left of τ max and the other way round.
        const double other = tauToSceneX(handleTau(1 - drag_, nullptr));
        if (other >= 0) {
            if (drag_ == 0)
                hi = std::max(lo, other - 4);
            else
                lo = std::min(hi, other + 4);
        }
        const double x = std::clamp(viewportTransform().inverted().map(e->position()).x(), lo, hi);
        if (std::abs(x - dragX_) > 0.5) dragMoved_ = true;
        dragX_ = x;
        viewport()->update();
        e->accept();
        return;
    }
    if (handleAt(e->position()) >= 0)
        viewport()->setCursor(Qt::SizeHorCursor);
    else
        viewport()->unsetCursor();
    ChartView::mouseMoveEvent(e);
}

void AdevChart::mouseReleaseEvent(QMouseEvent* e) {
    if (drag_ >= 0 && e->button() == Qt::LeftButton) {
        const int w = drag_;
        drag_ = -1;
        viewport()->update();
        e->accept();
        if (!dragMoved_ || curves_.empty()) return;
        const QPointF p = chart()->mapFromScene(QPointF(dragX_, 0));
        double tau = chart()->mapToValue(p, curves_[0].series).x();
        if (!(tau > 0) || !std::isfinite(tau)) return;
        const double step =
            std::pow(10.0, std::floor(std::log10(tau)) - 2);   // 3 significant digits
        tau = std::round(tau / step) * step;
        emit tauLimitDragged(w, tau);
        return;
    }
    ChartView::mouseReleaseEvent(e);
}

void AdevChart::mouseDoubleClickEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) {
        const int w = drag_ >= 0 ? drag_ : handleAt(e->position());
        if (w >= 0) {
            drag_ = -1;
            viewport()->update();
            e->accept();
            emit tauLimitDragged(w, 0);
            return;
        }
    }
    ChartView::mouseDoubleClickEvent(e);
}

}   // namespace gp::ui
