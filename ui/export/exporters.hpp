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
QString writeTextFile(const QString& path, const QByteArray& content,
                      const CancelToken* cancel = nullptr);

// The tables of gyroprint-cli emdav, byte for byte (the core's writers, docs/cli.md):
// av.csv "level,tau_s,m,n,avar,adev" and coefficients.csv "level,mean_freq_hz,Q_arcsec,...".
QByteArray avMatrixCsv(const Dataset& d);
QByteArray coefficientsCsv(const Dataset& d);
// imfs.csv "imf1..imfK,residue", one row per sample (the core's writer, atomic, cancellable).
QString writeImfsCsv(const Dataset& d, const QString& path, const CancelToken* cancel = nullptr);
// Denoised signal = sum of levels >= from_level + residue: "time [s]", "denoised [unit]".
QByteArray denoisedCsv(const Dataset& d, int from_level, const CancelToken* cancel = nullptr);
// .h5/.hdf5 → HDF5 (Gyroprint layout), anything else → CSV.
QString writeDenoised(const Dataset& d, int from_level, const QString& path,
                      const CancelToken* cancel = nullptr);

}   // namespace gp::ui
