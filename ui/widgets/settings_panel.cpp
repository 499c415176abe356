#include "widgets/settings_panel.hpp"

#include "gyroprint/allan/tau_grid.hpp"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QToolButton>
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

// One integer field of a form: named for tests, ranged, explained.
QSpinBox* addSpin(QFormLayout* form, QWidget* parent, const QString& label, const char* name,
                  int lo, int hi, const QString& tip) {
    auto* b = new QSpinBox(parent);
    b->setObjectName(QLatin1String(name));
    b->setRange(lo, hi);
    if (!tip.isEmpty()) b->setToolTip(tip);
    form->addRow(label, b);
    return b;
}
}   // namespace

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
    for (auto e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Hdev,
                   Estimator::Ohdev, Estimator::Tdev, Estimator::Totdev})
        estimator_->addItem(estimatorLabel(e), int(e));
    form->addRow(tr("&Estimator:"), estimator_);
    grid_ = new QComboBox(this);
    grid_->setObjectName(QStringLiteral("tauGridCombo"));
    grid_->addItem(tr("Octave (1, 2, 4, …)"), QStringLiteral("octave"));
    grid_->addItem(tr("Decade (1, 2, 4, 10, …)"), QStringLiteral("decade"));
    grid_->addItem(tr("10 per decade"), QStringLiteral("per-decade:10"));
    grid_->addItem(tr("20 per decade"), QStringLiteral("per-decade:20"));
    grid_->addItem(tr("All τ (slow)"), QStringLiteral("all"));
    form->addRow(tr("&Tau grid:"), grid_);
    method_ = new QComboBox(this);
    method_->setObjectName(QStringLiteral("methodCombo"));
    for (auto m : {EmdMethod::Emd, EmdMethod::Eemd, EmdMethod::Ceemdan})
        method_->addItem(methodLabel(m), int(m));
    form->addRow(tr("EMD &method:"), method_);
    rule_ = new QComboBox(this);
    rule_->setObjectName(QStringLiteral("stopRuleCombo"));
    for (auto r : {StopRule::FixedThenImf, StopRule::SdWithImfCondition, StopRule::Sd,
                   StopRule::SNumber, StopRule::FixedSifts, StopRule::Rilling})
        rule_->addItem(stopRuleLabel(r), int(r));
    form->addRow(tr("&Stop criterion:"), rule_);
    sd_ = new QDoubleSpinBox(this);
    sd_->setObjectName(QStringLiteral("sdSpin"));
    sd_->setRange(0.01, 1.0);
    sd_->setSingleStep(0.05);
    sd_->setDecimals(2);
    sd_->setToolTip(tr("Sifting stops when SD falls below this (the paper: 0.2–0.3)"));
    form->addRow(tr("S&D threshold:"), sd_);
    maxImfs_ = addSpin(form, this, tr("Max &IMFs:"), "maxImfsSpin", 0, 40, {});
    maxImfs_->setSpecialValueText(tr("automatic"));
    trials_ = addSpin(form, this, tr("Ensemble trials:"), "trialsSpin", 1, 1000,
                      tr("Ensemble trials (EEMD/CEEMDAN)"));
    noise_ = new QComboBox(this);
    noise_->addItem(tr("Weighted fit"), int(NoiseMethod::Fit));
    noise_->addItem(tr("Slope read-off"), int(NoiseMethod::Slope));
    form->addRow(tr("&Coefficients:"), noise_);
    // Taus the level-0 coefficients may use (gyroprint-cli --tau-min / --tau-max).
    auto tauLimit = [&](const char* name, const QString& tip) {
        auto* b = new QDoubleSpinBox(this);
        b->setObjectName(QLatin1String(name));
        b->setRange(0, 1e7);
        b->setDecimals(4);
        b->setSingleStep(0.1);
        b->setSuffix(tr(" s"));
        b->setSpecialValueText(tr("automatic"));
        b->setToolTip(tip);
        return b;
    };
    tauMin_ = tauLimit("tauMinSpin",
                       tr("Shortest τ the level-0 coefficients may use (s); automatic: the curve's "
                          "first τ, without a low-pass filter's shallow start or a tone's taus"));
    tauMax_ = tauLimit(
        "tauMaxSpin",
        tr("Longest τ the level-0 coefficients may use (s); automatic: the curve's last τ"));
    form->addRow(tr("Coeff. τ mi&n:"), tauMin_);
    form->addRow(tr("Coeff. τ ma&x:"), tauMax_);
    units_ = new QComboBox(this);
    units_->setObjectName(QStringLiteral("unitsCombo"));
    units_->addItem(tr("IEEE (°/h, °/√h, …)"), int(DisplayUnits::Ieee));
    units_->addItem(tr("SI (rad/s, rad/√s, …)"), int(DisplayUnits::Si));
    form->addRow(tr("&Display units:"), units_);
    v->addLayout(form);

    advancedToggle_ = new QToolButton(this);
    advancedToggle_->setObjectName(QStringLiteral("advancedToggle"));
    advancedToggle_->setText(tr("Advanced EMD settings"));
    advancedToggle_->setCheckable(true);
    advancedToggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    advancedToggle_->setArrowType(Qt::RightArrow);
    advancedToggle_->setAutoRaise(true);
    v->addWidget(advancedToggle_);
    advanced_ = new QWidget(this);
    advanced_->setObjectName(QStringLiteral("advancedSettings"));
    auto* adv = new QFormLayout(advanced_);
    adv->setContentsMargins(0, 0, 0, 0);
    adv->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    fixedSifts_ = addSpin(adv, advanced_, tr("Fixed sifts:"), "fixedSiftsSpin", 1, 1000,
                          tr("Sifts per IMF with the fixed-count stop criterion"));
    sNumber_ = addSpin(adv, advanced_, tr("S number:"), "sNumberSpin", 1, 100,
                       tr("S-number criterion: consecutive sifts with unchanged extrema and "
                          "zero-crossing counts"));
    maxSifts_ = addSpin(adv, advanced_, tr("Max sifts per IMF:"), "maxSiftsSpin", 1, 100000,
                        tr("Cap on sifts per IMF for the SD, S-number and Rilling criteria (the "
                           "result says when it was hit)"));
    spline_ = new QComboBox(advanced_);
    spline_->setObjectName(QStringLiteral("splineCombo"));
    spline_->addItem(tr("Natural"), int(SplineKind::Natural));
    spline_->addItem(tr("Not-a-knot"), int(SplineKind::NotAKnot));
    spline_->setToolTip(tr("End condition of the envelope splines"));
    adv->addRow(tr("Spline ends:"), spline_);
    ensembleNoise_ = new QDoubleSpinBox(advanced_);
    ensembleNoise_->setObjectName(QStringLiteral("ensembleNoiseSpin"));
    ensembleNoise_->setRange(0.001, 5.0);
    ensembleNoise_->setDecimals(3);
    ensembleNoise_->setSingleStep(0.05);
    ensembleNoise_->setSuffix(tr(" × σ"));
    ensembleNoise_->setToolTip(
        tr("EEMD/CEEMDAN: standard deviation of the added white noise, relative to the signal's"));
    adv->addRow(tr("Ensemble noise:"), ensembleNoise_);
    seed_ = new QLineEdit(advanced_);
    seed_->setObjectName(QStringLiteral("seedEdit"));
    seed_->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), seed_));
    seed_->setToolTip(tr("EEMD/CEEMDAN: seed of the added noise (same seed, same result)"));
    adv->addRow(tr("Ensemble seed:"), seed_);
    advanced_->setVisible(false);
    v->addWidget(advanced_);
    connect(advancedToggle_, &QToolButton::toggled, this, [this](bool on) {
        advanced_->setVisible(on);
        advancedToggle_->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });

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
    stage_->setTextFormat(Qt::PlainText);   // names the recording
    stage_->setObjectName(QStringLiteral("stageLabel"));
    stage_->setWordWrap(true);
    v->addWidget(stage_);
    v->addStretch(1);

    setSettings(AnalysisSettings{});
    auto changed = [this] {
        if (!loading_) emit settingsChanged();
    };
    for (QComboBox* c : {estimator_, grid_, method_, rule_, noise_, spline_})
        connect(c, &QComboBox::currentIndexChanged, this, changed);
    for (QComboBox* c : {method_, rule_})
        connect(c, &QComboBox::currentIndexChanged, this, [this] { updateEnabled(); });
    for (QSpinBox* b : {fixedSifts_, sNumber_, maxSifts_})
        connect(b, &QSpinBox::valueChanged, this, changed);
    connect(ensembleNoise_, &QDoubleSpinBox::valueChanged, this, changed);
    for (QDoubleSpinBox* b : {tauMin_, tauMax_})
        connect(b, &QDoubleSpinBox::valueChanged, this, changed);
    connect(seed_, &QLineEdit::editingFinished, this, changed);
    // Long entries ("Overlapping Allan (OADEV)") must not set the dock's minimum width: the
    // main layout has to fit 1280 px with every panel open. Tooltips give the full text.
    for (QComboBox* c : {axis_, estimator_, grid_, method_, rule_, noise_, units_}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(12);
        connect(c, &QComboBox::currentTextChanged, c, [c](const QString& t) { c->setToolTip(t); });
    }
    connect(units_, &QComboBox::currentIndexChanged, this, [this] {
        if (!loading_) emit displayUnitsChanged();
    });
    connect(sd_, &QDoubleSpinBox::valueChanged, this, changed);
    connect(maxImfs_, &QSpinBox::valueChanged, this, changed);
    connect(trials_, &QSpinBox::valueChanged, this, changed);
    connect(axis_, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (!loading_ && i >= 0) emit axisChanged(i);
    });
    connect(run_, &QPushButton::clicked, this, &SettingsPanel::runRequested);
    connect(cancel_, &QPushButton::clicked, this, &SettingsPanel::cancelRequested);
}

static void selectData(QComboBox* c, const QVariant& v) {
    const int i = c->findData(v);
    if (i >= 0) c->setCurrentIndex(i);
}

void SettingsPanel::setTauLimit(int which, double seconds) {
    QDoubleSpinBox* b = which == 0 ? tauMin_ : tauMax_;
    b->setValue(seconds > 0 ? std::max(seconds, std::pow(10.0, -b->decimals())) : 0.0);
}

AnalysisSettings SettingsPanel::settings() const {
    AnalysisSettings s = base_;
    EmdavSettings& e = s.emdav;
    e.estimator = Estimator(estimator_->currentData().toInt());
    try {
        e.taus = parse_tau_grid(grid_->currentData().toString().toStdString());
    } catch (const std::exception&) {
        e.taus = TauGridSpec{};   // the combo only holds grids parse_tau_grid wrote
    }
    e.method = EmdMethod(method_->currentData().toInt());
    e.emd.rule = StopRule(rule_->currentData().toInt());
    e.emd.sd_threshold = sd_->value();
    e.emd.max_imfs = maxImfs_->value();
    e.ensemble.trials = trials_->value();
    e.noise_method = NoiseMethod(noise_->currentData().toInt());
    e.tau_min_s = tauMin_->value();
    e.tau_max_s = tauMax_->value();
    s.display = DisplayUnits(units_->currentData().toInt());
    e.emd.fixed_sifts = fixedSifts_->value();
    e.emd.s_number = sNumber_->value();
    e.emd.max_sifts = maxSifts_->value();
    e.emd.spline = SplineKind(spline_->currentData().toInt());
    e.ensemble.noise_amplitude = ensembleNoise_->value();
    bool ok = false;
    const qulonglong seed = seed_->text().toULongLong(&ok);
    if (ok) e.ensemble.seed = seed;
    return s;
}

void SettingsPanel::setSettings(const AnalysisSettings& s) {
    loading_ = true;
    base_ = s;
    const EmdavSettings& e = s.emdav;
    selectData(estimator_, int(e.estimator));
    // A grid the combo does not offer (an explicit tau list from a results file) gets its own
    // entry, so the panel shows, and re-runs with, what the file was analysed with.
    const QString grid = QString::fromStdString(tau_grid_text(e.taus));
    if (grid_->findData(grid) < 0)
        grid_->addItem(e.taus.kind == TauGridKind::Explicit ? tr("From file: m = %1").arg(grid)
                                                            : tr("From file: %1").arg(grid),
                       grid);
    selectData(grid_, grid);
    selectData(method_, int(e.method));
    selectData(rule_, int(e.emd.rule));
    sd_->setValue(e.emd.sd_threshold);
    maxImfs_->setValue(e.emd.max_imfs);
    trials_->setValue(e.ensemble.trials);
    selectData(noise_, int(e.noise_method));
    tauMin_->setValue(e.tau_min_s);
    tauMax_->setValue(e.tau_max_s);
    selectData(units_, int(s.display));
    fixedSifts_->setValue(e.emd.fixed_sifts);
    sNumber_->setValue(e.emd.s_number);
    maxSifts_->setValue(e.emd.max_sifts);
    selectData(spline_, int(e.emd.spline));
    ensembleNoise_->setValue(e.ensemble.noise_amplitude);
    seed_->setText(QString::number(e.ensemble.seed));
    const EmdavSettings d;
    const bool nonDefault = e.emd.fixed_sifts != d.emd.fixed_sifts ||
                            e.emd.s_number != d.emd.s_number ||
                            e.emd.max_sifts != d.emd.max_sifts || e.emd.spline != d.emd.spline ||
                            e.ensemble.noise_amplitude != d.ensemble.noise_amplitude ||
                            e.ensemble.seed != d.ensemble.seed;
    if (nonDefault) advancedToggle_->setChecked(true);   // never hide a setting that matters
    updateEnabled();
    loading_ = false;
}

void SettingsPanel::updateEnabled() {
    const auto rule = StopRule(rule_->currentData().toInt());
    const auto method = EmdMethod(method_->currentData().toInt());
    fixedSifts_->setEnabled(rule == StopRule::FixedSifts || rule == StopRule::FixedThenImf);
    sNumber_->setEnabled(rule == StopRule::SNumber);
    maxSifts_->setEnabled(rule != StopRule::FixedSifts);
    ensembleNoise_->setEnabled(method != EmdMethod::Emd);
    seed_->setEnabled(method != EmdMethod::Emd);
}

void SettingsPanel::setDataset(const DatasetPtr& ds) {
    loading_ = true;
    axis_->clear();
    if (ds) {
        for (const auto& c : ds->recording.channels)
            axis_->addItem(QStringLiteral("%1 [%2]").arg(
                QString::fromStdString(c.name),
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

}   // namespace gp::ui
