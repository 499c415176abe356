// Qt Test for gp::ui::FingerprintView (VTK fingerprint surface). Needs a real X display with GLX
// (the suite's script starts Xvfb and sets DISPLAY); renders are saved to /tmp/fingerprint_*.png.
#include "fingerprint/fingerprint_data.hpp"
#include "fingerprint/fingerprint_view.hpp"
#include "fingerprint/vtk_surface_format.hpp"

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <limits>
#include <set>

using gp::ui::FingerprintData;
using gp::ui::FingerprintView;

namespace {

constexpr int kLevels = 12;
constexpr int kTaus = 20;

// White-noise-like fingerprint: slope -1 in log-log, decreasing with level; each IMF (level >= 1)
// has a zero-slope hump whose position moves to longer tau with the level (the ridge); the
// longest taus of the top levels are missing (NaN), as when too few clusters remain.
FingerprintData synthetic(bool diverging = false) {
    FingerprintData d;
    d.levels = kLevels;
    d.title = QString::fromUtf8("FOG demo — x");
    d.unit = QString::fromUtf8("(deg/h)²");
    d.diverging = diverging;
    for (int i = 0; i < kTaus; ++i) d.log10_tau.push_back(-2.0 + 5.0 * i / (kTaus - 1));
    for (int l = 0; l < kLevels; ++l)
        for (int i = 0; i < kTaus; ++i) {
            const double lt = d.log10_tau[static_cast<std::size_t>(i)];
            double v;
            if (l == 0) {
                v = std::log10(std::pow(10.0, -lt) + std::pow(10.0, -2.2));
            } else {
                const double p = -1.7 + 0.38 * l;
                v = -0.35 * l - std::log10(std::pow(10.0, -(lt - p)) + std::pow(10.0, lt - p));
            }
            if (diverging) v = 0.6 * std::sin(0.9 * lt + 0.5 * l) * std::exp(-0.05 * l);
            if (l >= 9 && i >= kTaus - 2) v = std::numeric_limits<double>::quiet_NaN();
            d.log10_avar.push_back(v);
        }
    if (!diverging)
        for (int l = 1; l < kLevels; ++l) d.ridge.emplace_back(l, -1.7 + 0.38 * l);
    if (diverging) d.title = QString::fromUtf8("FOG vs MEMS — x (difference)");
    return d;
}

double variance(const QImage& im) {
    double s = 0, s2 = 0;
    long n = 0;
    for (int y = 0; y < im.height(); y += 2)
        for (int x = 0; x < im.width(); x += 2) {
            const double g = qGray(im.pixel(x, y));
            s += g;
            s2 += g * g;
            ++n;
        }
    const double m = s / n;
    return s2 / n - m * m;
}

bool near(QRgb a, const QColor& b, int tol) {
    return std::abs(qRed(a) - b.red()) <= tol && std::abs(qGreen(a) - b.green()) <= tol &&
           std::abs(qBlue(a) - b.blue()) <= tol;
}

// Number of pixels that differ noticeably between two images of the same size.
long differingPixels(const QImage& a, const QImage& b) {
    long n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
                    std::abs(qBlue(p) - qBlue(q)) >
                30)
                ++n;
        }
    return n;
}

}   // namespace

class TstFingerprintView : public QObject {
    Q_OBJECT

    const QSize kSize{900, 600};

private slots:
    void initTestCase() {
        QVERIFY2(!qEnvironmentVariableIsEmpty("DISPLAY"), "needs an X display (Xvfb)");
    }

    void emptyStateIsNotBlank() {
        FingerprintView v;
        QVERIFY(!v.hasData());
        const QImage im = v.renderToImage(kSize);
        im.save("/tmp/fingerprint_empty.png");
        QCOMPARE(im.size(), kSize);
        QVERIFY(variance(im) > 1.0);   // gradient + "No analysis yet"
        const auto r = v.dataRange();
        QVERIFY(std::isnan(r.first) && std::isnan(r.second));
    }

    void rendersSurface() {
        FingerprintView v;
        v.resize(kSize);
        v.setData(synthetic());
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        const QImage im = v.renderToImage(kSize);
        QVERIFY(im.save("/tmp/fingerprint_iso.png"));
        QCOMPARE(im.size(), kSize);
        QVERIFY2(variance(im) > 100.0, qPrintable(QString::number(variance(im))));

        // The surface: many pixels away from the background, spanning several hues of viridis.
        const auto [bottom, top] = v.background();
        long fg = 0, total = 0;
        std::set<int> hues;
        for (int y = 0; y < im.height(); y += 2)
            for (int x = 0; x < im.width(); x += 2) {
                ++total;
                const QColor c = QColor::fromRgb(im.pixel(x, y));
                const double t = static_cast<double>(y) / (im.height() - 1);
                const QColor bg = QColor::fromRgbF(top.redF() * (1 - t) + bottom.redF() * t,
                                                   top.greenF() * (1 - t) + bottom.greenF() * t,
                                                   top.blueF() * (1 - t) + bottom.blueF() * t);
                if (near(im.pixel(x, y), bg, 12)) continue;
                ++fg;
                if (c.hsvSaturation() > 90 && c.value() > 60 && c.hsvHue() >= 0)
                    hues.insert(c.hsvHue() / 20);
            }
        const double frac = static_cast<double>(fg) / total;
        QVERIFY2(frac > 0.08, qPrintable(QString("foreground fraction %1").arg(frac)));
        QVERIFY2(hues.size() >= 4, qPrintable(QString("hue bins %1").arg(hues.size())));

        // The on-screen path (QOpenGLWidget FBO) is not black either.
        QTRY_VERIFY_WITH_TIMEOUT(variance(v.grabFramebuffer()) > 100.0, 5000);
        v.grabFramebuffer().save("/tmp/fingerprint_onscreen.png");

        const auto r = v.dataRange();
        QVERIFY(r.first < r.second);
        QVERIFY(std::isfinite(r.first) && std::isfinite(r.second));
    }

    void backgroundCornersMatch() {
        FingerprintView v;
        v.setData(synthetic());
        const QColor solid(30, 60, 90);
        v.setBackground(solid, solid);
        QImage im = v.renderToImage(kSize);
        for (const QPoint p :
             {QPoint(0, 0), QPoint(kSize.width() - 1, 0), QPoint(0, kSize.height() - 1),
              QPoint(kSize.width() - 1, kSize.height() - 1)})
            QVERIFY2(near(im.pixel(p), solid, 2), qPrintable(QString("corner %1,%2 = %3")
                                                                 .arg(p.x())
                                                                 .arg(p.y())
                                                                 .arg(QColor(im.pixel(p)).name())));
        const QColor bottom(16, 20, 27), top(60, 70, 85);
        v.setBackground(bottom, top);
        im = v.renderToImage(kSize);
        QVERIFY(near(im.pixel(0, 0), top, 3));
        QVERIFY(near(im.pixel(0, kSize.height() - 1), bottom, 3));
    }

    void axesArePresent() {
        FingerprintView v;
        v.setData(synthetic());
        QVERIFY(v.axesVisible());
        const QImage on = v.renderToImage(kSize);
        v.setAxesVisible(false);
        const QImage off = v.renderToImage(kSize);
        off.save("/tmp/fingerprint_noaxes.png");
        const long diff = differingPixels(on, off);
        QVERIFY2(diff > 2000, qPrintable(QString::number(diff)));
    }

    void highlightChangesImage() {
        FingerprintView v;
        v.setData(synthetic());
        const QImage plain = v.renderToImage(kSize);
        v.setHighlightedLevel(5);
        QCOMPARE(v.highlightedLevel(), 5);
        const QImage hl = v.renderToImage(kSize);
        hl.save("/tmp/fingerprint_highlight.png");
        QVERIFY(differingPixels(plain, hl) > 500);
        // The highlight colour (magenta) is present.
        long magenta = 0;
        for (int y = 0; y < hl.height(); ++y)
            for (int x = 0; x < hl.width(); ++x) {
                const QColor c = QColor::fromRgb(hl.pixel(x, y));
                if (c.hsvHue() >= 290 && c.hsvHue() <= 330 && c.hsvSaturation() > 150 &&
                    c.value() > 150)
                    ++magenta;
            }
        QVERIFY2(magenta > 300, qPrintable(QString::number(magenta)));
        v.setHighlightedLevel(-1);
        QCOMPARE(v.highlightedLevel(), -1);
        QCOMPARE(differingPixels(plain, v.renderToImage(kSize)), 0L);
    }

    // On screen, a highlight replaces the tube alone: no rebuild, the camera stays, and taking
    // it away again gives back the very same frame.
    void highlightOnScreenInPlace() {
        FingerprintView v;
        v.resize(kSize);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setData(synthetic());
        QTest::qWait(100);
        const QImage plain = v.grabFramebuffer();
        const int builds = v.sceneBuilds();
        v.setHighlightedLevel(5);
        QTest::qWait(50);
        const QImage hl = v.grabFramebuffer();
        QCOMPARE(v.sceneBuilds(), builds);
        QVERIFY(differingPixels(plain, hl) > 500);
        v.setHighlightedLevel(3);
        v.setHighlightedLevel(-1);
        QTest::qWait(50);
        QCOMPARE(v.sceneBuilds(), builds);
        QCOMPARE(differingPixels(plain, v.grabFramebuffer()), 0L);
        // The colour range and the background are updated in place as well.
        const auto r = v.dataRange();
        v.setColorRange(r.first - 5.0, r.second + 5.0);
        QTest::qWait(50);
        QVERIFY(differingPixels(plain, v.grabFramebuffer()) > 2000);
        v.setColorRange(r.first, r.second);
        v.setBackground(Qt::white, Qt::white);
        QTest::qWait(50);
        QCOMPARE(v.sceneBuilds(), builds);
        QCOMPARE(QColor(v.grabFramebuffer().pixel(2, 2)), QColor(Qt::white));
    }

    void colorRangeIsShared() {
        FingerprintView v;
        v.setData(synthetic());
        const QImage a = v.renderToImage(kSize);
        const auto r = v.dataRange();
        v.setColorRange(r.first - 5.0, r.second + 5.0);
        QCOMPARE(v.colorRange().first, r.first - 5.0);
        const QImage b = v.renderToImage(kSize);
        b.save("/tmp/fingerprint_wide_range.png");
        QVERIFY(differingPixels(a, b) > 2000);
    }

    void divergingRenders() {
        FingerprintView v;
        v.setData(synthetic(true));
        const auto cr = v.colorRange();
        QVERIFY(std::abs(cr.first + cr.second) < 1e-12);   // centred on 0
        const QImage im = v.renderToImage(kSize);
        im.save("/tmp/fingerprint_diverging.png");
        QVERIFY(variance(im) > 100.0);
        long blue = 0, red = 0;
        for (int y = 0; y < im.height(); ++y)
            for (int x = 0; x < im.width(); ++x) {
                const QColor c = QColor::fromRgb(im.pixel(x, y));
                if (c.hsvSaturation() < 90 || c.value() < 80) continue;
                if (c.hsvHue() >= 190 && c.hsvHue() <= 230) ++blue;
                if (c.hsvHue() <= 15 || c.hsvHue() >= 345) ++red;
            }
        QVERIFY2(blue > 500 && red > 500, qPrintable(QString("blue %1 red %2").arg(blue).arg(red)));
    }

    void presetsDiffer() {
        FingerprintView v;
        v.setData(synthetic());
        v.setPreset(FingerprintView::Preset::Iso);
        const QImage iso = v.renderToImage(kSize);
        v.setPreset(FingerprintView::Preset::Top);
        const QImage top = v.renderToImage(kSize);
        top.save("/tmp/fingerprint_top.png");
        v.setPreset(FingerprintView::Preset::Side);
        const QImage side = v.renderToImage(kSize);
        side.save("/tmp/fingerprint_side.png");
        QVERIFY(differingPixels(iso, top) > 10000);
        QVERIFY(differingPixels(top, side) > 10000);
        QVERIFY(variance(top) > 100.0 && variance(side) > 100.0);
        v.resetCamera();
        QCOMPARE(differingPixels(iso, v.renderToImage(kSize)), 0L);
    }

    void linkedCamerasFollow() {
        FingerprintView a, b;
        a.setData(synthetic());
        b.setData(synthetic());
        a.linkCamera(&b);
        const QImage before = b.renderToImage(kSize);
        a.setPreset(FingerprintView::Preset::Top);
        const QImage after = b.renderToImage(kSize);
        QVERIFY(differingPixels(before, after) > 10000);
        b.setPreset(FingerprintView::Preset::Iso);   // and back the other way
        QCOMPARE(differingPixels(a.renderToImage(kSize), before), 0L);
    }

    void pickAndHover() {
        FingerprintView v;
        v.resize(kSize);
        v.setData(synthetic());
        v.setPreset(FingerprintView::Preset::Top);   // the surface covers the middle of the view
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QTest::qWait(200);
        QSignalSpy picked(&v, &FingerprintView::levelPicked);
        QSignalSpy hovered(&v, &FingerprintView::pointHovered);
        const QPoint c(v.width() * 2 / 5, v.height() / 2);
        QMouseEvent move(QEvent::MouseMove, QPointF(c), QPointF(v.mapToGlobal(c)), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&v, &move);
        QTest::mouseClick(&v, Qt::LeftButton, Qt::NoModifier, c);
        QTRY_VERIFY_WITH_TIMEOUT(!picked.isEmpty(), 2000);
        const int level = picked.first().first().toInt();
        QVERIFY(level >= 0 && level < kLevels);
        QVERIFY(!hovered.isEmpty());
        const auto args = hovered.last();
        QVERIFY(args.at(0).toInt() >= 0 && args.at(0).toInt() < kLevels);
        QVERIFY(args.at(1).toDouble() > 0.0);
        QVERIFY(args.at(2).toDouble() > 0.0);
        v.setHighlightedLevel(level);
        v.renderToImage(QSize(1600, 1000)).save("/tmp/fingerprint_export_1600.png");
    }

    void clearGoesBackToEmpty() {
        FingerprintView v;
        v.setData(synthetic());
        v.clear();
        QVERIFY(!v.hasData());
        QVERIFY(variance(v.renderToImage(kSize)) > 1.0);
    }
};

int main(int argc, char** argv) {
    gp::ui::installDefaultSurfaceFormat();   // before the QApplication exists
    QApplication app(argc, argv);
    TstFingerprintView t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_fingerprint_view.moc"
