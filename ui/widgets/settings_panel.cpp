#include "widgets/settings_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace gp::ui {

namespace {
// Cancel acts on the mouse press: the release of a click comes ~100 ms later, and QAbstractButton
// repaints synchronously on press and on release, which in a window holding a QOpenGLWidget
// composes the whole window each time (30-60 ms under llvmpipe). Keyboard activation (Space)
// and click() still go through clicked.
class PressButton : public QPushButton {
public:
    using QPushButton::QPushButton;
    std::function<void()> onPress;

protected:
    void mousePressEvent(QMouseEvent* e) override {
        if (e->button() == Qt::LeftButton && onPress && isEnabled()) {
            e->accept();
            onPress();
            return;
        }
        QPushButton::mousePressEvent(e);
    }
};

// QProgressBar::setValue repaints synchronously (a whole-window composition, see above); deferred,
// the change joins the window's next repaint.
void setBarValue(QProgressBar* bar, int v) {
    if (bar->value() == v) return;
    bar->setUpdatesEnabled(false);
    bar->setValue(v);
    bar->setUpdatesEnabled(true);
    bar->update();
}
} // namespace

SettingsPanel::SettingsPanel(QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(6, 6, 6, 6);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    axis_ = new QComboBox(this);
    axis_->setObjectName(QStringLiteral("axisCombo"));
    form->addRow(tr("&Axis:"), axis_);
    estimator_ = new QComboBox(this);
    estimator_->setObjectName(QStringLiteral("estimatorCombo"));
    for (auto e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Hdev, Estimator::Ohdev,
                   Estimator::Tdev, Estimator::Totdev})
        estimator_->addItem(estimatorLabel(e), int(e));
    form->addRow(tr("&Estimator:"), estimator_);
    grid_ = new QComboBox(this);
    grid_->setObjectName(QStringLiteral("tauGridCombo"));
    grid_->addItem(tr("Octave (1, 2, 4, …)"), QStringLiteral("octave"));
    grid_->addItem(tr("Decade (1, 2, 4, 10, …)"), QStringLiteral("decade"));
    grid_->addItem(tr("10 per decade"), QStringLiteral("10/decade"));
    grid_->addItem(tr("20 per decade"), QStringLiteral("20/decade"));
    grid_->addItem(tr("All τ (slow)"), QStringLiteral("all"));
    form->addRow(tr("&Tau grid:"), grid_);
    method_ = new QComboBox(this);
    method_->setObjectName(QStringLiteral("methodCombo"));
    for (auto m : {EmdMethod::Emd, EmdMethod::Eemd, EmdMethod::Ceemdan}) method_->addItem(methodLabel(m), int(m));
    form->addRow(tr("EMD &method:"), method_);
    rule_ = new QComboBox(this);
    rule_->setObjectName(QStringLiteral("stopRuleCombo"));
    for (auto r : {StopRule::Sd, StopRule::SdWithImfCondition, StopRule::SNumber, StopRule::FixedSifts, StopRule::Rilling})
        rule_->addItem(stopRuleLabel(r), int(r));
    form->addRow(tr("&Stop criterion:"), rule_);
    sd_ = new QDoubleSpinBox(this);
    sd_->setObjectName(QStringLiteral("sdSpin"));
    sd_->setRange(0.01, 1.0);
    sd_->setSingleStep(0.05);
    sd_->setDecimals(2);
    sd_->setToolTip(tr("Sifting stops when SD falls below this (the paper: 0.2–0.3)"));
    form->addRow(tr("S&D threshold:"), sd_);
    maxImfs_ = new QSpinBox(this);
    maxImfs_->setObjectName(QStringLiteral("maxImfsSpin"));
    maxImfs_->setRange(0, 40);
    maxImfs_->setSpecialValueText(tr("automatic"));
    form->addRow(tr("Max &IMFs:"), maxImfs_);
    trials_ = new QSpinBox(this);
    trials_->setObjectName(QStringLiteral("trialsSpin"));
    trials_->setRange(1, 1000);
    trials_->setToolTip(tr("Ensemble trials (EEMD/CEEMDAN)"));
    form->addRow(tr("Ensemble trials:"), trials_);
    noise_ = new QComboBox(this);
    noise_->addItem(tr("Weighted fit"), int(NoiseMethod::Fit));
    noise_->addItem(tr("Slope read-off"), int(NoiseMethod::Slope));
    form->addRow(tr("&Coefficients:"), noise_);
    units_ = new QComboBox(this);
    units_->setObjectName(QStringLiteral("unitsCombo"));
    units_->addItem(tr("IEEE (°/h, °/√h, …)"), int(DisplayUnits::Ieee));
    units_->addItem(tr("SI (rad/s, rad/√s, …)"), int(DisplayUnits::Si));
    form->addRow(tr("&Display units:"), units_);
    v->addLayout(form);

    auto* h = new QHBoxLayout;
    run_ = new QPushButton(tr("Run (F5)"), this);
    run_->setObjectName(QStringLiteral("runButton"));
    auto* cancel = new PressButton(tr("Cancel (Esc)"), this);
    cancel->onPress = [this] { emit cancelRequested(); };
    cancel_ = cancel;
    cancel_->setObjectName(QStringLiteral("cancelButton"));
    cancel_->setEnabled(false);
    h->addWidget(run_);
    h->addWidget(cancel_);
    v->addLayout(h);
    bar_ = new QProgressBar(this);
    bar_->setObjectName(QStringLiteral("progressBar"));
    bar_->setRange(0, 1000);
    bar_->setValue(0);
    bar_->setTextVisible(false);
    v->addWidget(bar_);
    stage_ = new QLabel(tr("idle"), this);
    stage_->setObjectName(QStringLiteral("stageLabel"));
    stage_->setWordWrap(true);
    v->addWidget(stage_);
    v->addStretch(1);

    setSettings(AnalysisSettings{});
    auto changed = [this] { if (!loading_) emit settingsChanged(); };
    for (QComboBox* c : {estimator_, grid_, method_, rule_, noise_})
        connect(c, &QComboBox::currentIndexChanged, this, changed);
    // Long entries ("Overlapping Allan (OADEV)") must not set the dock's minimum width: the
    // main layout has to fit 1280 px with every panel open. Tooltips give the full text.
    for (QComboBox* c : {axis_, estimator_, grid_, method_, rule_, noise_, units_}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(12);
        connect(c, &QComboBox::currentTextChanged, c, [c](const QString& t) { c->setToolTip(t); });
    }
    connect(units_, &QComboBox::currentIndexChanged, this, [this] { if (!loading_) emit displayUnitsChanged(); });
    connect(sd_, &QDoubleSpinBox::valueChanged, this, changed);
    connect(maxImfs_, &QSpinBox::valueChanged, this, changed);
    connect(trials_, &QSpinBox::valueChanged, this, changed);
    connect(axis_, &QComboBox::currentIndexChanged, this, [this](int i) { if (!loading_ && i >= 0) emit axisChanged(i); });
    connect(run_, &QPushButton::clicked, this, &SettingsPanel::runRequested);
    connect(cancel_, &QPushButton::clicked, this, &SettingsPanel::cancelRequested);
}

static void selectData(QComboBox* c, const QVariant& v) {
    const int i = c->findData(v);
    if (i >= 0) c->setCurrentIndex(i);
}

AnalysisSettings SettingsPanel::settings() const {
    AnalysisSettings s;
    s.estimator = Estimator(estimator_->currentData().toInt());
    s.tau_grid = grid_->currentData().toString();
    s.method = EmdMethod(method_->currentData().toInt());
    s.rule = StopRule(rule_->currentData().toInt());
    s.sd_threshold = sd_->value();
    s.max_imfs = maxImfs_->value();
    s.ensemble_trials = trials_->value();
    s.noise = NoiseMethod(noise_->currentData().toInt());
    s.display = DisplayUnits(units_->currentData().toInt());
    return s;
}

void SettingsPanel::setSettings(const AnalysisSettings& s) {
    loading_ = true;
    selectData(estimator_, int(s.estimator));
    selectData(grid_, s.tau_grid);
    selectData(method_, int(s.method));
    selectData(rule_, int(s.rule));
    sd_->setValue(s.sd_threshold);
    maxImfs_->setValue(s.max_imfs);
    trials_->setValue(s.ensemble_trials);
    selectData(noise_, int(s.noise));
    selectData(units_, int(s.display));
    loading_ = false;
}

void SettingsPanel::setDataset(const DatasetPtr& ds) {
    loading_ = true;
    axis_->clear();
    if (ds) {
        for (const auto& c : ds->recording.channels)
            axis_->addItem(QStringLiteral("%1 [%2]").arg(QString::fromStdString(c.name),
                QString::fromUtf8(unit_name(c.unit).data(), int(unit_name(c.unit).size()))));
        axis_->setCurrentIndex(ds->axis);
    }
    axis_->setEnabled(ds && ds->recording.channels.size() > 1);
    loading_ = false;
}

int SettingsPanel::axis() const { return std::max(0, axis_->currentIndex()); }

void SettingsPanel::setAxis(int axis) {
    if (axis < 0 || axis >= axis_->count() || axis == axis_->currentIndex()) return;
    loading_ = true;
    axis_->setCurrentIndex(axis);
    loading_ = false;
}

void SettingsPanel::setBusy(bool busy) {
    cancel_->setEnabled(busy);
    if (!busy) setProgress(QString(), -1);
}

void SettingsPanel::setProgress(const QString& stage, double fraction) {
    if (fraction < 0) {
        setBarValue(bar_, 0);
        stage_->setText(stage.isEmpty() ? tr("idle") : stage);
        return;
    }
    setBarValue(bar_, int(std::clamp(fraction, 0.0, 1.0) * 1000));
    stage_->setText(QStringLiteral("%1 — %2 %").arg(stage).arg(int(fraction * 100)));
}

} // namespace gp::ui
