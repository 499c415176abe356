// The GUI's finish: application identity (desktop file name, icon, versions), the main layout
// at 1280x800, readable level ticks, the colour-bar title inside the 3D view, light print style.
#include <QDockWidget>
#include <QtTest>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/vtk_surface_format.hpp"
#endif
#include "app/app_identity.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"

using namespace gp;
using namespace gp::ui;

class TestGuiFinish : public QObject {
    Q_OBJECT
private slots:
    // Desktop integration: the reverse-DNS id of the .desktop file, and the hicolor icon set the
    // package installs, embedded pixel for pixel, on the application and the main window.
    void identity() {
        configureApplication();
        QCOMPARE(QGuiApplication::desktopFileName(), QStringLiteral("io.github.gyroprint.Gyroprint"));
        const QIcon icon = applicationIcon();
        for (int s : {16, 24, 32, 48, 64, 128, 256, 512}) {
            QVERIFY2(icon.availableSizes().contains(QSize(s, s)), qPrintable(QString::number(s)));
            const QImage packaged(QStringLiteral(GYROPRINT_DEMO_DIR "/../../packaging/icons/hicolor/%1x%1/apps/io.github.gyroprint.Gyroprint.png").arg(s));
            QVERIFY(!packaged.isNull());
            QCOMPARE(icon.pixmap(QSize(s, s)).toImage().convertToFormat(QImage::Format_ARGB32),
                     packaged.convertToFormat(QImage::Format_ARGB32));
        }
        QVERIFY(!QApplication::windowIcon().isNull());
        MainWindow::Options o;
        o.persist = false;
        MainWindow w(o);
        QVERIFY(!w.windowIcon().isNull());
        QCOMPARE(w.windowIcon().pixmap(QSize(48, 48)).toImage().convertToFormat(QImage::Format_ARGB32),
                 QImage(QStringLiteral(":/icons/gyroprint-48.png")).convertToFormat(QImage::Format_ARGB32));
        // The About box carries the same version text as --version.
        QVERIFY(MainWindow::aboutText().endsWith(versionText()));
        QVERIFY(versionText().contains(QStringLiteral("Qt %1").arg(QString::fromLatin1(qVersion()))));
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
