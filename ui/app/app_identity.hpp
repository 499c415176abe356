#pragma once
// Who the program is: application and desktop-file names, the window icon (embedded PNG set of
// packaging/icons/hicolor) and the version text shared by `gyroprint --version` and the About box.
#include <QIcon>
#include <QString>

namespace gp::ui {

// The reverse-DNS id used by the .desktop file, the AppStream metainfo and the icons.
inline constexpr const char* kDesktopId = "io.github.gyroprint.Gyroprint";

// Organisation/application name and version, desktop file name, window icon. Call once after the
// QApplication exists (guiMain does; tests call it too).
void configureApplication();

// The embedded icon in every hicolor size (16 ... 512 px).
QIcon applicationIcon();

// "Gyroprint 0.1.0 (commit abc1234)", then "Qt 6.4.2", "VTK 9.1.0" (runtime versions) and one
// "NAME VERSION" line per core library (gp::core_library_versions(): Eigen, HDF5, oneTBB,
// nlohmann_json, SQLite, zstd, lz4, compiler).
QString versionText();

}   // namespace gp::ui
