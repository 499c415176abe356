#include "main/compare_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>
#include <cmath>

#include "charts/adev_chart.hpp"
#include "main/fingerprint_pane.hpp"
#include "session/surface_grid.hpp"
#include "widgets/coefficient_table.hpp"

namespace gp::ui {

CompareView::CompareView(DatasetModel* model, QWidget* parent) : QWidget(parent), model_(model) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Gyro A:"), this));
    comboA_ = new QComboBox(this);
    comboA_->setObjectName(QStringLiteral("compareA"));
    comboA_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    comboA_->setMinimumContentsLength(18);
    top->addWidget(comboA_);
    top->addSpacing(12);
    top->addWidget(new QLabel(tr("Gyro B:"), this));
    comboB_ = new QComboBox(this);
    comboB_->setObjectName(QStringLiteral("compareB"));
    comboB_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    comboB_->setMinimumContentsLength(18);
    top->addWidget(comboB_);
    top->addSpacing(12);
    link_ = new QCheckBox(tr("Link cameras"), this);
    link_->setChecked(true);
    top->addWidget(link_);
    top->addStretch(1);
    v->addLayout(top);

    auto* split = new QSplitter(Qt::Vertical, this);
    auto* views = new QSplitter(Qt::Horizontal, split);
    a_ = new FingerprintPane(views);
    b_ = new FingerprintPane(views);
    diff_ = new FingerprintPane(views);
    a_->setObjectName(QStringLiteral("comparePaneA"));
    b_->setObjectName(QStringLiteral("comparePaneB"));
    diff_->setObjectName(QStringLiteral("comparePaneDiff"));
    views->setChildrenCollapsible(false);
    auto* bottom = new QSplitter(Qt::Horizontal, split);
    adev_ = new AdevChart(bottom);
    adev_->setObjectName(QStringLiteral("compareAdev"));
    table_ = new ComparisonTable(bottom);
    bottom->setStretchFactor(0, 3);
    bottom->setStretchFactor(1, 2);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    v->addWidget(split, 1);

    a_->linkCamera(
        b_);   // the view supports one partner: A <-> B live, the difference via syncCameras
    connect(link_, &QCheckBox::toggled, this, [this](bool on) {
        a_->linkCamera(on ? b_ : nullptr);
        if (on) syncCameras(a_);
    });
    for (auto* p : {a_, b_, diff_}) {
        if (QWidget* gl = p->glWidget()) gl->installEventFilter(this);
        connect(p, &FingerprintPane::presetApplied, this, [this, p] { syncCameras(p); });
    }
    for (auto* p : {a_, b_, diff_})
        connect(p, &FingerprintPane::levelPicked, this, &CompareView::levelSelected);
    connect(adev_, &AdevChart::levelSelected, this, &CompareView::levelSelected);
    auto changed = [this] {
        if (!filling_) refresh();
    };
    connect(comboA_, &QComboBox::currentIndexChanged, this, changed);
    connect(comboB_, &QComboBox::currentIndexChanged, this, changed);
    connect(model_, &QAbstractItemModel::rowsInserted, this, [this] { fillCombos(); });
    connect(model_, &QAbstractItemModel::rowsRemoved, this, [this] {
        fillCombos();
        refresh();
    });
    fillCombos();
}

FingerprintPane* CompareView::paneOf(QObject* o) const {
    for (auto* p : {a_, b_, diff_})
        if (p->glWidget() == o) return p;
    return nullptr;
}

bool CompareView::eventFilter(QObject* watched, QEvent* e) {
    if (link_->isChecked()) {
        if (FingerprintPane* p = paneOf(watched)) {
            switch (e->type()) {
                case QEvent::MouseButtonPress:
                    // Drag the difference: A (and, on release, B) follow it.
                    if (p == diff_)
                        diff_->linkCamera(a_);
                    else
                        a_->linkCamera(b_);
                    break;
                case QEvent::MouseButtonRelease:
                case QEvent::Wheel:
                    QMetaObject::invokeMethod(
                        this, [this, p] { syncCameras(p); }, Qt::QueuedConnection);
                    break;
                default:
                    break;
            }
        }
    }
    return QWidget::eventFilter(watched, e);
}

void CompareView::syncCameras(FingerprintPane* from) {
    if (!link_->isChecked()) return;
    // linkCamera(x) brings the partner x to the caller's view; the last call leaves A <-> B.
    if (from == diff_) {
        diff_->linkCamera(a_);
    } else {
        if (from == b_) b_->linkCamera(a_);
        a_->linkCamera(diff_);
    }
    a_->linkCamera(b_);
}

void CompareView::fillCombos() {
    filling_ = true;
    const int a = comboA_->currentData().toInt(), b = comboB_->currentData().toInt();
    comboA_->clear();
    comboB_->clear();
    for (const auto& d : model_->all()) {
        comboA_->addItem(d->label(), d->id);
        comboB_->addItem(d->label(), d->id);
    }
    int ia = comboA_->findData(a), ib = comboB_->findData(b);
    comboA_->setCurrentIndex(ia >= 0 ? ia : 0);
    comboB_->setCurrentIndex(ib >= 0 ? ib : std::min(1, comboB_->count() - 1));
    filling_ = false;
}

void CompareView::setPair(int idA, int idB) {
    fillCombos();
    filling_ = true;
    comboA_->setCurrentIndex(std::max(0, comboA_->findData(idA)));
    comboB_->setCurrentIndex(std::max(0, comboB_->findData(idB)));
    filling_ = false;
    refresh();
}

std::pair<int, int> CompareView::pair() const {
    return {comboA_->currentData().toInt(), comboB_->currentData().toInt()};
}

bool CompareView::ready() const {
    auto [ia, ib] = pair();
    auto a = model_->byId(ia), b = model_->byId(ib);
    return a && b && a->result && b->result;
}

void CompareView::refresh() {
    auto [ia, ib] = pair();
    DatasetPtr a = model_->byId(ia), b = model_->byId(ib);
    const bool ra = a && a->result, rb = b && b->result;
    SurfaceGrid ga, gb;
    if (ra) {
        ga = surfaceFromResult(*a->result, units_);
        a_->setSurface(ga, tr("A: %1").arg(a->label()));
    } else
        a_->clear();
    if (rb) {
        gb = surfaceFromResult(*b->result, units_);
        b_->setSurface(gb, tr("B: %1").arg(b->label()));
    } else
        b_->clear();
    if (ra && rb) {
        // One colour scale for both fingerprints.
        auto [la, ha] = finiteRange(ga);
        auto [lb, hb] = finiteRange(gb);
        const double lo = std::fmin(la, lb), hi = std::fmax(ha, hb);
        if (std::isfinite(lo) && std::isfinite(hi) && hi > lo) {
            a_->setColorRange(lo, hi);
            b_->setColorRange(lo, hi);
        }
        SurfaceGrid d = differenceSurface(ga, gb);
        diff_->setSurface(d, tr("log10(AV_A / AV_B)"));
        auto [ld, hd] = finiteRange(d);
        const double m = std::fmax(std::fabs(ld), std::fabs(hd));
        if (std::isfinite(m) && m > 0) diff_->setColorRange(-m, m);
        adev_->setComparison({a, b}, units_);
    } else {
        diff_->clear();
        adev_->setComparison({a, b}, units_);
    }
    table_->setDatasets(a, b, units_, level_);
    setHighlightedLevel(level_);
}

void CompareView::setHighlightedLevel(int level) {
    level_ = level;
    for (auto* p : {a_, b_, diff_})
        if (p->hasSurface()) p->setHighlightedLevel(level);
    adev_->setHighlightedLevel(level);
    auto [ia, ib] = pair();
    table_->setDatasets(model_->byId(ia), model_->byId(ib), units_, level);
}

}   // namespace gp::ui
