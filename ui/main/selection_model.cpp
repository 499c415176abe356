#include "main/selection_model.hpp"

namespace gp::ui {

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

} // namespace gp::ui
