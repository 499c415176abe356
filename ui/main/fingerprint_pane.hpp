#pragma once
// The fingerprint panel: the VTK FingerprintView (or, in a build without VTK, a flat heat
// map) with camera presets and a hover/click read-out of level, tau, AV and ADEV.
#include <QWidget>
#include <functional>

#include "session/surface_grid.hpp"

QT_BEGIN_NAMESPACE
class QLabel;
class QToolButton;
QT_END_NAMESPACE

namespace gp::ui {

class FingerprintView;
class HeatmapView;

class FingerprintPane : public QWidget {
    Q_OBJECT
public:
    explicit FingerprintPane(QWidget* parent = nullptr);
    void setSurface(const SurfaceGrid& g, const QString& title);
    void clear();
    bool hasSurface() const { return !grid_.empty(); }
    const SurfaceGrid& surface() const { return grid_; }
    void setColorRange(double lo, double hi);
    std::pair<double, double> dataRange() const;
    void setHighlightedLevel(int level);
    int highlightedLevel() const { return highlighted_; }
    void linkCamera(FingerprintPane* other);
    void resetCamera();
    QImage renderImage(QSize size);
    // renderImage of the view as it is now, runnable on any thread (the 3D view renders a
    // snapshot offscreen); empty where only the GUI thread can render (the heat-map build).
    std::function<QImage(QSize)> detachedRenderer() const;
    // The widget whose pixels QWidget::grab() cannot capture (the GL view), or nullptr.
    QWidget* glWidget() const;
    FingerprintView* vtkView() const { return vtk_; }

signals:
    void levelPicked(int level);
    void presetApplied();   // Reset / Iso / Top / Side pressed (the camera jumped)

private:
    void hovered(int level, double tau, double avar);
    FingerprintView* vtk_ = nullptr;
    HeatmapView* heat_ = nullptr;
    QLabel* readout_;
    SurfaceGrid grid_;
    QString title_;
    int highlighted_ = -1;
};

}   // namespace gp::ui
