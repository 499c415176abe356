#include "main/fingerprint_pane.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <functional>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/fingerprint_view.hpp"
#endif
#include "session/display_units.hpp"

namespace gp::ui {

// Flat fallback of the fingerprint (builds without VTK): log10 AV as a colour map over
// (log10 tau, level).
class HeatmapView : public QWidget {
public:
    explicit HeatmapView(QWidget* parent) : QWidget(parent) { setMinimumSize(200, 150); }
    SurfaceGrid grid;
    QString title;
    double lo = NAN, hi = NAN;
    int highlighted = -1;
    std::function<void(int)> picked;

    static QColor ramp(double t, bool diverging) {
        t = std::clamp(t, 0.0, 1.0);
        if (diverging) {
            if (t < 0.5) return QColor::fromRgbF(2 * t, 2 * t, 1.0);
            return QColor::fromRgbF(1.0, 2 * (1 - t), 2 * (1 - t));
        }
        return QColor::fromHsvF(0.7 * (1 - t), 0.85, 0.95);
    }
    QRectF plotRect() const { return QRectF(60, 28, width() - 80, height() - 70); }

    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), palette().color(QPalette::Base));
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRectF(0, 4, width(), 20), Qt::AlignCenter, title);
        if (grid.empty()) {
            p.drawText(rect(), Qt::AlignCenter, tr("No analysis yet"));
            return;
        }
        const QRectF r = plotRect();
        const int nt = int(grid.log10_tau.size());
        const double cw = r.width() / nt, ch = r.height() / grid.levels;
        for (int l = 0; l < grid.levels; ++l)
            for (int t = 0; t < nt; ++t) {
                const double v = grid.at(l, t);
                if (!std::isfinite(v)) continue;
                p.fillRect(QRectF(r.left() + t * cw, r.top() + l * ch, cw + 0.5, ch + 0.5),
                           ramp((v - lo) / (hi - lo), grid.diverging));
            }
        if (highlighted >= 0 && highlighted < grid.levels) {
            p.setPen(QPen(QColor(255, 160, 0), 3));
            p.drawRect(QRectF(r.left(), r.top() + highlighted * ch, r.width(), ch));
        }
        p.setPen(palette().color(QPalette::Text));
        for (int l = 0; l < grid.levels; ++l)
            p.drawText(QRectF(0, r.top() + l * ch, r.left() - 4, ch),
                       Qt::AlignRight | Qt::AlignVCenter, QString::number(l));
        for (int t = 0; t < nt; t += std::max(1, nt / 8))
            p.drawText(QRectF(r.left() + t * cw - 30, r.bottom() + 2, 60 + cw, 18), Qt::AlignCenter,
                       QStringLiteral("%1").arg(std::pow(10.0, grid.log10_tau[t]), 0, 'g', 2));
        p.drawText(QRectF(r.left(), r.bottom() + 20, r.width(), 18), Qt::AlignCenter,
                   tr("τ [s]   (rows: level)"));
    }
    void mousePressEvent(QMouseEvent* e) override {
        if (grid.empty()) return;
        const QRectF r = plotRect();
        if (!r.contains(e->position())) return;
        const int l = int((e->position().y() - r.top()) / (r.height() / grid.levels));
        if (picked) picked(std::clamp(l, 0, grid.levels - 1));
    }
};

FingerprintPane::FingerprintPane(QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(2);
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 0);
    auto addButton = [&](const QString& text, const QString& tip, auto fn) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        b->setAutoRaise(true);
        connect(b, &QToolButton::clicked, this, fn);
        connect(b, &QToolButton::clicked, this, &FingerprintPane::presetApplied);
        bar->addWidget(b);
        return b;
    };
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    vtk_ = new FingerprintView(this);
    vtk_->setObjectName(QStringLiteral("fingerprintView"));
    vtk_->setMinimumSize(160, 120);
    addButton(tr("Reset"), tr("Reset camera (R)"), [this] { vtk_->resetCamera(); });
    addButton(tr("Iso"), tr("Isometric view"),
              [this] { vtk_->setPreset(FingerprintView::Preset::Iso); });
    addButton(tr("Top"), tr("Top view (tau × level map)"),
              [this] { vtk_->setPreset(FingerprintView::Preset::Top); });
    addButton(tr("Side"), tr("Side view (AV over tau)"),
              [this] { vtk_->setPreset(FingerprintView::Preset::Side); });
    connect(vtk_, &FingerprintView::levelPicked, this, &FingerprintPane::levelPicked);
    connect(vtk_, &FingerprintView::pointHovered, this, &FingerprintPane::hovered);
#else
    heat_ = new HeatmapView(this);
    heat_->setObjectName(QStringLiteral("fingerprintHeatmap"));
    heat_->picked = [this](int l) {
        emit levelPicked(l);
        hovered(l, NAN, NAN);
    };
#endif
    readout_ = new QLabel(this);
    readout_->setObjectName(QStringLiteral("fingerprintReadout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A long read-out must not widen the pane (three panes share the comparison's width).
    readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    readout_->setMinimumWidth(0);
    bar->addStretch(1);
    bar->addWidget(readout_);
    v->addLayout(bar);
    if (vtk_) v->addWidget(vtk_, 1);
    if (heat_) v->addWidget(heat_, 1);
}

void FingerprintPane::hovered(int level, double tau, double avar) {
    if (level < 0) {
        readout_->clear();
        return;
    }
    QString t = tr("level %1").arg(level);
    if (std::isfinite(tau)) t += tr(", τ = %1 s").arg(formatValue(tau, 3));
    if (std::isfinite(avar)) {
        if (grid_.diverging)
            t += tr(", AV ratio = %1").arg(formatValue(avar, 3));
        else
            t += tr(", AV = %1 %2, ADEV = %3")
                     .arg(formatValue(avar, 3), grid_.unit, formatValue(std::sqrt(avar), 3));
    }
    readout_->setText(t);
}

void FingerprintPane::setSurface(const SurfaceGrid& g, const QString& title) {
    grid_ = g;
    title_ = title;
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    FingerprintData d;
    d.log10_tau = g.log10_tau;
    d.levels = g.levels;
    d.log10_avar = g.log10_avar;
    d.ridge = g.ridge;
    d.title = title;
    d.unit = g.unit;
    d.diverging = g.diverging;
    vtk_->setData(d);
    if (highlighted_ >= 0) vtk_->setHighlightedLevel(highlighted_);
#else
    heat_->grid = g;
    heat_->title = title;
    std::tie(heat_->lo, heat_->hi) = finiteRange(g);
    if (g.diverging) {
        double m = std::max(std::abs(heat_->lo), std::abs(heat_->hi));
        heat_->lo = -m;
        heat_->hi = m;
    }
    heat_->update();
#endif
}

void FingerprintPane::clear() {
    grid_ = SurfaceGrid{};
    if (vtk_) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
        vtk_->clear();
#endif
    }
    if (heat_) {
        heat_->grid = SurfaceGrid{};
        heat_->update();
    }
    readout_->clear();
}

void FingerprintPane::setColorRange(double lo, double hi) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    vtk_->setColorRange(lo, hi);
#else
    heat_->lo = lo;
    heat_->hi = hi;
    heat_->update();
#endif
}

std::pair<double, double> FingerprintPane::dataRange() const { return finiteRange(grid_); }

void FingerprintPane::setHighlightedLevel(int level) {
    highlighted_ = level;
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    if (hasSurface()) vtk_->setHighlightedLevel(level);
#else
    heat_->highlighted = level;
    heat_->update();
#endif
}

void FingerprintPane::linkCamera(FingerprintPane* other) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    vtk_->linkCamera(other ? other->vtk_ : nullptr);
#else
    (void)other;
#endif
}

void FingerprintPane::resetCamera() {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    vtk_->resetCamera();
#endif
}

QImage FingerprintPane::renderImage(QSize size) {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    return vtk_->renderToImage(size);
#else
    const QSize keep = heat_->size();
    heat_->resize(size);
    QImage img = heat_->grab().toImage();
    heat_->resize(keep);
    return img;
#endif
}

std::function<QImage(QSize)> FingerprintPane::detachedRenderer() const {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    if (!hasSurface()) return {};
    return [snap = vtk_->snapshot()](QSize size) {
        return FingerprintView::renderSnapshot(*snap, size);
    };
#else
    return {};
#endif
}

QWidget* FingerprintPane::glWidget() const {
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    return vtk_;
#else
    return nullptr;
#endif
}

}   // namespace gp::ui
