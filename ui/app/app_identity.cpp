#include "app/app_identity.hpp"
#include "gyroprint/common/build_info.hpp"

#include <QApplication>
#include <QGuiApplication>
#include <QStringList>
#include <QtGlobal>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include <vtkVersion.h>
#endif

// Q_INIT_RESOURCE must be used outside any namespace; the resources live in the static
// gyroprint_ui library, so they are registered explicitly.
static void initIconResources() { Q_INIT_RESOURCE(gyroprint_icons); }

namespace gp::ui {

QIcon applicationIcon() {
    initIconResources();
    QIcon icon;
    for (int s : {16, 24, 32, 48, 64, 128, 256, 512})
        icon.addFile(QStringLiteral(":/icons/gyroprint-%1.png").arg(s), QSize(s, s));
    return icon;
}

void configureApplication() {
    QCoreApplication::setOrganizationName(QStringLiteral("Gyroprint"));
    QCoreApplication::setApplicationName(QStringLiteral("gyroprint"));
    QCoreApplication::setApplicationVersion(QStringLiteral(GYROPRINT_VERSION));
    QGuiApplication::setDesktopFileName(QString::fromLatin1(kDesktopId));
    QGuiApplication::setWindowIcon(applicationIcon());
}

QString versionText() {
    QStringList lines;
    lines << QStringLiteral("Gyroprint %1 (commit %2)")
                 .arg(QString::fromUtf8(gp::version().data(), qsizetype(gp::version().size())),
                      QStringLiteral(GYROPRINT_GIT_COMMIT));
    lines << QStringLiteral("Qt %1").arg(QString::fromLatin1(qVersion()));
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    lines << QStringLiteral("VTK %1").arg(QString::fromLatin1(vtkVersion::GetVTKVersion()));
#endif
    for (const auto& lib : gp::core_library_versions())
        lines << QStringLiteral("%1 %2").arg(QString::fromStdString(lib.name),
                                             QString::fromStdString(lib.version));
    return lines.join(QLatin1Char('\n'));
}

}   // namespace gp::ui
