#pragma once
// Analysis settings, axis choice, Run/Cancel and the progress bar with the current stage.
#include <QWidget>

#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QLineEdit;
class QToolButton;
class QPushButton;
class QProgressBar;
class QLabel;
QT_END_NAMESPACE

namespace gp::ui {

class SettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SettingsPanel(QWidget* parent = nullptr);
    AnalysisSettings settings() const;
    void setSettings(const AnalysisSettings& s);
    void setDataset(const DatasetPtr& ds);   // fills the axis list
    int axis() const;
    void setAxis(int axis);   // without emitting axisChanged
    // Sets "Coeff. τ min" (which 0) or "Coeff. τ max" (1) as if typed (s, 0 = automatic).
    void setTauLimit(int which, double seconds);
    void setBusy(bool busy);
    void setProgress(const QString& stage, double fraction);   // fraction < 0: idle

    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return bar_; }
    QLabel* stageLabel() const { return stage_; }

signals:
    void settingsChanged();
    void displayUnitsChanged();
    void axisChanged(int axis);
    void runRequested();
    void cancelRequested();

private:
    void updateEnabled();

    QComboBox *axis_, *estimator_, *grid_, *method_, *rule_, *noise_, *units_;
    QDoubleSpinBox* sd_;
    QDoubleSpinBox *tauMin_, *tauMax_;   // level-0 coefficient taus, 0 = automatic
    QSpinBox *maxImfs_, *trials_;
    // Advanced EMD settings (folded away by default): every field a results file can carry,
    // so a reopened CLI session is shown and re-run with exactly its settings.
    QToolButton* advancedToggle_;
    QWidget* advanced_;
    QSpinBox *fixedSifts_, *sNumber_, *maxSifts_;
    QComboBox* spline_;
    QDoubleSpinBox* ensembleNoise_;
    QLineEdit* seed_;
    // Fields without a widget (Rilling thresholds, local refinement, an explicit tau list)
    // come back from the last setSettings unchanged.
    AnalysisSettings base_;
    QPushButton *run_, *cancel_;
    QProgressBar* bar_;
    QLabel* stage_;
    bool loading_ = false;
};

}   // namespace gp::ui
