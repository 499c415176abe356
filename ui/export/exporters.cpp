#include "export/exporters.hpp"

#include <QFileInfo>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "gyroprint/io/recording_reader.hpp"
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
            sum += v; sum2 += v * v; ++n;
        }
    }
    if (n == 0) return 0;
    const double m = sum / n;
    return std::max(0.0, sum2 / n - m * m);
}

static bool cancelled(const CancelToken* c) { return c && c->cancelled(); }
static QString cancelledText() { return QObject::tr("cancelled"); }

// The commit (rename over the target) only happens when nobody cancelled.
static QString commitUnlessCancelled(QSaveFile& f, const QString& path, const CancelToken* cancel) {
    if (cancelled(cancel)) {
        f.cancelWriting();
        return cancelledText();
    }
    if (!f.commit()) return QObject::tr("cannot write %1: %2").arg(path, f.errorString());
    return {};
}

QString writePng(const QImage& img, const QString& path, const CancelToken* cancel) {
    if (img.isNull() || img.width() < 2 || img.height() < 2) return QObject::tr("nothing to export (empty image)");
    if (imageVariance(img) < 1e-6) return QObject::tr("refusing to write a blank image");
    if (cancelled(cancel)) return cancelledText();
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return QObject::tr("cannot write %1: %2").arg(path, f.errorString());
    if (!img.save(&f, "PNG")) {
        f.cancelWriting();
        return QObject::tr("cannot encode PNG %1").arg(path);
    }
    return commitUnlessCancelled(f, path, cancel);
}

QString writeTextFile(const QString& path, const QByteArray& content, const CancelToken* cancel) {
    if (cancelled(cancel)) return cancelledText();
    if (content.isEmpty()) return QObject::tr("nothing to export");
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return QObject::tr("cannot write %1: %2").arg(path, f.errorString());
    // In 4 MiB pieces: an IMF table of a long record is hundreds of MB, Cancel is seen between.
    constexpr qsizetype kChunk = qsizetype(4) << 20;
    for (qsizetype at = 0; at < content.size(); at += kChunk) {
        if (cancelled(cancel)) {
            f.cancelWriting();
            return cancelledText();
        }
        const qsizetype n = std::min(kChunk, content.size() - at);
        if (f.write(content.constData() + at, n) != n) {
            f.cancelWriting();
            return QObject::tr("cannot write %1: %2").arg(path, f.errorString());
        }
    }
    return commitUnlessCancelled(f, path, cancel);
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
    if (!d.result) return {};
    const auto& r = *d.result;
    QByteArray out = "tau [s]";
    const QByteArray u = unitText(r.unit);
    for (std::size_t l = 0; l < r.levels.size(); ++l) out += ",level " + QByteArray::number(qulonglong(l)) + " AV [(" + u + ")^2]";
    out += '\n';
    for (std::size_t t = 0; t < r.taus.size(); ++t) {
        out += num(r.taus[t]);
        for (std::size_t l = 0; l < r.levels.size(); ++l) out += ',' + num(r.avar(l, t));
        out += '\n';
    }
    return out;
}

static QByteArray asciiUnit(Term t, DisplayUnits u) {
    if (u == DisplayUnits::Ieee) {
        static const char* s[] = {"arcsec", "deg/sqrt(h)", "deg/h", "deg/h/sqrt(h)", "deg/h^2"};
        return s[int(t)];
    }
    static const char* s[] = {"rad", "rad/sqrt(s)", "rad/s", "rad/s/sqrt(s)", "rad/s^2"};
    return s[int(t)];
}

QByteArray coefficientsCsv(const Dataset& d) {
    if (!d.result) return {};
    const auto& r = *d.result;
    QByteArray out = "level,mean frequency [Hz]";
    for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si})
        for (int t = 0; t < kTermCount; ++t) {
            const QByteArray sym = termSymbol(Term(t)).toLatin1(), un = asciiUnit(Term(t), u);
            out += ',' + sym + " [" + un + "]," + sym + " sigma [" + un + "]";
        }
    out += ",recommended\n";
    for (std::size_t l = 0; l < r.levels.size(); ++l) {
        const auto& lv = r.levels[l];
        out += QByteArray::number(qulonglong(l)) + ',' + num(lv.mean_freq_hz);
        for (auto u : {DisplayUnits::Ieee, DisplayUnits::Si})
            for (int t = 0; t < kTermCount; ++t) {
                const auto& k = coefficient(lv.coefficients, Term(t));
                out += ',' + (k.value ? num(toDisplay(Term(t), *k.value, u)) : QByteArray());
                out += ',' + (k.sigma ? num(toDisplay(Term(t), *k.sigma, u)) : QByteArray());
            }
        out += int(l) == r.recommended_level ? ",yes\n" : ",\n";
    }
    return out;
}

static const std::vector<double>* originalSamples(const Dataset& d) {
    const int axis = d.analysed_axis >= 0 ? d.analysed_axis : d.axis;
    if (axis < 0 || axis >= int(d.recording.channels.size())) return nullptr;
    return &d.recording.channels[axis].samples;
}

QByteArray imfsCsv(const Dataset& d, const CancelToken* cancel) {
    if (!d.result) return {};
    const auto& r = *d.result;
    const auto* x = originalSamples(d);
    if (!x) return {};
    const QByteArray u = unitText(r.unit);
    QByteArray out = "time [s],level 0 original [" + u + "]";
    for (std::size_t k = 0; k < r.decomposition.imfs.size(); ++k)
        out += ",IMF " + QByteArray::number(qulonglong(k + 1)) + " [" + u + "]";
    const bool residue = r.decomposition.residue.size() == x->size();
    if (residue) out += ",residue [" + u + "]";
    out += '\n';
    const double dt = 1.0 / r.sample_rate_hz;
    out.reserve(qsizetype(x->size() * (r.decomposition.imfs.size() + 3) * 14));
    for (std::size_t i = 0; i < x->size(); ++i) {
        if (i % 8192 == 0 && cancelled(cancel)) return {};
        out += num(i * dt) + ',' + num((*x)[i]);
        for (const auto& imf : r.decomposition.imfs) out += ',' + (i < imf.size() ? num(imf[i]) : QByteArray());
        if (residue) out += ',' + num(r.decomposition.residue[i]);
        out += '\n';
    }
    return out;
}

QByteArray denoisedCsv(const Dataset& d, int from_level, const CancelToken* cancel) {
    if (!d.result) return {};
    const auto y = denoised_signal(*d.result, from_level);
    const double dt = 1.0 / d.result->sample_rate_hz;
    QByteArray out = "time [s],denoised from level " + QByteArray::number(from_level) + " [" + unitText(d.result->unit) + "]\n";
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (i % 8192 == 0 && cancelled(cancel)) return {};
        out += num(i * dt) + ',' + num(y[i]) + '\n';
    }
    return out;
}

QString writeDenoised(const Dataset& d, int from_level, const QString& path, const CancelToken* cancel) {
    if (!d.result) return QObject::tr("no analysis result");
    if (cancelled(cancel)) return cancelledText();
    const QString suffix = QFileInfo(path).suffix().toLower();
    try {
        if (suffix == QLatin1String("h5") || suffix == QLatin1String("hdf5")) {
            Recording rec;
            rec.source = d.path.toStdString();
            rec.label = d.recording.label + " denoised (levels >= " + std::to_string(from_level) + ")";
            rec.sample_rate_hz = d.result->sample_rate_hz;
            Channel ch;
            const int axis = d.analysed_axis >= 0 ? d.analysed_axis : d.axis;
            ch.name = axis < int(d.recording.channels.size()) ? d.recording.channels[axis].name : "rate";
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
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
}

} // namespace gp::ui
