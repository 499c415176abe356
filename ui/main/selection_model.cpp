#include "main/selection_model.hpp"

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/panels.hpp"
#include "widgets/coefficient_table.hpp"

namespace gp::ui {

void SelectionModel::connectPanels(const Panels& p) {
    connectView(p.fingerprint, &FingerprintPane::levelPicked,
                &FingerprintPane::setHighlightedLevel);
    connectView(p.adev, &AdevChart::levelSelected, &AdevChart::setHighlightedLevel);
    connectView(p.coeffs, &CoefficientCharts::levelSelected,
                &CoefficientCharts::setHighlightedLevel);
    // The IMF viewer always shows one level: "none" keeps the one it shows.
    connectView(p.imf, &ImfViewer::levelSelected, [imf = p.imf](int l) {
        if (l >= 0) imf->setHighlightedLevel(l);
    });
    connectView(p.share, &NoiseShareChart::levelSelected, &NoiseShareChart::setHighlightedLevel);
    connectView(p.table, &CoefficientTable::levelSelected, &CoefficientTable::setHighlightedLevel);
    connect(this, &SelectionModel::levelChanged, p.notes, &CoefficientNotes::setLevel);
    connectView(p.compare, &CompareView::levelSelected, &CompareView::setHighlightedLevel);
}

SelectionModel::SelectionModel(QObject* parent) : QObject(parent) {}

void SelectionModel::setDataset(int id) {
    if (id == dataset_) return;
    dataset_ = id;
    emit datasetChanged(id);
}

void SelectionModel::setAxis(int axis) {
    if (axis == axis_) return;
    axis_ = axis;
    emit axisChanged(axis);
}

void SelectionModel::setLevel(int level) {
    if (announcing_ || level == level_) return;
    level_ = level;
    announce();
}

void SelectionModel::reannounceLevel(int levelCount) {
    if (announcing_) return;
    if (levelCount >= 0 && level_ >= levelCount) level_ = -1;
    announce();
}

void SelectionModel::announce() {
    announcing_ = true;
    emit levelChanged(level_);
    announcing_ = false;
}

}   // namespace gp::ui
