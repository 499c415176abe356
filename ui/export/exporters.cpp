#include "export/exporters.hpp"

#include <QFileInfo>
#include <QBuffer>
#include <algorithm>
#include <cmath>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/io/atomic_write.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "session/display_units.hpp"

namespace gp::ui {

double imageVariance(const QImage& img) {
    if (img.isNull()) return 0;
    const QImage im = img.convertToFormat(QImage::Format_ARGB32);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    const int step = std::max(1, std::min(im.width(), im.height()) / 400);
    for (int y = 0; y < im.height(); y += step) {
        const QRgb* line = reinterpret_cast<const QRgb*>(im.constScanLine(y));
        for (int x = 0; x < im.width(); x += step) {
            const double v = qGray(line[x]);
            sum += v;
            sum2 += v * v;
            ++n;
        }
    }
    if (n == 0) return 0;
    const double m = sum / n;
    return std::max(0.0, sum2 / n - m * m);
}

static bool cancelled(const CancelToken* c) { return c && c->cancelled(); }
static QString cancelledText() { return QObject::tr("cancelled"); }

QString writeTextFile(const QString& path, const QByteArray& content, const CancelToken* cancel) {
    if (cancelled(cancel)) return cancelledText();
    if (content.isEmpty()) return QObject::tr("nothing to export");
    try {
        // The core's atomic write (temporary file, flushed, renamed over the target only once
        // everything is written). In 4 MiB pieces: an IMF table of a long record is hundreds of
        // MB, and a cancel seen between two pieces leaves the target untouched.
        write_file_atomically(path.toStdString(), [&](std::ostream& os) {
            constexpr qsizetype kChunk = qsizetype(4) << 20;
            for (qsizetype at = 0; at < content.size(); at += kChunk) {
                if (cancelled(cancel)) throw Cancelled();
                os.write(content.constData() + at, std::min(kChunk, content.size() - at));
            }
            if (cancelled(cancel)) throw Cancelled();
        });
    } catch (const Cancelled&) {
        return cancelledText();
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString writePng(const QImage& img, const QString& path, const CancelToken* cancel) {
    if (img.isNull() || img.width() < 2 || img.height() < 2)
        return QObject::tr("nothing to export (empty image)");
    if (imageVariance(img) < 1e-6) return QObject::tr("refusing to write a blank image");
    if (cancelled(cancel)) return cancelledText();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!img.save(&buffer, "PNG")) return QObject::tr("cannot encode PNG %1").arg(path);
    return writeTextFile(path, png, cancel);
}

static QByteArray num(double v) {
    if (!std::isfinite(v)) return {};
    return QByteArray::number(v, 'g', 12);
}

static QByteArray unitText(RateUnit u) {
    auto s = unit_name(u);
    return QByteArray(s.data(), qsizetype(s.size()));
}

QByteArray avMatrixCsv(const Dataset& d) {
    return d.result ? QByteArray::fromStdString(av_matrix_csv(*d.result)) : QByteArray();
}

QByteArray coefficientsCsv(const Dataset& d) {
    return d.result ? QByteArray::fromStdString(level_coefficients_csv(*d.result)) : QByteArray();
}

QString writeImfsCsv(const Dataset& d, const QString& path, const CancelToken* cancel) {
    if (!d.result) return QObject::tr("no analysis result");
    if (d.result->decomposition.imfs.empty() && d.result->decomposition.residue.empty())
        return QObject::tr("the analysis kept no IMFs");
    Progress progress;
    progress.cancel = cancel;
    try {
        write_imfs_csv(path.toStdString(), d.result->decomposition, &progress);
    } catch (const Cancelled&) { return cancelledText(); } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

QByteArray denoisedCsv(const Dataset& d, int from_level, const CancelToken* cancel) {
    if (!d.result) return {};
    const auto y = denoised_signal(*d.result, from_level);
    const double dt = 1.0 / d.result->sample_rate_hz;
    QByteArray out = "time [s],denoised from level " + QByteArray::number(from_level) + " [" +
                     unitText(d.result->unit) + "]\n";
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (i % 8192 == 0 && cancelled(cancel)) return {};
        out += num(i * dt) + ',' + num(y[i]) + '\n';
    }
    return out;
}

QString writeDenoised(const Dataset& d, int from_level, const QString& path,
                      const CancelToken* cancel) {
    if (!d.result) return QObject::tr("no analysis result");
    if (cancelled(cancel)) return cancelledText();
    const QString suffix = QFileInfo(path).suffix().toLower();
    try {
        if (suffix == QLatin1String("h5") || suffix == QLatin1String("hdf5")) {
            Recording rec;
            rec.source = d.path.toStdString();
            rec.label =
                d.recording.label + " denoised (levels >= " + std::to_string(from_level) + ")";
            rec.sample_rate_hz = d.result->sample_rate_hz;
            Channel ch;
            const int axis = d.analysed_axis >= 0 ? d.analysed_axis : d.axis;
            ch.name =
                axis < int(d.recording.channels.size()) ? d.recording.channels[axis].name : "rate";
            ch.unit = d.result->unit;
            ch.samples = denoised_signal(*d.result, from_level);
            if (ch.samples.empty()) return QObject::tr("the denoised signal is empty");
            rec.channels.push_back(std::move(ch));
            // The HDF5 writer commits by itself (write-then-rename): the last chance to stop.
            if (cancelled(cancel)) return cancelledText();
            write_hdf5_recording(path.toStdString(), rec);
            return {};
        }
        const QByteArray csv = denoisedCsv(d, from_level, cancel);
        if (cancelled(cancel)) return cancelledText();
        return writeTextFile(path, csv, cancel);
    } catch (const std::exception& e) { return QString::fromUtf8(e.what()); }
}

}   // namespace gp::ui
