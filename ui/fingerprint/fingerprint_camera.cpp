#include "fingerprint_camera.hpp"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace gp::ui::fingerprint {

void fitBox(vtkCamera* cam, const double b[6], double aspect, double x0, double x1, double y0,
            double y1) {
    for (int iter = 0; iter < 6; ++iter) {
        vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
        double mnx = 1e300, mxx = -1e300, mny = 1e300, mxy = -1e300;
        for (int c = 0; c < 8; ++c) {
            const double in[4] = {b[c & 1 ? 1 : 0], b[c & 2 ? 3 : 2], b[c & 4 ? 5 : 4], 1.0};
            double out[4];
            m->MultiplyPoint(in, out);
            if (out[3] <= 1e-9) continue;
            const double x = out[0] / out[3], y = out[1] / out[3];
            mnx = std::min(mnx, x);
            mxx = std::max(mxx, x);
            mny = std::min(mny, y);
            mxy = std::max(mxy, y);
        }
        if (mnx > mxx) return;
        double dop[3], up[3], right[3];
        cam->GetDirectionOfProjection(dop);
        cam->GetViewUp(up);
        vtkMath::Cross(dop, up, right);
        vtkMath::Normalize(right);
        vtkMath::Cross(right, dop, up);
        vtkMath::Normalize(up);
        const double halfH =
            cam->GetParallelProjection()
                ? cam->GetParallelScale()
                : cam->GetDistance() *
                      std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle() / 2.0));
        const double halfW = halfH * aspect;
        const double dx = ((mnx + mxx) / 2.0 - (x0 + x1) / 2.0) * halfW;
        const double dy = ((mny + mxy) / 2.0 - (y0 + y1) / 2.0) * halfH;
        double pos[3], fp[3];
        cam->GetPosition(pos);
        cam->GetFocalPoint(fp);
        for (int i = 0; i < 3; ++i) {
            pos[i] += dx * right[i] + dy * up[i];
            fp[i] += dx * right[i] + dy * up[i];
        }
        cam->SetPosition(pos);
        cam->SetFocalPoint(fp);
        const double f = std::max((mxx - mnx) / (x1 - x0), (mxy - mny) / (y1 - y0));
        if (f <= 0.0) return;
        if (cam->GetParallelProjection())
            cam->SetParallelScale(cam->GetParallelScale() * f);
        else
            cam->Dolly(1.0 / f);
    }
}

void presetCamera(vtkRenderer* ren, const ViewState& s, FingerprintView::Preset p, double aspect) {
    vtkCamera* cam = ren->GetActiveCamera();
    const double cx = kWidth / 2.0, cy = s.hasData ? s.depth() / 2.0 : kDepth / 2.0,
                 cz = kHeight / 2.0;
    std::array<double, 3> dir{}, up{0.0, 0.0, 1.0};
    bool parallel = false;
    switch (p) {
        case FingerprintView::Preset::Iso:
            dir = {0.75, -1.0, 0.70};
            break;
        case FingerprintView::Preset::Top:
            dir = {0.0, 0.0, 1.0};
            up = {0.0, 1.0, 0.0};
            parallel = true;
            break;
        case FingerprintView::Preset::Side:
            dir = {0.0, -1.0, 0.0};
            parallel = true;
            break;
    }
    cam->SetFocalPoint(cx, cy, cz);
    cam->SetPosition(cx + dir[0] * 30.0, cy + dir[1] * 30.0, cz + dir[2] * 30.0);
    cam->SetViewUp(up[0], up[1], up[2]);
    cam->SetViewAngle(30.0);
    cam->SetWindowCenter(0.0, 0.0);
    cam->SetParallelProjection(parallel);
    const double b[6] = {0.0, kWidth, 0.0, s.hasData ? s.depth() : kDepth, 0.0, kHeight};
    ren->ResetCamera(b);
    if (!(aspect > 0.0)) aspect = 1.5;
    // Target rectangle in NDC: room for the title (top), the scalar bar (right) and axis labels.
    if (p == FingerprintView::Preset::Iso)
        fitBox(cam, b, aspect, -0.84, 0.60, -0.78, 0.66);
    else
        fitBox(cam, b, aspect, -0.72, 0.55, -0.68, 0.62);
    ren->ResetCameraClippingRange(b);
}

}   // namespace gp::ui::fingerprint
