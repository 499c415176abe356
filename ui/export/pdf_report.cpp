#include "export/pdf_report.hpp"

#include <QBuffer>
#include <QDateTime>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>

#include "export/exporters.hpp"
#include "session/display_units.hpp"

namespace gp::ui {

namespace {

constexpr double kMargin = 120;
const QColor kInk(25, 25, 30), kGrey(110, 110, 120), kHead(225, 230, 240), kZebra(246, 246, 248),
    kRecommended(255, 238, 186), kSelected(214, 232, 255), kRule(190, 195, 205);

QFont font(double px, bool bold = false) {
    QFont f;
    f.setPixelSize(std::max(1, int(std::lround(px))));
    f.setBold(bold);
    return f;
}

// Heading with a rule below; returns the y under it.
double heading(QPainter& p, double y, const QString& text, double size = 44) {
    p.setFont(font(size, true));
    p.setPen(kInk);
    const double h = size * 1.5;
    p.drawText(QRectF(kMargin, y, Report::kPageW - 2 * kMargin, h),
               Qt::AlignLeft | Qt::AlignVCenter, text);
    p.setPen(QPen(kRule, 3));
    p.drawLine(QPointF(kMargin, y + h), QPointF(Report::kPageW - kMargin, y + h));
    return y + h + 18;
}

// Two-column key/value block; returns the y under it.
double keyValues(QPainter& p, double x, double y, double w,
                 const std::vector<std::pair<QString, QString>>& kv, double size = 29) {
    p.setFont(font(size));
    const double keyW = w * 0.3, lineH = size * 1.45;
    for (const auto& [k, v] : kv) {
        p.setPen(kGrey);
        p.drawText(QRectF(x, y, keyW - 12, lineH), Qt::AlignLeft | Qt::AlignTop, k);
        p.setPen(kInk);
        // Up to six lines: the analysis settings' description takes four to five.
        QRectF box(x + keyW, y, w - keyW, lineH * 6);
        QRectF used = p.boundingRect(box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, v);
        p.drawText(box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, v);
        y += std::max(lineH, used.height() + 4);
    }
    return y;
}

void image(QPainter& p, const ImageSource& src, const QRectF& r, double scale,
           const QString& caption) {
    if (src) {
        const QImage img = src(QSize(int(r.width() * scale), int(r.height() * scale)));
        if (!img.isNull()) p.drawImage(r, img);
    }
    p.setPen(QPen(kRule, 2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    if (!caption.isEmpty()) {
        p.setFont(font(25));
        p.setPen(kGrey);
        p.drawText(QRectF(r.left(), r.bottom() + 6, r.width(), 40), Qt::AlignLeft | Qt::AlignTop,
                   caption);
    }
}

struct Table {
    QStringList heads;
    std::vector<QStringList> rows;
    std::vector<QColor> fill;   // per row, invalid = zebra
    double firstColShare = 0.14;
};

// Draws a table into the width from x, returns the y under it. Rows shrink to fit maxH.
double table(QPainter& p, double x, double y, double w, const Table& t, double maxH,
             double size = 26) {
    const int n = int(t.rows.size()) + 1;
    double rowH = std::min(size * 1.6, maxH / n);
    size = std::min(size, rowH / 1.45);
    const int cols = int(t.heads.size());
    const double firstW = w * t.firstColShare, colW = (w - firstW) / std::max(1, cols - 1);
    auto colX = [&](int c) { return c == 0 ? x : x + firstW + (c - 1) * colW; };
    auto colWidth = [&](int c) { return c == 0 ? firstW : colW; };
    for (int r = 0; r < n; ++r) {
        const double yy = y + r * rowH;
        QColor bg = r == 0 ? kHead
                    : (r - 1 < int(t.fill.size()) && t.fill[r - 1].isValid())
                        ? t.fill[r - 1]
                        : (r % 2 == 0 ? kZebra : QColor(Qt::white));
        p.fillRect(QRectF(x, yy, w, rowH), bg);
        p.setFont(font(size, r == 0));
        p.setPen(kInk);
        const QStringList& cells = r == 0 ? t.heads : t.rows[r - 1];
        for (int c = 0; c < cols && c < cells.size(); ++c)
            p.drawText(QRectF(colX(c) + 8, yy, colWidth(c) - 16, rowH),
                       (c == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter, cells[c]);
    }
    p.setPen(QPen(kRule, 2));
    p.drawLine(QPointF(x, y + rowH), QPointF(x + w, y + rowH));
    p.drawLine(QPointF(x, y + n * rowH), QPointF(x + w, y + n * rowH));
    return y + n * rowH;
}

Table coefficientTable(const EmdavResult& r, DisplayUnits u, int highlight) {
    Table t;
    t.heads << QObject::tr("Level") << QObject::tr("f mean [Hz]");
    for (int k = 0; k < kTermCount; ++k)
        t.heads << QStringLiteral("%1 [%2]").arg(termSymbol(Term(k)), termUnit(Term(k), u));
    for (std::size_t l = 0; l < r.levels.size(); ++l) {
        const auto& lv = r.levels[l];
        QStringList row;
        row << (l == 0 ? QObject::tr("0 (AV)") : QString::number(l))
            << formatValue(lv.mean_freq_hz, 4);
        for (int k = 0; k < kTermCount; ++k) { row << valueOrBound(lv.coefficients, Term(k), u); }
        t.rows.push_back(row);
        t.fill.push_back(int(l) == r.recommended_level ? kRecommended
                         : int(l) == highlight         ? kSelected
                                                       : QColor());
    }
    return t;
}

QString axisName(const Dataset& d) {
    const int a = d.analysed_axis >= 0 ? d.analysed_axis : d.axis;
    if (a < 0 || a >= int(d.recording.channels.size())) return QStringLiteral("—");
    const auto& c = d.recording.channels[a];
    const auto un = unit_name(c.unit);
    QString s = QStringLiteral("%1 [%2]").arg(QString::fromStdString(c.name),
                                              QString::fromUtf8(un.data(), int(un.size())));
    if (d.recording.channels.size() > 1)
        s += QObject::tr("  (axis %1 of %2)").arg(a + 1).arg(d.recording.channels.size());
    return s;
}

std::vector<std::pair<QString, QString>> datasetFacts(const Dataset& d) {
    const auto& r = *d.result;
    std::vector<std::pair<QString, QString>> kv;
    kv.push_back({QObject::tr("File"), QFileInfo(d.path).fileName()});
    if (d.from_session && !d.recording.source.empty())
        kv.push_back(
            {QObject::tr("Recording"), QObject::tr("%1 (session reopened, not recomputed)")
                                           .arg(QString::fromStdString(d.recording.source))});
    kv.push_back({QObject::tr("Sensor"), QString::fromStdString(d.recording.label)});
    kv.push_back({QObject::tr("Axis"), axisName(d)});
    kv.push_back({QObject::tr("Recording"), QObject::tr("%1 Hz, %2 samples, %3 s")
                                                .arg(d.recording.sample_rate_hz, 0, 'g', 6)
                                                .arg(d.recording.samples())
                                                .arg(d.recording.duration_s(), 0, 'f', 1)});
    kv.push_back({QObject::tr("Analysis"), d.from_session && !d.session_settings.isEmpty() &&
                                                   !d.session_settings.startsWith(QLatin1Char('{'))
                                               ? d.session_settings
                                               : d.analysed_with.describe()});
    kv.push_back(
        {QObject::tr("Coefficients"), d.analysed_with.emdav.noise_method == NoiseMethod::Fit
                                          ? QObject::tr("weighted fit of the IEEE-952 model")
                                          : QObject::tr("slope read-off")});
    kv.push_back(
        {QObject::tr("Levels"), QObject::tr("%1 (level 0 = the original signal, then IMF 1..%2)")
                                    .arg(r.levels.size())
                                    .arg(int(r.levels.size()) - 1)});
    kv.push_back({QObject::tr("Recommended denoising level"),
                  QObject::tr("%1 — %2")
                      .arg(r.recommended_level)
                      .arg(QString::fromStdString(r.recommendation_criterion))});
    kv.push_back({QObject::tr("Run time"), QObject::tr("%1 s").arg(r.elapsed_s, 0, 'f', 2)});
    return kv;
}

void footer(QPainter& p, int page, int pages, const QString& title) {
    p.setFont(font(22));
    p.setPen(kGrey);
    const QRectF r(kMargin, Report::kPageH - 90, Report::kPageW - 2 * kMargin, 40);
    p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter,
               QObject::tr("Gyroprint %1 — %2").arg(QStringLiteral(GYROPRINT_VERSION), title));
    p.drawText(r, Qt::AlignRight | Qt::AlignVCenter,
               QObject::tr("page %1 of %2").arg(page + 1).arg(pages));
}

double titleBlock(QPainter& p, const QString& title) {
    p.setFont(font(64, true));
    p.setPen(kInk);
    p.drawText(QRectF(kMargin, kMargin - 20, Report::kPageW - 2 * kMargin, 100),
               Qt::AlignLeft | Qt::AlignVCenter, title);
    p.setFont(font(26));
    p.setPen(kGrey);
    p.drawText(QRectF(kMargin, kMargin + 80, Report::kPageW - 2 * kMargin, 40),
               Qt::AlignLeft | Qt::AlignVCenter,
               QObject::tr("EMDAV gyro noise report — %1")
                   .arg(QDateTime::currentDateTime().toString(Qt::ISODate)));
    return kMargin + 140;
}

}   // namespace

QString DatasetReport::title() const {
    return dataset ? QObject::tr("Gyroprint report — %1").arg(dataset->label())
                   : QObject::tr("Gyroprint report");
}

void DatasetReport::paintPage(QPainter& p, int page) const {
    if (!dataset || !dataset->result) return;
    const Dataset& d = *dataset;
    const double W = kPageW - 2 * kMargin;
    if (page == 0) {
        double y = titleBlock(p, title());
        y = heading(p, y, QObject::tr("Dataset and settings"));
        y = keyValues(p, kMargin, y, W, datasetFacts(d)) + 24;
        y = heading(p, y, QObject::tr("Fingerprint: log10 AV over log10 τ and level"));
        const double fpH = 1000;
        image(p, fingerprint, QRectF(kMargin, y, W, fpH), imageScale, QString());
        y += fpH + 30;
        y = heading(p, y,
                    QObject::tr("Allan deviation per level, IEEE-952 term lines over their taus"));
        const double h = kPageH - 130 - y;
        image(p, adev, QRectF(kMargin, y, W, h), imageScale, QString());
    } else {
        double y = kMargin;
        y = heading(p, y, QObject::tr("Coefficients per level (red: level 0; ▽: a 95 % bound)"));
        const double chH = 1000;
        image(p, coefficients, QRectF(kMargin, y, W, chH), imageScale, QString());
        y += chH + 30;
        const auto& r = *d.result;
        const double tableH = (kPageH - 260 - y - 2 * 90) / 2;
        y = heading(p, y, QObject::tr("Coefficient table, IEEE units"), 38);
        Table ieee = coefficientTable(r, DisplayUnits::Ieee, -1);
        y = table(p, kMargin, y, W, ieee, tableH) + 24;
        y = heading(p, y, QObject::tr("Coefficient table, SI units"), 38);
        Table si = coefficientTable(r, DisplayUnits::Si, -1);
        y = table(p, kMargin, y, W, si, tableH) + 16;
        p.setFont(font(25));
        p.setPen(kInk);
        p.fillRect(QRectF(kMargin, y + 8, 34, 26), kRecommended);
        p.drawText(
            QRectF(kMargin + 48, y, W - 48, 120), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
            QObject::tr(
                "recommended denoising level %1: sum the levels ≥ %1 (Export ▸ Denoised signal).\n"
                "Q quantization, N angle random walk, B bias instability, K rate random walk, R "
                "rate ramp; "
                "< x: 95 % bound, not observable.")
                .arg(r.recommended_level));
    }
    footer(p, page, pageCount(), title());
}

QString ComparisonReport::title() const {
    return QObject::tr("Gyroprint comparison — %1 vs %2")
        .arg(a ? a->label() : QStringLiteral("A"), b ? b->label() : QStringLiteral("B"));
}

void ComparisonReport::paintPage(QPainter& p, int page) const {
    if (!a || !b || !a->result || !b->result) return;
    const double W = kPageW - 2 * kMargin;
    if (page == 0) {
        double y = titleBlock(p, title());
        y = heading(p, y, QObject::tr("Gyros"));
        const double colW = (W - 60) / 2;
        auto facts = [](const Dataset& d) {
            std::vector<std::pair<QString, QString>> kv;
            kv.push_back({QObject::tr("File"), QFileInfo(d.path).fileName()});
            kv.push_back({QObject::tr("Axis"), axisName(d)});
            kv.push_back({QObject::tr("Recording"), QObject::tr("%1 Hz, %2 s")
                                                        .arg(d.recording.sample_rate_hz, 0, 'g', 6)
                                                        .arg(d.recording.duration_s(), 0, 'f', 1)});
            kv.push_back({QObject::tr("Analysis"), d.analysed_with.describe()});
            kv.push_back(
                {QObject::tr("Recommended level"), QString::number(d.result->recommended_level)});
            return kv;
        };
        p.setFont(font(32, true));
        p.setPen(kInk);
        p.drawText(QRectF(kMargin, y, colW, 46), Qt::AlignLeft | Qt::AlignVCenter,
                   QObject::tr("A: %1").arg(a->label()));
        p.drawText(QRectF(kMargin + colW + 60, y, colW, 46), Qt::AlignLeft | Qt::AlignVCenter,
                   QObject::tr("B: %1").arg(b->label()));
        y += 52;
        const double ya = keyValues(p, kMargin, y, colW, facts(*a), 25);
        const double yb = keyValues(p, kMargin + colW + 60, y, colW, facts(*b), 25);
        y = std::max(ya, yb) + 24;
        y = heading(p, y, QObject::tr("Fingerprints, one colour scale"));
        const double gap = 30, fw = (W - gap) / 2, fh = fw * 0.72;
        image(p, fingerprintA, QRectF(kMargin, y, fw, fh), imageScale, QString());
        image(p, fingerprintB, QRectF(kMargin + fw + gap, y, fw, fh), imageScale, QString());
        y += fh + 30;
        y = heading(p, y, QObject::tr("Allan deviation, A and B overlaid"));
        const double ah = 760;
        image(p, adev, QRectF(kMargin, y, W, ah), imageScale, QString());
        y += ah + 30;
        y = heading(p, y, QObject::tr("Coefficients and ratio A/B"), 38);
        Table t;
        t.firstColShare = 0.34;
        t.heads << QObject::tr("Coefficient") << QObject::tr("Unit") << QObject::tr("A")
                << QObject::tr("B") << QObject::tr("A/B");
        std::vector<int> levels{0};
        if (level > 0 && level < int(a->result->levels.size()) &&
            level < int(b->result->levels.size()))
            levels.push_back(level);
        for (int l : levels)
            for (int k = 0; k < kTermCount; ++k) {
                auto va = displayValue(a->result->levels[l].coefficients, Term(k), units);
                auto vb = displayValue(b->result->levels[l].coefficients, Term(k), units);
                t.rows.push_back(
                    {QStringLiteral("%1 %2 (level %3)")
                         .arg(termSymbol(Term(k)), termName(Term(k)))
                         .arg(l),
                     termUnit(Term(k), units),
                     valueOrBound(a->result->levels[l].coefficients, Term(k), units),
                     valueOrBound(b->result->levels[l].coefficients, Term(k), units),
                     va && vb && *vb != 0 ? formatValue(*va / *vb, 3) : QStringLiteral("—")});
                t.fill.push_back(l > 0 ? kSelected : QColor());
            }
        table(p, kMargin, y, W, t, kPageH - 130 - y, 24);
    } else {
        double y = kMargin;
        y = heading(p, y, QObject::tr("Difference surface log10(AV_A / AV_B), on A's τ grid"), 38);
        const double dh = 880;
        image(p, difference, QRectF(kMargin, y, W, dh), imageScale, QString());
        y += dh + 12;
        p.setFont(font(25));
        p.setPen(kGrey);
        p.drawText(QRectF(kMargin, y, W, 40), Qt::AlignLeft | Qt::AlignTop,
                   QObject::tr("Red: A noisier than B at that τ and level, blue: B noisier; B "
                               "interpolated in log-log."));
        y += 60;
        const double tableH = (kPageH - 130 - y - 2 * 80 - 60) / 2;
        y = heading(p, y, QObject::tr("A: %1 — coefficients per level, IEEE units").arg(a->label()),
                    38);
        y = table(p, kMargin, y, W, coefficientTable(*a->result, DisplayUnits::Ieee, level),
                  tableH) +
            24;
        y = heading(p, y, QObject::tr("B: %1 — coefficients per level, IEEE units").arg(b->label()),
                    38);
        y = table(p, kMargin, y, W, coefficientTable(*b->result, DisplayUnits::Ieee, level),
                  tableH) +
            16;
        p.setFont(font(25));
        p.setPen(kInk);
        p.fillRect(QRectF(kMargin, y + 6, 34, 26), kRecommended);
        p.drawText(QRectF(kMargin + 48, y, W - 48, 40), Qt::AlignLeft | Qt::AlignVCenter,
                   QObject::tr("recommended denoising level"));
        p.fillRect(QRectF(kMargin + 620, y + 6, 34, 26), kSelected);
        p.drawText(QRectF(kMargin + 668, y, W - 668, 40), Qt::AlignLeft | Qt::AlignVCenter,
                   QObject::tr("selected level"));
    }
    footer(p, page, pageCount(), title());
}

static void paintAll(const Report& r, QPainter& p, const std::function<bool()>& newPage) {
    for (int i = 0; i < r.pageCount(); ++i) {
        if (i > 0 && !newPage()) return;
        p.save();
        r.paintPage(p, i);
        p.restore();
    }
}

QString writePdfReport(const Report& r, const QString& path, const CancelToken* cancel) {
    const auto stop = [cancel] { return cancel && cancel->cancelled(); };
    if (stop()) return QObject::tr("cancelled");
    // Painted into memory (a few MB), then written with the one atomic write of exporters.hpp.
    QByteArray bytes;
    QBuffer f(&bytes);
    f.open(QIODevice::WriteOnly);
    {
        QPdfWriter pdf(&f);
        pdf.setTitle(r.title());
        pdf.setCreator(QStringLiteral("Gyroprint " GYROPRINT_VERSION));
        pdf.setResolution(300);
        pdf.setPageLayout(
            QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
        QPainter p;
        if (!p.begin(&pdf)) return QObject::tr("cannot start the PDF writer for %1").arg(path);
        p.setRenderHint(QPainter::Antialiasing);
        p.setRenderHint(QPainter::TextAntialiasing);
        const QRect dev(0, 0, pdf.width(), pdf.height());
        auto setup = [&] {
            p.setViewport(dev);
            p.setWindow(0, 0, int(Report::kPageW), int(Report::kPageH));
        };
        setup();
        paintAll(r, p, [&] {
            if (stop()) return false;
            const bool ok = pdf.newPage();
            setup();
            return ok;
        });
        p.end();
    }
    if (stop()) return QObject::tr("cancelled");
    if (bytes.size() < 100) return QObject::tr("the PDF writer produced no output for %1").arg(path);
    return writeTextFile(path, bytes, cancel);
}

std::vector<ImageRequest> imageRequests(Report& r) {
    std::vector<ImageRequest> out;
    const auto sources = r.sources();
    std::vector<ImageSource> keep;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        keep.push_back(*sources[i]);
        if (*sources[i])
            *sources[i] = [&out, i](QSize s) {
                out.push_back({int(i), s});
                return QImage();
            };
    }
    QImage scratch(8, 8, QImage::Format_RGB32);
    QPainter p(&scratch);
    p.setWindow(0, 0, int(Report::kPageW), int(Report::kPageH));
    paintAll(r, p, [] { return true; });
    p.end();
    for (std::size_t i = 0; i < sources.size(); ++i) *sources[i] = std::move(keep[i]);
    return out;
}

QImage renderReportPage(const Report& r, int page, int width) {
    const int h = int(std::lround(width * Report::kPageH / Report::kPageW));
    QImage img(width, h, QImage::Format_RGB32);
    img.fill(Qt::white);
    if (page < 0 || page >= r.pageCount()) return img;
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setWindow(0, 0, int(Report::kPageW), int(Report::kPageH));
    r.paintPage(p, page);
    p.end();
    return img;
}

}   // namespace gp::ui
