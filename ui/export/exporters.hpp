#pragma once
// File exports. Every writer goes through QSaveFile (or the core's atomic writer for HDF5):
// the target appears complete or not at all. Images are refused when blank.
#include <QImage>
#include <QString>

#include "gyroprint/common/progress.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

// Variance of the pixel luminance (0 = a uniform, i.e. blank, image).
double imageVariance(const QImage& img);

// Each returns an empty string on success, else the reason. `cancel` (may be null) is checked
// while writing and right before the commit: a cancelled write leaves no file ("cancelled").
QString writePng(const QImage& img, const QString& path, const CancelToken* cancel = nullptr);
QString writeTextFile(const QString& path, const QByteArray& content, const CancelToken* cancel = nullptr);

// CSV layouts (comma separated, one header row, numbers with 12 significant digits):
// AV matrix: "tau [s]", then one column per level "level k AV [(unit)^2]"; empty cell = none.
QByteArray avMatrixCsv(const Dataset& d);
// Coefficients: level, mean frequency, Q N B K R in IEEE units then SI units (+ sigmas).
QByteArray coefficientsCsv(const Dataset& d);
// Time series: "time [s]", level 0 (original), IMF 1..K, residue; in the recording unit.
// These two are hundreds of MB for long records: `cancel` is polled, empty result once cancelled.
QByteArray imfsCsv(const Dataset& d, const CancelToken* cancel = nullptr);
// Denoised signal = sum of levels >= from_level + residue: "time [s]", "denoised [unit]".
QByteArray denoisedCsv(const Dataset& d, int from_level, const CancelToken* cancel = nullptr);
// .h5/.hdf5 → HDF5 (Gyroprint layout), anything else → CSV.
QString writeDenoised(const Dataset& d, int from_level, const QString& path, const CancelToken* cancel = nullptr);

} // namespace gp::ui
