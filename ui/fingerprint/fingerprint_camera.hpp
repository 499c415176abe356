#pragma once
// Camera presets of the fingerprint scene and a copy of a camera (linked views, exports).
#include "fingerprint_scene.hpp"
#include "fingerprint_view.hpp"

#include <vtkCamera.h>

class vtkRenderer;

namespace gp::ui::fingerprint {

// Pans and dollies the camera until the projected data box fills the target rectangle (NDC).
void fitBox(vtkCamera* cam, const double b[6], double aspect, double x0, double x1, double y0,
            double y1);
// Iso, top or side view of the state's box, framed for `aspect` (width / height).
void presetCamera(vtkRenderer* ren, const ViewState& s, FingerprintView::Preset p, double aspect);

struct CameraState {
    double pos[3], fp[3], up[3], angle, scale;
    int parallel;
    double wc[2];
    void read(vtkCamera* c) {
        c->GetPosition(pos);
        c->GetFocalPoint(fp);
        c->GetViewUp(up);
        angle = c->GetViewAngle();
        scale = c->GetParallelScale();
        parallel = c->GetParallelProjection();
        c->GetWindowCenter(wc);
    }
    void write(vtkCamera* c) const {
        c->SetPosition(pos);
        c->SetFocalPoint(fp);
        c->SetViewUp(up);
        c->SetViewAngle(angle);
        c->SetParallelScale(scale);
        c->SetParallelProjection(parallel);
        c->SetWindowCenter(wc[0], wc[1]);
    }
    bool operator==(const CameraState& o) const {
        for (int i = 0; i < 3; ++i)
            if (pos[i] != o.pos[i] || fp[i] != o.fp[i] || up[i] != o.up[i]) return false;
        return angle == o.angle && scale == o.scale && parallel == o.parallel && wc[0] == o.wc[0] &&
               wc[1] == o.wc[1];
    }
};

}   // namespace gp::ui::fingerprint
