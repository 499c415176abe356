#pragma once
// `gyroprint FILE --export KIND=PATH ...`: the GUI's own load, analysis and export path run
// without a person, so that what the window would write can be compared with gyroprint-cli.
#include <QStringList>

namespace gp::ui {

// The KIND names of --export: coefficients, av, imfs, denoised, fingerprint-png, report-pdf.
QStringList headlessExportKinds();

// Runs inside a QApplication. Exit code: 0 all written, 1 the file or an export failed,
// 2 a usage error (the reason on stderr in every case).
int runHeadlessExports(const QStringList& files, const QStringList& specs);

}   // namespace gp::ui
