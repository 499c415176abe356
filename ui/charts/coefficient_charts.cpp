#include "charts/coefficient_charts.hpp"

#include <QCursor>
#include <QFontMetricsF>
#include <QGridLayout>
#include <QPainter>
#include <QToolTip>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <cmath>
#include <limits>

namespace gp::ui {

double levelTickStep(int levels, double plotWidth, const QFont& font) {
    // Qt Charts elides a label wider than the space between its ticks. Widest label + a gap.
    const QFontMetricsF fm(font);
    const double labelW =
        fm.horizontalAdvance(QString::number(std::max(1, levels - 1))) + fm.height();
    const int last = std::max(1, levels - 1);
    for (int step : {1, 2, 5, 10, 20, 50}) {
        const double spacing = plotWidth * step / (last + 1.0);   // axis spans -0.5 .. last + 0.5
        if (spacing >= labelW) return step;
    }
    return 100;
}

// The 95 % upper bound of a term the level only bounds (value null), in display units.
static std::optional<double> displayBound(const NoiseCoefficients& c, Term t, DisplayUnits u) {
    const auto& k = coefficient(c, t);
    if (k.value || !k.upper_95 || !std::isfinite(*k.upper_95) || !(*k.upper_95 > 0))
        return std::nullopt;
    return toDisplay(t, *k.upper_95, u);
}

// A hollow triangle pointing down ("at most here"), as the brush of a square scatter marker
// (Qt Charts has no such marker shape).
static QImage boundMarker(const QColor& colour, int size) {
    QImage img(size, size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    QPen pen(colour);
    pen.setWidthF(1.8);
    pen.setJoinStyle(Qt::MiterJoin);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    const double m = 1.5, s = size;
    p.drawPolygon(QPolygonF{QPointF(m, m + 0.5), QPointF(s - m, m + 0.5), QPointF(s / 2, s - m)});
    return img;
}

QString CoefficientCharts::pointToolTip(int term, int level) const {
    if (!ds_ || term < 0 || term >= 4 || level < 0 || level >= int(ds_->result->levels.size()))
        return {};
    const auto& k = coefficient(ds_->result->levels[level].coefficients, kTerms[term]);
    return tr("Level %1%2\n%3")
        .arg(level)
        .arg(level == 0 ? tr(" (original signal)") : QString())
        .arg(coefficientExplanation(k, kTerms[term], units_));
}

CoefficientCharts::CoefficientCharts(QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    for (int i = 0; i < 4; ++i) {
        views_[i] = new ChartView(this);
        views_[i]->setMinimumSize(130, 110);
        views_[i]->showMessage(termName(kTerms[i]));
        grid->addWidget(views_[i], i / 2, i % 2);
    }
}

void CoefficientCharts::setDataset(const DatasetPtr& ds, DisplayUnits u) {
    ds_ = ds && ds->result ? ds : nullptr;
    units_ = u;
    rebuild();
}

void CoefficientCharts::setHighlightedLevel(int level) {
    highlighted_ = level;
    applyHighlight();
}

void CoefficientCharts::rebuild() {
    for (int i = 0; i < 4; ++i) {
        marks_[i] = nullptr;
        bounds_[i] = nullptr;
        const Term t = kTerms[i];
        if (!ds_) {
            views_[i]->setLayoutHook({});
            views_[i]->showMessage(termName(t));
            continue;
        }
        const auto& r = *ds_->result;
        auto* chart = new QChart;
        styleChart(chart);
        static const char* shortNames[] = {"Quantization", "ARW", "Bias instability", "RRW",
                                           "Rate ramp"};
        chart->setTitle(
            QStringLiteral("%1 %2 [%3]")
                .arg(QString::fromLatin1(shortNames[int(t)]), termSymbol(t), termUnit(t, units_)));
        chart->legend()->hide();
        auto* line = new QLineSeries;
        auto* pts = new QScatterSeries;
        auto* zero = new QScatterSeries;
        auto* ref = new QLineSeries;
        auto* mark = new QScatterSeries;
        // Levels that only bound the term: the bound, as a hollow triangle pointing down.
        auto* bounds = new QScatterSeries;
        auto* bound0 = new QScatterSeries;
        double lo = std::numeric_limits<double>::infinity(), hi = 0;
        const int nlev = int(r.levels.size());
        std::optional<double> v0;
        for (int l = 0; l < nlev; ++l) {
            if (auto b = displayBound(r.levels[l].coefficients, t, units_)) {
                lo = std::min(lo, *b);
                hi = std::max(hi, *b);
                (l == 0 ? bound0 : bounds)->append(l, *b);
            }
        }
        for (int l = 0; l < nlev; ++l) {
            auto v = displayValue(r.levels[l].coefficients, t, units_);
            if (!v || !(*v > 0)) continue;
            lo = std::min(lo, *v);
            hi = std::max(hi, *v);
            if (l == 0) {
                zero->append(0, *v);
                v0 = v;
            } else {
                line->append(l, *v);
                pts->append(l, *v);
            }
        }
        if (v0) {
            ref->append(0, *v0);
            ref->append(std::max(1, nlev - 1), *v0);
        }
        QPen lp(datasetColor(0));
        lp.setWidthF(1.8);
        line->setPen(lp);
        pts->setColor(datasetColor(0));
        pts->setBorderColor(datasetColor(0).darker());
        pts->setMarkerSize(7);
        zero->setMarkerShape(QScatterSeries::MarkerShapeRotatedRectangle);
        zero->setColor(QColor(214, 39, 40));
        zero->setBorderColor(QColor(120, 0, 0));
        zero->setMarkerSize(12);
        zero->setPointLabelsFormat(tr("AV"));
        zero->setPointLabelsVisible(true);
        zero->setPointLabelsColor(QColor(214, 39, 40));
        QPen rp(QColor(214, 39, 40));
        rp.setStyle(Qt::DashLine);
        ref->setPen(rp);
        mark->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        mark->setColor(Qt::transparent);
        mark->setBorderColor(QColor(255, 160, 0));
        QPen mp(QColor(255, 160, 0));
        mp.setWidthF(3);
        mark->setPen(mp);
        mark->setMarkerSize(16);
        marks_[i] = mark;
        bounds_[i] = bounds;
        constexpr int kBoundSize = 12;
        bounds->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
        bounds->setMarkerSize(kBoundSize);
        bounds->setBrush(boundMarker(datasetColor(0), kBoundSize));
        bounds->setPen(QColor(Qt::transparent));
        bound0->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
        bound0->setMarkerSize(kBoundSize + 2);
        bound0->setBrush(boundMarker(QColor(214, 39, 40), kBoundSize + 2));
        bound0->setPen(QColor(Qt::transparent));
        bound0->setPointLabelsFormat(tr("AV"));
        bound0->setPointLabelsVisible(true);
        bound0->setPointLabelsColor(QColor(214, 39, 40));
        for (QXYSeries* s :
             std::initializer_list<QXYSeries*>{ref, line, pts, bounds, zero, bound0, mark})
            chart->addSeries(s);
        auto* ax = new QValueAxis;
        ax->setRange(-0.5, std::max(1, nlev - 1) + 0.5);
        ax->setTickType(QValueAxis::TicksDynamic);
        ax->setTickAnchor(0);
        ax->setTickInterval(levelTickStep(nlev, 1e9, ax->labelsFont()));
        ax->setLabelFormat(QStringLiteral("%d"));
        ax->setTitleText(tr("level"));
        QFont f = ax->labelsFont();
        f.setPointSizeF(8);
        ax->setLabelsFont(f);
        QFont tf = ax->titleFont();
        tf.setPointSizeF(8);
        ax->setTitleFont(tf);
        if (!(hi > 0)) {
            lo = 1;
            hi = 10;
        }
        QAbstractAxis* ay = nullptr;
        if (hi / lo < 30) {   // less than ~1.5 decades: a linear axis from 0 reads better
            auto* lin = new QValueAxis;
            lin->setRange(0, hi * 1.15);
            lin->setLabelFormat(QStringLiteral("%.2g"));
            lin->setTickCount(5);
            QFont lf = lin->labelsFont();
            lf.setPointSizeF(8);
            lin->setLabelsFont(lf);
            ay = lin;
        } else {
            ay = makeLogAxis(QString(), lo, hi);
        }
        chart->addAxis(ax, Qt::AlignBottom);
        chart->addAxis(ay, Qt::AlignLeft);
        for (QAbstractSeries* s : chart->series()) {
            s->attachAxis(ax);
            s->attachAxis(ay);
        }
        for (QXYSeries* s : std::initializer_list<QXYSeries*>{pts, zero, bounds, bound0}) {
            connect(s, &QXYSeries::clicked, this,
                    [this](const QPointF& p) { emit levelSelected(int(std::lround(p.x()))); });
            // "Level 3: B < 0.0091 °/h (95 % upper bound) ..." or "N = value ± sigma ...".
            connect(s, &QXYSeries::hovered, this, [this, i](const QPointF& p, bool on) {
                if (on)
                    QToolTip::showText(QCursor::pos(), pointToolTip(i, int(std::lround(p.x()))),
                                       this);
                else
                    QToolTip::hideText();
            });
        }
        // Level ticks thin out with the width so that no label is elided to "...": the plot
        // width at the next size is the chart width minus the margins and the value axis of the
        // last layout (a first guess of 70 px before any layout).
        auto* linY = qobject_cast<QValueAxis*>(ay);
        auto* logY = qobject_cast<QLogValueAxis*>(ay);
        auto fitTicks = [chart, ax, linY, logY, nlev](const QSizeF& next) {
            const QRectF area = chart->plotArea();
            const double margins = area.width() > 1 ? chart->size().width() - area.width() : 70.0;
            const double step = levelTickStep(nlev, next.width() - margins, ax->labelsFont());
            if (ax->tickInterval() != step) ax->setTickInterval(step);
            // A short chart (four share a dock at 1280x800) drops the "level" axis title rather
            // than letting Qt Charts elide every label for want of height.
            const bool title = next.height() >= 170;
            if (ax->isTitleVisible() != title) ax->setTitleVisible(title);
            if (linY && linY->tickCount() != (title ? 5 : 3)) linY->setTickCount(title ? 5 : 3);
            // ... and labels every second decade on a log axis of more than three decades.
            const double base = !title && logY && logY->max() / logY->min() > 1.5e3 ? 100.0 : 10.0;
            if (logY && logY->base() != base) logY->setBase(base);
        };
        fitTicks(QSizeF(views_[i]->size()));
        views_[i]->setLayoutHook(fitTicks);
        QChart* old = views_[i]->chart();
        views_[i]->setChart(chart);
        delete old;
    }
    applyHighlight();
}

void CoefficientCharts::applyHighlight() {
    if (!ds_) return;
    const auto& r = *ds_->result;
    for (int i = 0; i < 4; ++i) {
        if (!marks_[i]) continue;
        marks_[i]->clear();
        if (highlighted_ < 0 || highlighted_ >= int(r.levels.size())) continue;
        auto v = displayValue(r.levels[highlighted_].coefficients, kTerms[i], units_);
        if (!v) v = displayBound(r.levels[highlighted_].coefficients, kTerms[i], units_);
        if (v && *v > 0) marks_[i]->append(highlighted_, *v);
    }
}

QImage CoefficientCharts::renderImage(QSize size) {
    if (size.isEmpty()) size = this->size();
    QImage img(size, QImage::Format_ARGB32);
    img.fill(isDarkPalette() ? QColor(40, 40, 40) : Qt::white);
    QPainter p(&img);
    const QSize cell(size.width() / 2, size.height() / 2);
    for (int i = 0; i < 4; ++i)
        p.drawImage(QPoint((i % 2) * cell.width(), (i / 2) * cell.height()),
                    views_[i]->renderImage(cell));
    return img;
}

}   // namespace gp::ui
