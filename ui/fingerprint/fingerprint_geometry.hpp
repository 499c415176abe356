#pragma once
// The fingerprint's geometry from a ViewState, as plain vtkPolyData: no renderer, no GL, so it
// is tested on its own. The scene wraps each in a mapper and an actor. Points lie in the world
// box of fingerprint_view_state.hpp (x: log10 tau, y: level, z: log10 AV); NaN samples leave holes.
#include <vtkSmartPointer.h>

class vtkLookupTable;
class vtkPolyData;

namespace gp::ui::fingerprint {

struct ViewState;

// The AV surface: one point per finite sample with its log10 AV as point scalar
// ("log10_avar"), a quad per grid cell (a triangle where one corner is missing).
vtkSmartPointer<vtkPolyData> surfaceGeometry(const ViewState& s);
// The AV curves of levels first..last (inclusive) as polylines lifted `lift` above the surface;
// a NaN gap splits a curve.
vtkSmartPointer<vtkPolyData> levelCurvesGeometry(const ViewState& s, int first, int last,
                                                 double lift);
// The ridge (the minimum or maximum per level) in level order, `lift` above the surface: its
// points, and one polyline through them when there are at least two.
vtkSmartPointer<vtkPolyData> ridgeGeometry(const ViewState& s, double lift);
// The colour map: viridis, or a blue-white-red map for signed data (differences).
vtkSmartPointer<vtkLookupTable> colorMap(bool diverging, double lo, double hi);

}   // namespace gp::ui::fingerprint
