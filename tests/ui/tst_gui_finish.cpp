// The GUI's finish: application identity (desktop file name, icon, versions), the main layout
// at 1280x800, readable level ticks, the colour-bar title inside the 3D view, light print style.
#include <QDockWidget>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QTemporaryDir>
#include <QtCharts/QChart>
#include <QtCharts/QValueAxis>
#include <QtTest>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/vtk_surface_format.hpp"
#endif
#include "app/app_identity.hpp"
#include "charts/adev_chart.hpp"
#include "charts/chart_style.hpp"
#include "charts/coefficient_charts.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;
using namespace gp::ui::test;

namespace {

// Every text item of a chart view's scene (axis labels, titles).
QStringList sceneTexts(QGraphicsView* v) {
    QStringList out;
    for (QGraphicsItem* it : v->scene()->items()) {
        if (!it->isVisible()) continue;
        if (auto* t = dynamic_cast<QGraphicsTextItem*>(it))
            out << t->toPlainText();
        else if (auto* st = dynamic_cast<QGraphicsSimpleTextItem*>(it))
            out << st->text();
    }
    return out;
}

double meanLightness(const QImage& img) {
    if (img.isNull()) return -1;
    double sum = 0;
    long n = 0;
    for (int y = 0; y < img.height(); y += 2)
        for (int x = 0; x < img.width(); x += 2, ++n) sum += QColor(img.pixel(x, y)).lightness();
    return n ? sum / n : -1;
}

}   // namespace

class TestGuiFinish : public QObject {
    Q_OBJECT
private slots:
    // Desktop integration: the reverse-DNS id of the .desktop file, and the hicolor icon set the
    // package installs, embedded pixel for pixel, on the application and the main window.
    void identity() {
        configureApplication();
        QCOMPARE(QGuiApplication::desktopFileName(),
                 QStringLiteral("io.github.gyroprint.Gyroprint"));
        const QIcon icon = applicationIcon();
        for (int s : {16, 24, 32, 48, 64, 128, 256, 512}) {
            QVERIFY2(icon.availableSizes().contains(QSize(s, s)), qPrintable(QString::number(s)));
            const QImage packaged(
                QStringLiteral(
                    GYROPRINT_DEMO_DIR
                    "/../../packaging/icons/hicolor/%1x%1/apps/io.github.gyroprint.Gyroprint.png")
                    .arg(s));
            QVERIFY(!packaged.isNull());
            QCOMPARE(icon.pixmap(QSize(s, s)).toImage().convertToFormat(QImage::Format_ARGB32),
                     packaged.convertToFormat(QImage::Format_ARGB32));
        }
        QVERIFY(!QApplication::windowIcon().isNull());
        MainWindow::Options o;
        o.persist = false;
        MainWindow w(o);
        QVERIFY(!w.windowIcon().isNull());
        QCOMPARE(
            w.windowIcon().pixmap(QSize(48, 48)).toImage().convertToFormat(QImage::Format_ARGB32),
            QImage(QStringLiteral(":/icons/gyroprint-48.png"))
                .convertToFormat(QImage::Format_ARGB32));
        // The About box carries the same version text as --version.
        QVERIFY(MainWindow::aboutText().endsWith(versionText()));
        QVERIFY(
            versionText().contains(QStringLiteral("Qt %1").arg(QString::fromLatin1(qVersion()))));
        QVERIFY(versionText().contains(QStringLiteral("\nHDF5 1.")));
    }

    // With every panel open the default layout fits 1280x800: the window does not grow past the
    // size it was given, and each panel keeps a usable size.
    void layoutFits1280x800() {
        MainWindow w(testOptions());
        QVERIFY(showWithFog(w, QSize(1280, 800)));
        QTest::qWait(200);
        QVERIFY2(w.minimumSizeHint().width() <= 1280,
                 qPrintable(QString::number(w.minimumSizeHint().width())));
        QVERIFY2(w.minimumSizeHint().height() <= 800,
                 qPrintable(QString::number(w.minimumSizeHint().height())));
        QCOMPARE(w.size(), QSize(1280, 800));
        for (auto* d : w.findChildren<QDockWidget*>()) {
            if (d->isHidden() || d->visibleRegion().isEmpty()) continue;   // a tab behind another
            const QRect g(d->mapTo(&w, QPoint(0, 0)), d->size());
            QVERIFY2(w.rect().contains(g), qPrintable(d->objectName()));
        }
        QVERIFY(w.fingerprint()->width() >= 420);
        QVERIFY(w.adevChart()->width() >= 300);
    }
    // The level ticks of the per-level coefficient charts are never elided ("...") at the
    // window sizes people use, on screen and in the exported PNG.
    void levelTicksNotElided_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1280x800") << QSize(1280, 800);
        QTest::newRow("1400x900") << QSize(1400, 900);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }
    void levelTicksNotElided() {
        QFETCH(QSize, size);
        MainWindow w(testOptions());
        QVERIFY(showWithFog(w, size));
        QTest::qWait(300);
        QVERIFY(w.datasets()->all().front()->result->levels.size() >= 10);
        for (int i = 0; i < 4; ++i) {
            ChartView* v = w.coefficientCharts()->view(i);
            const QStringList texts = sceneTexts(v);
            QVERIFY2(texts.contains(QStringLiteral("0")), qPrintable(texts.join(QLatin1Char('|'))));
            for (const auto& t : texts)
                QVERIFY2(!t.contains(QStringLiteral("...")) && !t.contains(QChar(0x2026)),
                         qPrintable(QStringLiteral("chart %1 at %2x%3: '%4'")
                                        .arg(i)
                                        .arg(size.width())
                                        .arg(size.height())
                                        .arg(t)));
        }
    }
    // The tick step rule itself: every label fits between its ticks.
    void levelTickStepRule() {
        QFont f;
        f.setPixelSize(11);
        const double w2 =
            QFontMetricsF(f).horizontalAdvance(QStringLiteral("12")) + QFontMetricsF(f).height();
        QCOMPARE(levelTickStep(13, 13 * w2 + 1, f), 1.0);
        QCOMPARE(levelTickStep(13, 13 * w2 - 1, f), 2.0);
        QCOMPARE(levelTickStep(13, 13 * w2 / 2 - 1, f), 5.0);
        QCOMPARE(levelTickStep(13, 1e9, f), 1.0);
    }
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    // The colour-bar title stays inside the 3D view at the widths the view gets in small windows
    // (clipped text would touch the right edge: light text pixels in the last columns).
    void colourBarTitleInside_data() {
        QTest::addColumn<int>("width");
        for (int wd : {300, 360, 420, 520, 800})
            QTest::newRow(qPrintable(QString::number(wd))) << wd;
    }
    void colourBarTitleInside() {
        QFETCH(int, width);
        MainWindow w(testOptions());
        QVERIFY(showWithFog(w, QSize(1280, 800)));
        const QImage img =
            w.fingerprint()->renderImage(QSize(width, 420)).convertToFormat(QImage::Format_RGB32);
        QVERIFY(!img.isNull());
        int light = 0;
        for (int y = 0; y < img.height() / 2; ++y)
            for (int x = img.width() - 4; x < img.width(); ++x)
                if (QColor(img.pixel(x, y)).lightness() > 140) ++light;
        QVERIFY2(light == 0,
                 qPrintable(QStringLiteral("%1 light pixels at the right edge").arg(light)));
        // ... and the bar is still there: its yellow top end lies in the right fifth of the view.
        int yellow = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = img.width() * 4 / 5; x < img.width(); ++x) {
                const QColor c(img.pixel(x, y));
                if (c.red() > 200 && c.green() > 200 && c.blue() < 90) ++yellow;
            }
        QVERIFY(yellow > 20);
    }
#endif
    // Reports and exported charts use the light print style even on a dark palette; the screen
    // keeps its dark charts.
    void reportsUseLightStyle() {
        const QPalette keep = QApplication::palette();
        QPalette dark;
        dark.setColor(QPalette::Window, QColor(45, 45, 48));
        dark.setColor(QPalette::WindowText, QColor(230, 230, 230));
        dark.setColor(QPalette::Base, QColor(30, 30, 32));
        dark.setColor(QPalette::Text, QColor(230, 230, 230));
        QApplication::setPalette(dark);
        QVERIFY(isDarkPalette());
        MainWindow w(testOptions());
        QVERIFY(showWithFog(w, QSize(1400, 900)));
        QTest::qWait(200);
        QCOMPARE(w.adevChart()->chart()->theme(), QChart::ChartThemeDark);
        // Chart PNG export: a light background.
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("adev.png"));
        QCOMPARE(w.exportChartPng(MainWindow::Chart::Adev, png, QSize(800, 500)), QString());
        QVERIFY(meanLightness(QImage(png)) > 200);
        const QString coeffPng = dir.filePath(QStringLiteral("coeff.png"));
        QCOMPARE(w.exportChartPng(MainWindow::Chart::Coefficients, coeffPng, QSize(800, 500)),
                 QString());
        QVERIFY(meanLightness(QImage(coeffPng)) > 200);
        // PDF report pages (rendered by the same code): page 2 is the coefficient charts and tables,
        // all light; page 1's ADEV chart (lower half) is light as well.
        const QImage p2 = w.reportPreview(1, 1000);
        QVERIFY(!p2.isNull());
        QVERIFY(meanLightness(p2) > 220);
        const QImage p1 = w.reportPreview(0, 1000);
        QVERIFY(meanLightness(p1.copy(0, p1.height() * 2 / 3, p1.width(), p1.height() / 4)) > 200);
        // The one-page PNG report: its ADEV chart (right half of the picture band) is light.
        const QImage rep = w.composeReport(QSize(2000, 1414));
        QVERIFY(meanLightness(rep.copy(1040, 200, 900, 600)) > 200);
        // The screen is dark again.
        QCOMPARE(w.adevChart()->chart()->theme(), QChart::ChartThemeDark);
        QCOMPARE(w.coefficientCharts()->view(0)->chart()->theme(), QChart::ChartThemeDark);
        QApplication::setPalette(keep);
    }
};

int main(int argc, char** argv) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    installDefaultSurfaceFormat();
#endif
    QApplication app(argc, argv);
    TestGuiFinish t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_gui_finish.moc"
