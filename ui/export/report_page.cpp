#include "export/report_page.hpp"

#include <QFileInfo>
#include <QPainter>
#include <algorithm>

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "session/display_units.hpp"

namespace gp::ui {

QSize reportFingerprintSize(QSize page) {
    const double W = page.width(), H = page.height();
    const double m = W * 0.02;
    return QSize(int((W - 3 * m) * 0.5), int(H * 0.5));
}

QImage composeReportPage(const DatasetPtr& d, DisplayUnits u, QSize size, const QFont& font,
                         FingerprintPane* fp, AdevChart* adev, const QImage* fingerprint) {
    QImage img(size, QImage::Format_ARGB32);
    img.fill(Qt::white);
    if (!d || !d->result) return img;
    const auto& r = *d->result;
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    const double W = size.width(), H = size.height();
    const double m = W * 0.02;
    QFont title = font;
    title.setPixelSize(int(H * 0.03));
    title.setBold(true);
    p.setFont(title);
    p.setPen(Qt::black);
    p.drawText(QRectF(m, m * 0.5, W - 2 * m, H * 0.045), Qt::AlignLeft | Qt::AlignVCenter,
               QObject::tr("Gyroprint report — %1").arg(d->label()));
    QFont body = font;
    body.setPixelSize(int(H * 0.0135));
    p.setFont(body);
    const QString info =
        QObject::tr(
            "File: %1    Sensor: %2    Axis: %3\nRate: %4 Hz    Duration: %5 s    Samples: %6\n"
            "Analysis: %7    Levels: %8    Recommended denoising level: %9 (%10)    Run time: %11 "
            "s")
            .arg(QFileInfo(d->path).fileName(), QString::fromStdString(d->recording.label),
                 d->analysed_axis >= 0 && d->analysed_axis < int(d->recording.channels.size())
                     ? QString::fromStdString(d->recording.channels[d->analysed_axis].name)
                     : QString())
            .arg(d->recording.sample_rate_hz)
            .arg(d->recording.duration_s(), 0, 'f', 1)
            .arg(d->recording.samples())
            .arg(d->analysed_with.describe())
            .arg(r.levels.size())
            .arg(r.recommended_level)
            .arg(QString::fromStdString(r.recommendation_criterion))
            .arg(r.elapsed_s, 0, 'f', 2);
    const double infoTop = m * 0.5 + H * 0.05;
    p.drawText(QRectF(m, infoTop, W - 2 * m, H * 0.07),
               Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, info);
    const double top = infoTop + H * 0.08;
    const double imgH = H * 0.5;
    const QSize fpSize = reportFingerprintSize(size);
    const QImage fpImage = fingerprint        ? *fingerprint
                           : fp->hasSurface() ? fp->renderImage(fpSize)
                                              : QImage();
    if (!fpImage.isNull()) p.drawImage(QRectF(m, top, fpSize.width(), fpSize.height()), fpImage);
    QImage ad = adev->renderImage(fpSize);
    p.drawImage(QRectF(2 * m + fpSize.width(), top, fpSize.width(), fpSize.height()), ad);
    // Coefficient table (IEEE units).
    const double tTop = top + imgH + m * 0.5;
    const int rows = int(r.levels.size()) + 1;
    const double rowH = std::min((H - tTop - m) / rows, H * 0.025);
    QFont tf = font;
    tf.setPixelSize(int(rowH * 0.62));
    p.setFont(tf);
    QStringList heads{QObject::tr("Level"), QObject::tr("f mean [Hz]")};
    for (int t = 0; t < kTermCount; ++t)
        heads << QStringLiteral("%1 [%2]").arg(termSymbol(Term(t)), termUnit(Term(t), u));
    const double colW = (W - 2 * m) / heads.size();
    for (int row = 0; row < rows; ++row) {
        const double y = tTop + row * rowH;
        if (row == 0)
            p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(225, 230, 240));
        else if (row - 1 == r.recommended_level)
            p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(255, 243, 205));
        else if (row % 2 == 0)
            p.fillRect(QRectF(m, y, W - 2 * m, rowH), QColor(245, 245, 245));
        for (int c = 0; c < heads.size(); ++c) {
            QString text;
            if (row == 0)
                text = heads[c];
            else {
                const auto& lv = r.levels[row - 1];
                if (c == 0)
                    text = row == 1 ? QObject::tr("0 (AV)") : QString::number(row - 1);
                else if (c == 1)
                    text = formatValue(lv.mean_freq_hz, 4);
                else { text = valueOrBound(lv.coefficients, Term(c - 2), u); }
            }
            p.drawText(QRectF(m + c * colW + 4, y, colW - 8, rowH),
                       (c < 1 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter, text);
        }
    }
    p.setPen(QColor(120, 120, 120));
    p.drawText(QRectF(m, H - m * 0.9, W - 2 * m, m * 0.8), Qt::AlignRight | Qt::AlignVCenter,
               QObject::tr("Gyroprint %1 — highlighted row: recommended denoising level")
                   .arg(QStringLiteral(GYROPRINT_VERSION)));
    p.end();
    return img;
}

std::unique_ptr<DatasetReport> datasetReport(const DatasetPtr& d, FingerprintPane* fp,
                                             AdevChart* adev, CoefficientCharts* coeffs) {
    auto r = std::make_unique<DatasetReport>();
    r->dataset = d;
    r->fingerprint = [fp](QSize s) { return fp->hasSurface() ? fp->renderImage(s) : QImage(); };
    r->adev = [adev](QSize s) { return adev->renderImage(s); };
    r->coefficients = [coeffs](QSize s) { return coeffs->renderImage(s); };
    return r;
}

std::unique_ptr<ComparisonReport> comparisonReport(CompareView* c, DatasetModel* model,
                                                   DisplayUnits u, int level) {
    auto r = std::make_unique<ComparisonReport>();
    auto [ia, ib] = c->pair();
    r->a = model->byId(ia);
    r->b = model->byId(ib);
    r->units = u;
    r->level = level;
    auto pane = [](FingerprintPane* p) {
        return [p](QSize s) { return p->hasSurface() ? p->renderImage(s) : QImage(); };
    };
    r->fingerprintA = pane(c->paneA());
    r->fingerprintB = pane(c->paneB());
    r->difference = pane(c->paneDiff());
    r->adev = [c](QSize s) { return c->adev()->renderImage(s); };
    return r;
}

}   // namespace gp::ui
