#pragma once
// The fingerprint's VTK scene: one renderer holding the surface, the level curves, the ridge,
// the highlighted level, axes, colour bar and titles, built from a ViewState. The on-screen view
// keeps one Scene and updates only what a setter changed (the highlight, the colour range);
// exports build their own from a snapshot of the state.
#include <vtkSmartPointer.h>

#include <QColor>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>

#include "fingerprint_data.hpp"

class vtkActor;
class vtkCoordinate;
class vtkCubeAxesActor;
class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace gp::ui::fingerprint {

// World-space box the surface is scaled into: width (log10 tau) x depth (level) x height (AV).
constexpr double kWidth = 10.0;
constexpr double kDepth = 6.5;
constexpr double kHeight = 5.6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Everything the scene is built from (shared between the on-screen and the export scene).
struct ViewState {
    FingerprintData data;
    bool hasData = false;
    double colorLo = 0.0;
    double colorHi = 1.0;
    int highlight = -1;
    bool axes = true;
    QColor bgBottom = QColor(0x10, 0x14, 0x1b);
    QColor bgTop = QColor(0x2b, 0x34, 0x42);
    // Data -> world mapping.
    double xmin = 0.0, xmax = 1.0, zmin = 0.0, zmax = 1.0;
    double sx = 1.0, sy = 1.0, sz = 1.0;

    int taus() const { return static_cast<int>(data.log10_tau.size()); }
    double value(int level, int i) const
    {
        const std::size_t k = static_cast<std::size_t>(level) * data.log10_tau.size()
            + static_cast<std::size_t>(i);
        return k < data.log10_avar.size() ? data.log10_avar[k] : kNaN;
    }
    double X(double lt) const { return (lt - xmin) * sx; }
    // Level 0 (original signal) at the front edge, IMF levels going back.
    double Y(double level) const { return level * sy; }
    double levelOfY(double y) const { return y / sy; }
    double Z(double la) const { return (la - zmin) * sz; }
    double depth() const { return Y(std::max(1, data.levels - 1)); }

    // Surface height (world z) for a level at an arbitrary log10 tau, linear in log10 tau.
    double surfaceZ(int level, double lt) const
    {
        const auto& x = data.log10_tau;
        const int n = taus();
        if (n == 0 || level < 0 || level >= data.levels)
            return kNaN;
        const auto it = std::lower_bound(x.begin(), x.end(), lt);
        int hi = static_cast<int>(it - x.begin());
        if (hi <= 0)
            return Z(value(level, 0));
        if (hi >= n)
            return Z(value(level, n - 1));
        const int lo = hi - 1;
        const double a = value(level, lo), b = value(level, hi);
        if (!std::isfinite(a))
            return std::isfinite(b) ? Z(b) : kNaN;
        if (!std::isfinite(b))
            return Z(a);
        const double f = (lt - x[lo]) / (x[hi] - x[lo]);
        return Z(a + (b - a) * f);
    }
};

struct Scene {
    vtkSmartPointer<vtkRenderer> ren = vtkSmartPointer<vtkRenderer>::New();
    vtkSmartPointer<vtkLookupTable> lut;
    vtkSmartPointer<vtkActor> surface;
    vtkSmartPointer<vtkActor> hoverMarker;
    vtkSmartPointer<vtkTextActor> hoverText;
    vtkSmartPointer<vtkTextActor> zTitle; // placed above the z axis each frame (see placeZTitle)
    vtkSmartPointer<vtkCoordinate> zTitleAnchor;
    vtkSmartPointer<vtkCubeAxesActor> axes;
    vtkSmartPointer<vtkScalarBarActor> colorBar;   // moved left each frame if its title needs it
    std::array<std::string, 3> axisTitles;
    std::array<bool, 3> axisShown{true, true, true};
    double box[6] = {0, 1, 0, 1, 0, 1};
    double fontScale = 1.0;

    // The highlighted level's tube and its legend entry (replaced alone by setHighlight).
    vtkSmartPointer<vtkActor> highlightTube;
    vtkSmartPointer<vtkTextActor> highlightLegend;

    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Every prop from the state; `interactive` adds the hover marker and read-out.
    void rebuild(const ViewState& s, double fs, bool interactive);
    // Only the highlighted level (tube and legend) from s.highlight.
    void setHighlight(const ViewState& s);
    // Only the colour mapping and the colour bar's ticks from s.colorLo/colorHi.
    void setColorRange(const ViewState& s);
    // Only the gradient background from s.bgBottom/bgTop.
    void setBackground(const ViewState& s);

private:
    void placeZTitle();
    void placeBar();
    void addEmptyMessage();
    void addColorMap(const ViewState& s);
    void addSurface(const ViewState& s);
    void addLevelCurves(const ViewState& s);
    void addRidge(const ViewState& s);
    void addAxes(const ViewState& s);
    void addColorBar(const ViewState& s);
    void addTitles(const ViewState& s);
    void addHover();
};

} // namespace gp::ui::fingerprint
