#pragma once
// Shared look of the Qt Charts panels: level colours, theme following the palette,
// log axes with readable decade ticks, and PNG rendering at any resolution.
#include <QColor>
#include <QImage>
#include <QString>
#include <QtCharts/QChartView>
#include <functional>

QT_BEGIN_NAMESPACE
class QLogValueAxis;
class QValueAxis;
class QXYSeries;
QT_END_NAMESPACE

namespace gp::ui {

bool isDarkPalette();   // false while a PrintStyle is alive
// Reports and exported images always use the light chart style, whatever the system palette:
// while an instance lives, isDarkPalette() is false (the caller rebuilds its charts).
class PrintStyle {
public:
    PrintStyle();
    ~PrintStyle();
    PrintStyle(const PrintStyle&) = delete;
    PrintStyle& operator=(const PrintStyle&) = delete;
    static bool active();
};
QColor levelColor(int level, int levels);   // level 0 = foreground, IMFs along a ramp
QColor datasetColor(int index);             // compare mode: A blue, B orange
void styleChart(QChart* chart);             // theme, margins, fonts
QLogValueAxis* makeLogAxis(const QString& title, double lo, double hi);
// Decade-aligned range covering [lo, hi] (both > 0).
std::pair<double, double> decadeRange(double lo, double hi);
void hideFromLegend(QChart* chart, QAbstractSeries* s);

// A chart view that can render itself into an image of any size.
class ChartView : public QChartView {
    Q_OBJECT
public:
    explicit ChartView(QWidget* parent = nullptr);
    QImage renderImage(QSize size);
    void showMessage(const QString& text);   // empty chart with a centred hint
    // Called with the chart's next size just before the chart is laid out at it (on screen and in
    // renderImage), e.g. to choose the tick spacing: Qt Charts does not lay the labels out again
    // when only the tick interval changes.
    void setLayoutHook(std::function<void(const QSizeF&)> hook) { layoutHook_ = std::move(hook); }

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    std::function<void(const QSizeF&)> layoutHook_;
};

}   // namespace gp::ui
