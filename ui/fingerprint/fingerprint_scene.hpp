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

#include "fingerprint_view_state.hpp"

class vtkActor;
class vtkCoordinate;
class vtkCubeAxesActor;
class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace gp::ui::fingerprint {

struct Scene {
    vtkSmartPointer<vtkRenderer> ren = vtkSmartPointer<vtkRenderer>::New();
    vtkSmartPointer<vtkLookupTable> lut;
    vtkSmartPointer<vtkActor> surface;
    vtkSmartPointer<vtkActor> hoverMarker;
    vtkSmartPointer<vtkTextActor> hoverText;
    vtkSmartPointer<vtkTextActor> zTitle;   // placed above the z axis each frame (see placeZTitle)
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

}   // namespace gp::ui::fingerprint
