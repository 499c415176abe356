#include "charts/chart_style.hpp"

#include <QApplication>
#include <QGraphicsLayout>
#include <QPainter>
#include <QPalette>
#include <QResizeEvent>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>
#include <QtCharts/QXYSeries>
#include <cmath>

namespace gp::ui {

namespace {
int printStyleDepth = 0;   // GUI thread only
}

PrintStyle::PrintStyle() { ++printStyleDepth; }
PrintStyle::~PrintStyle() { --printStyleDepth; }
bool PrintStyle::active() { return printStyleDepth > 0; }

bool isDarkPalette() {
    if (PrintStyle::active()) return false;
    const QColor w = QApplication::palette().color(QPalette::Window);
    return w.lightness() < 110;
}

QColor levelColor(int level, int levels) {
    if (level == 0) return isDarkPalette() ? QColor(240, 240, 240) : QColor(20, 20, 20);
    // viridis-like ramp from purple (level 1, high frequency) to yellow (last level)
    static const QColor stops[] = {QColor(68, 1, 84), QColor(59, 82, 139), QColor(33, 145, 140),
                                   QColor(94, 201, 98), QColor(230, 200, 30)};
    const double t = levels > 2 ? double(level - 1) / double(levels - 2) : 0.0;
    const double x = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(3, int(x));
    const double f = x - i;
    auto mix = [&](int a, int b) { return int(a + (b - a) * f); };
    return QColor(mix(stops[i].red(), stops[i + 1].red()),
                  mix(stops[i].green(), stops[i + 1].green()),
                  mix(stops[i].blue(), stops[i + 1].blue()));
}

QColor datasetColor(int index) { return index == 0 ? QColor(31, 119, 180) : QColor(230, 110, 20); }

void styleChart(QChart* chart) {
    chart->setTheme(isDarkPalette() ? QChart::ChartThemeDark : QChart::ChartThemeLight);
    chart->setBackgroundRoundness(0);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    QFont f = chart->titleFont();
    f.setPointSizeF(10);
    f.setBold(true);
    chart->setTitleFont(f);
    QFont lf = chart->legend()->font();
    lf.setPointSizeF(8);
    chart->legend()->setFont(lf);
    chart->setAnimationOptions(QChart::NoAnimation);
}

std::pair<double, double> decadeRange(double lo, double hi) {
    if (!(lo > 0) || !(hi > 0) || !std::isfinite(lo) || !std::isfinite(hi)) return {1e-3, 1e3};
    double a = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
    double b = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (b <= a) b = a * 10;
    return {a, b};
}

QLogValueAxis* makeLogAxis(const QString& title, double lo, double hi) {
    auto* ax = new QLogValueAxis;
    ax->setBase(10);
    auto [a, b] = decadeRange(lo, hi);
    ax->setRange(a, b);
    const int decades = int(std::lround(std::log10(b / a)));
    ax->setLabelFormat(decades > 0 && a >= 0.01 && b <= 1e4 ? QStringLiteral("%g")
                                                            : QStringLiteral("%.0e"));
    ax->setMinorTickCount(0);
    ax->setTitleText(title);
    QFont f = ax->labelsFont();
    f.setPointSizeF(8);
    ax->setLabelsFont(f);
    QFont tf = ax->titleFont();
    tf.setPointSizeF(9);
    tf.setBold(false);
    ax->setTitleFont(tf);
    QPen grid = ax->minorGridLinePen();
    grid.setStyle(Qt::DotLine);
    ax->setMinorGridLinePen(grid);
    return ax;
}

void hideFromLegend(QChart* chart, QAbstractSeries* s) {
    for (auto* m : chart->legend()->markers(s)) m->setVisible(false);
}

ChartView::ChartView(QWidget* parent) : QChartView(parent) {
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(200, 150);
}

QImage ChartView::renderImage(QSize size) {
    if (size.isEmpty()) size = this->size();
    QImage img(size, QImage::Format_ARGB32);
    img.fill(isDarkPalette() ? QColor(40, 40, 40) : Qt::white);
    QChart* c = chart();
    if (!c) return img;
    // Lay the chart out at a logical size near the on-screen one with the target's aspect,
    // render the (vector) scene scaled to the target, then restore the on-screen layout.
    // A hidden chart (a closed dock, the other tab) has a stale or tiny layout size: laying it out
    // that small and scaling up gave giant fonts and elided ("…") labels. Use a desktop-like
    // logical size then.
    QSizeF own = c->size();
    const bool usable = isVisible() && own.width() >= 400 && own.height() >= 250;
    QSizeF layoutSize = own;
    if (!usable) {
        const double lw = std::clamp(size.width() / 2.2, 420.0, 780.0);
        layoutSize = QSizeF(lw, lw * size.height() / std::max(1, size.width()));
    }
    double s = std::sqrt(double(size.width()) * size.height() /
                         (layoutSize.width() * layoutSize.height()));
    s = std::max(1.0, s);
    const QSizeF logical(size.width() / s, size.height() / s);
    const QRectF keepRect = sceneRect();
    if (layoutHook_) layoutHook_(logical);
    c->resize(logical);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    scene()->render(&p, QRectF(QPointF(0, 0), QSizeF(size)), QRectF(c->pos(), logical),
                    Qt::IgnoreAspectRatio);
    p.end();
    if (layoutHook_) layoutHook_(own);
    c->resize(own);
    setSceneRect(keepRect);
    return img;
}

void ChartView::resizeEvent(QResizeEvent* e) {
    if (layoutHook_ && chart()) layoutHook_(QSizeF(e->size()));
    QChartView::resizeEvent(e);
}

void ChartView::showMessage(const QString& text) {
    auto* c = new QChart;
    styleChart(c);
    c->setTitle(text);
    c->legend()->hide();
    QChart* old = chart();
    setChart(c);
    delete old;
}

}   // namespace gp::ui
