#include "fingerprint_scene.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTubeFilter.h>

#include <cmath>
#include <vector>

#include "fingerprint_geometry.hpp"
#include "fingerprint_text.hpp"

namespace gp::ui::fingerprint {

namespace {

vtkSmartPointer<vtkActor> makeActor(vtkAlgorithmOutput* port) {
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputConnection(port);
    m->ScalarVisibilityOff();
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(m);
    return a;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* pd) {
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputData(pd);
    m->ScalarVisibilityOff();
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(m);
    return a;
}

void setLook(vtkActor* a, const std::array<double, 3>& rgb, double ambient, double diffuse,
             double specular) {
    auto* p = a->GetProperty();
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetAmbient(ambient);
    p->SetDiffuse(diffuse);
    p->SetSpecular(specular);
    p->SetSpecularPower(30.0);
}

}   // namespace

Scene::Scene() {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        static_cast<Scene*>(self)->placeZTitle();
        static_cast<Scene*>(self)->placeBar();
    });
    ren->AddObserver(vtkCommand::StartEvent, cb);
}

Scene::~Scene() = default;

// vtkCubeAxesActor's 2D-mode Z title collides with its tick labels, so the z title is drawn as
// a horizontal caption just above the top of the vertical box edge that is leftmost on screen
// (the edge the cube axes use for Z in outer-edges fly mode).
void Scene::placeZTitle() {
    if (!zTitle || !zTitleAnchor || !axes) return;
    // An axis seen end-on (top view: z; side view: level) collapses to a point: hide it.
    double dop[3];
    ren->GetActiveCamera()->GetDirectionOfProjection(dop);
    const bool zOn = std::abs(dop[2]) < 0.97, yOn = std::abs(dop[1]) < 0.97,
               xOn = std::abs(dop[0]) < 0.97;
    // (In 2D mode the labels and titles are overlays that ignore *AxisVisibility.)
    const std::array<bool, 3> on{xOn, yOn, zOn};
    for (int i = 0; i < 3; ++i) {
        if (axisShown[i] == on[i]) continue;
        axisShown[i] = on[i];
        const std::string& t = on[i] ? axisTitles[i] : std::string();
        switch (i) {
            case 0:
                axes->SetXAxisVisibility(on[i]);
                axes->SetXAxisLabelVisibility(on[i]);
                axes->SetXTitle(t.c_str());
                break;
            case 1:
                axes->SetYAxisVisibility(on[i]);
                axes->SetYAxisLabelVisibility(on[i]);
                axes->SetYTitle(t.c_str());
                break;
            default:
                axes->SetZAxisVisibility(on[i]);
                axes->SetZAxisLabelVisibility(on[i]);
                break;
        }
    }
    zTitle->SetVisibility(zOn);
    double best = 1e300, bx = 0.0, by = 0.0;
    for (int c = 0; c < 4; ++c) {
        const double x = box[c & 1 ? 1 : 0], y = box[c & 2 ? 3 : 2];
        ren->SetWorldPoint(x, y, box[5], 1.0);
        ren->WorldToDisplay();
        const double* dp = ren->GetDisplayPoint();
        if (dp[0] < best) {
            best = dp[0];
            bx = x;
            by = y;
        }
    }
    zTitleAnchor->SetValue(bx, by, box[5]);
}

// The colour bar sits at 88.5 % of the width; in a narrow view its title ("log10 AV" over
// the unit) is wider than the space to the right edge and was clipped. Measure the title and

void Scene::placeBar() {
    if (!colorBar) return;
    const int* vp = ren->GetSize();
    if (!vp || vp[0] < 50) return;
    vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
    const int dpi = ren->GetRenderWindow() ? ren->GetRenderWindow()->GetDPI() : 72;
    int bb[4] = {0, 0, 0, 0};
    double titleW = 0.0;
    if (tr && colorBar->GetTitle() &&
        tr->GetBoundingBox(colorBar->GetTitleTextProperty(), colorBar->GetTitle(), bb, dpi))
        titleW = bb[1] - bb[0];
    const double boxW =
        std::min(0.10 * vp[0], static_cast<double>(colorBar->GetMaximumWidthInPixels()));
    const double need = std::max(titleW, boxW) + 6.0 * fontScale;
    const double x = std::clamp(1.0 - need / vp[0], 0.5, 0.885);
    double* pos = colorBar->GetPosition();
    if (std::abs(pos[0] - x) > 1e-4) colorBar->SetPosition(x, pos[1]);
}

void Scene::rebuild(const ViewState& s, double fs, bool interactive) {
    fontScale = fs;
    ren->RemoveAllViewProps();
    zTitle = nullptr;
    zTitleAnchor = nullptr;
    axes = nullptr;
    colorBar = nullptr;
    surface = nullptr;
    hoverMarker = nullptr;
    hoverText = nullptr;
    highlightTube = nullptr;
    highlightLegend = nullptr;
    setBackground(s);
    ren->SetUseFXAA(false);
    if (!s.hasData) {
        addEmptyMessage();
        return;
    }
    addColorMap(s);
    addSurface(s);
    addLevelCurves(s);
    addRidge(s);
    if (s.axes) addAxes(s);
    addColorBar(s);
    addTitles(s);
    setHighlight(s);
    if (interactive) addHover();
}

void Scene::setBackground(const ViewState& s) {
    ren->GradientBackgroundOn();
    const auto bottom = rgbOf(s.bgBottom), top = rgbOf(s.bgTop);
    ren->SetBackground(bottom[0], bottom[1], bottom[2]);
    ren->SetBackground2(top[0], top[1], top[2]);
}

void Scene::addEmptyMessage() {
    const double fs = fontScale;
    vtkNew<vtkTextActor> t;
    t->SetInput(label(QStringLiteral("No analysis yet")).c_str());
    styleText(t->GetTextProperty(), 26 * fs, true, kForeground, 0.85);
    t->GetTextProperty()->SetJustificationToCentered();
    t->GetTextProperty()->SetVerticalJustificationToCentered();
    t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    t->SetPosition(0.5, 0.53);
    ren->AddViewProp(t);
    vtkNew<vtkTextActor> sub;
    sub->SetInput(
        label(QStringLiteral("Run an EMDAV analysis to see the gyro fingerprint")).c_str());
    styleText(sub->GetTextProperty(), 14 * fs, false, kDim, 0.85);
    sub->GetTextProperty()->SetJustificationToCentered();
    sub->GetTextProperty()->SetVerticalJustificationToCentered();
    sub->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    sub->SetPosition(0.5, 0.45);
    ren->AddViewProp(sub);
}

void Scene::addColorMap(const ViewState& s) {
    lut = colorMap(s.data.diverging, s.colorLo, s.colorHi);
}

void Scene::addSurface(const ViewState& s) {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(surfaceGeometry(s));
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->AutoOrientNormalsOff();
    vtkNew<vtkPolyDataMapper> sm;
    sm->SetInputConnection(normals->GetOutputPort());
    sm->SetLookupTable(lut);
    sm->UseLookupTableScalarRangeOn();
    sm->SetScalarModeToUsePointData();
    sm->ScalarVisibilityOn();
    sm->InterpolateScalarsBeforeMappingOn();
    sm->SetResolveCoincidentTopologyToPolygonOffset();
    sm->SetRelativeCoincidentTopologyPolygonOffsetParameters(1.5, 1.5);
    surface = vtkSmartPointer<vtkActor>::New();
    surface->SetMapper(sm);
    surface->GetProperty()->SetAmbient(0.30);
    surface->GetProperty()->SetDiffuse(0.75);
    surface->GetProperty()->SetSpecular(0.12);
    surface->GetProperty()->SetSpecularPower(25.0);
    ren->AddActor(surface);
}

void Scene::addLevelCurves(const ViewState& s) {
    const double lift = 0.012 * kHeight;
    const int last = s.data.levels - 1;
    auto imfs = makeActor(levelCurvesGeometry(s, 1, last, lift));
    setLook(imfs, {0.05, 0.06, 0.09}, 1.0, 0.0, 0.0);
    imfs->GetProperty()->SetOpacity(0.55);
    imfs->GetProperty()->SetLineWidth(static_cast<float>(1.3 * fontScale));
    imfs->GetProperty()->LightingOff();
    ren->AddActor(imfs);
    // Level 0 = the classical AV curve of the original signal: drawn light and thicker.
    auto original = makeActor(levelCurvesGeometry(s, 0, 0, lift));
    setLook(original, {0.96, 0.96, 0.98}, 1.0, 0.0, 0.0);
    original->GetProperty()->SetLineWidth(static_cast<float>(2.6 * fontScale));
    original->GetProperty()->LightingOff();
    ren->AddActor(original);
}

void Scene::addRidge(const ViewState& s) {
    if (s.data.ridge.empty()) return;
    vtkSmartPointer<vtkPolyData> ridge = ridgeGeometry(s, 0.03 * kHeight);
    if (ridge->GetNumberOfLines() > 0) {
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputData(ridge);
        tube->SetRadius(0.032);
        tube->SetNumberOfSides(12);
        auto a = makeActor(tube->GetOutputPort());
        setLook(a, {1.0, 0.36, 0.12}, 0.45, 0.7, 0.3);
        ren->AddActor(a);
    }
    if (ridge->GetNumberOfPoints() > 0) {
        vtkNew<vtkPolyData> verts;
        verts->SetPoints(ridge->GetPoints());
        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(0.11);
        sphere->SetThetaResolution(16);
        sphere->SetPhiResolution(12);
        vtkNew<vtkGlyph3D> g;
        g->SetInputData(verts);
        g->SetSourceConnection(sphere->GetOutputPort());
        g->ScalingOff();
        g->OrientOff();
        auto a = makeActor(g->GetOutputPort());
        setLook(a, {1.0, 0.36, 0.12}, 0.4, 0.7, 0.5);
        ren->AddActor(a);
    }
}

void Scene::addAxes(const ViewState& s) {
    [[maybe_unused]] const double fs = fontScale;
    [[maybe_unused]] const auto& d = s.data;
    [[maybe_unused]] const int n = s.taus();
    [[maybe_unused]] const int L = d.levels;
    if (s.axes) {
        vtkNew<vtkCubeAxesActor> ax;
        ax->SetCamera(ren->GetActiveCamera());
        ax->SetBounds(0.0, kWidth, 0.0, s.depth(), 0.0, kHeight);
        ax->SetXAxisRange(s.xmin, s.xmax);
        // vtkCubeAxesActor 9.1 ignores the X label format for some ranges ("-2.0"); when the
        // axis spans whole decades (1..9) its ticks are the integers, so label them directly.
        const double xspan = s.xmax - s.xmin;
        if (std::abs(s.xmin - std::round(s.xmin)) < 1e-9 &&
            std::abs(xspan - std::round(xspan)) < 1e-9 && xspan >= 1.0 && xspan <= 9.0) {
            vtkNew<vtkStringArray> xl;
            for (int k = static_cast<int>(std::lround(s.xmin));
                 k <= static_cast<int>(std::lround(s.xmax)); ++k)
                xl->InsertNextValue(std::to_string(k));
            ax->SetAxisLabels(0, xl);
        }
        const int ymax = std::max(1, L - 1);
        if (ymax <= 9) {
            vtkNew<vtkStringArray> yl;
            for (int k = 0; k <= ymax; ++k) yl->InsertNextValue(std::to_string(k));
            ax->SetAxisLabels(1, yl);
        }
        ax->SetYAxisRange(0.0, std::max(1, L - 1));
        ax->SetLabelScaling(false, 0, 0, 0);   // keep our label formats
        ax->SetZAxisRange(s.zmin, s.zmax);
        ax->SetXTitle(label(QString::fromUtf8("log10 \u03c4 [s]")).c_str());
        ax->SetYTitle("IMF level");
        QString zt = d.diverging ? QStringLiteral("log10 AV ratio") : QStringLiteral("log10 AV");
        if (!d.unit.isEmpty() && !d.diverging)
            zt += QStringLiteral(" [") + d.unit + QStringLiteral("]");
        ax->SetZTitle("");
        box[0] = 0.0;
        box[1] = kWidth;
        box[2] = 0.0;
        box[3] = s.depth();
        box[4] = 0.0;
        box[5] = kHeight;
        zTitleAnchor = vtkSmartPointer<vtkCoordinate>::New();
        zTitleAnchor->SetCoordinateSystemToWorld();
        zTitleAnchor->SetValue(0.0, 0.0, kHeight);
        zTitle = vtkSmartPointer<vtkTextActor>::New();
        zTitle->SetInput(label(zt).c_str());
        styleText(zTitle->GetTextProperty(), 15 * fs, true, kForeground);
        zTitle->GetTextProperty()->SetJustificationToCentered();
        zTitle->GetTextProperty()->SetVerticalJustificationToBottom();
        zTitle->GetPositionCoordinate()->SetReferenceCoordinate(zTitleAnchor);
        zTitle->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
        zTitle->SetPosition(0.0, 20.0 * fs);
        ren->AddViewProp(zTitle);
        ax->SetXLabelFormat("%.0f");
        ax->SetYLabelFormat("%.0f");
        ax->SetZLabelFormat(s.zmax - s.zmin < 3.0 ? "%.1f" : "%.0f");
        ax->SetUse2DMode(1);
        ax->SetFlyModeToOuterEdges();
        ax->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
        ax->DrawXGridlinesOn();
        ax->DrawYGridlinesOn();
        ax->DrawZGridlinesOn();
        ax->SetTickLocationToOutside();
        ax->XAxisMinorTickVisibilityOff();
        ax->YAxisMinorTickVisibilityOff();
        ax->ZAxisMinorTickVisibilityOff();
        ax->SetLabelOffset(12.0 * fs);
        ax->SetTitleOffset(30.0 * fs);
        ax->SetInertia(1);
        const std::array<double, 3> axisColor{0.72, 0.77, 0.84};
        for (int i = 0; i < 3; ++i) {
            styleText(ax->GetTitleTextProperty(i), 15 * fs, true, kForeground);
            styleText(ax->GetLabelTextProperty(i), 13 * fs, false, kForeground);
        }
        for (vtkProperty* p : {ax->GetXAxesLinesProperty(), ax->GetYAxesLinesProperty(),
                               ax->GetZAxesLinesProperty()}) {
            p->SetColor(axisColor[0], axisColor[1], axisColor[2]);
            p->SetLineWidth(static_cast<float>(1.2 * fs));
        }
        for (vtkProperty* p : {ax->GetXAxesGridlinesProperty(), ax->GetYAxesGridlinesProperty(),
                               ax->GetZAxesGridlinesProperty()}) {
            p->SetColor(axisColor[0], axisColor[1], axisColor[2]);
            p->SetOpacity(0.22);
            p->SetLineWidth(static_cast<float>(1.0 * fs));
        }
        ren->AddViewProp(ax);
        axes = ax.GetPointer();
        axisTitles = {ax->GetXTitle() ? ax->GetXTitle() : "",
                      ax->GetYTitle() ? ax->GetYTitle() : "", ""};
        axisShown = {true, true, true};
    }
}

void Scene::addColorBar(const ViewState& s) {
    [[maybe_unused]] const double fs = fontScale;
    [[maybe_unused]] const auto& d = s.data;
    [[maybe_unused]] const int n = s.taus();
    [[maybe_unused]] const int L = d.levels;
    {
        vtkNew<vtkScalarBarActor> bar;
        bar->SetLookupTable(lut);
        QString t = d.diverging ? QStringLiteral("log10 AV\nratio") : QStringLiteral("log10 AV");
        if (!d.unit.isEmpty() && !d.diverging) t += QStringLiteral("\n") + d.unit;
        bar->SetTitle(label(t).c_str());
        const auto ticks = niceTicks(s.colorLo, s.colorHi);
        vtkNew<vtkDoubleArray> tv;
        for (double v : ticks.values) tv->InsertNextValue(v);
        bar->SetCustomLabels(tv);
        bar->UseCustomLabelsOn();
        bar->SetLabelFormat(ticks.format.c_str());
        bar->SetOrientationToVertical();
        bar->UnconstrainedFontSizeOn();
        bar->SetVerticalTitleSeparation(static_cast<int>(8 * fs));
        bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        bar->SetPosition(0.885, 0.10);
        bar->SetWidth(0.10);
        bar->SetHeight(0.72);
        bar->SetBarRatio(0.28);
        bar->SetMaximumWidthInPixels(static_cast<int>(120 * fs));
        bar->SetTextPositionToSucceedScalarBar();
        styleText(bar->GetTitleTextProperty(), 14 * fs, true, kForeground);
        styleText(bar->GetLabelTextProperty(), 12 * fs, false, kForeground);
        bar->GetTitleTextProperty()->SetJustificationToLeft();
        bar->DrawFrameOff();
        ren->AddViewProp(bar);
        colorBar = bar.GetPointer();
    }
}

void Scene::addTitles(const ViewState& s) {
    [[maybe_unused]] const double fs = fontScale;
    [[maybe_unused]] const auto& d = s.data;
    [[maybe_unused]] const int n = s.taus();
    [[maybe_unused]] const int L = d.levels;
    {
        vtkNew<vtkTextActor> t;
        const QString title = d.title.isEmpty() ? QStringLiteral("EMDAV fingerprint") : d.title;
        t->SetInput(label(title).c_str());
        styleText(t->GetTextProperty(), 20 * fs, true, kForeground);
        t->GetTextProperty()->SetVerticalJustificationToTop();
        t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        t->SetPosition(0.018, 0.975);
        ren->AddViewProp(t);

        vtkNew<vtkTextActor> sub;
        const QString st =
            d.diverging
                ? QString::fromUtf8(
                      "Difference surface \u00b7 log10 AV ratio over log10 \u03c4 and IMF level")
                : QString::fromUtf8(
                      "EMDAV fingerprint \u00b7 %1 levels \u00d7 %2 \u03c4 \u00b7 level 0 = "
                      "original signal")
                      .arg(L)
                      .arg(n);
        sub->SetInput(label(st).c_str());
        styleText(sub->GetTextProperty(), 12.5 * fs, false, kDim);
        sub->GetTextProperty()->SetVerticalJustificationToTop();
        sub->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        sub->SetPosition(0.018, 0.975);
        // Shift the subtitle below the title in pixels (title height ~ 1.45 x font size).
        sub->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        vtkNew<vtkCoordinate> ref;
        ref->SetCoordinateSystemToNormalizedViewport();
        ref->SetValue(0.018, 0.975);
        sub->GetPositionCoordinate()->SetReferenceCoordinate(ref);
        sub->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
        sub->SetPosition(0.0, -30.0 * fs);
        ren->AddViewProp(sub);

        if (!d.ridge.empty()) {
            // Legend for the ridge colour, bottom-left (the highlight's sits beside it).
            vtkNew<vtkTextActor> leg;
            leg->SetInput(label(QStringLiteral("\u25cf ridge (zero slope)")).c_str());
            styleText(leg->GetTextProperty(), 12 * fs, false, {1.0, 0.42, 0.2});
            leg->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
            leg->SetPosition(0.018, 0.025);
            ren->AddViewProp(leg);
        }
    }
}

void Scene::addHover() {
    const double fs = fontScale;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.09);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    hoverMarker = makeActor(sphere->GetOutputPort());
    setLook(hoverMarker, {1.0, 1.0, 1.0}, 0.6, 0.6, 0.4);
    hoverMarker->VisibilityOff();
    hoverMarker->PickableOff();
    ren->AddActor(hoverMarker);

    hoverText = vtkSmartPointer<vtkTextActor>::New();
    styleText(hoverText->GetTextProperty(), 12.5 * fs, false, kForeground);
    hoverText->GetTextProperty()->SetJustificationToRight();
    hoverText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    hoverText->SetPosition(0.985, 0.025);
    hoverText->VisibilityOff();
    ren->AddViewProp(hoverText);
}

void Scene::setHighlight(const ViewState& s) {
    if (highlightTube) ren->RemoveActor(highlightTube);
    if (highlightLegend) ren->RemoveViewProp(highlightLegend);
    highlightTube = nullptr;
    highlightLegend = nullptr;
    const int L = s.data.levels;
    if (!s.hasData || s.highlight < 0 || s.highlight >= L) return;
    const double fs = fontScale;
    vtkNew<vtkTubeFilter> tube;
    tube->SetInputData(levelCurvesGeometry(s, s.highlight, s.highlight, 0.02 * kHeight));
    tube->SetRadius(0.055);
    tube->SetNumberOfSides(14);
    tube->CappingOn();
    highlightTube = makeActor(tube->GetOutputPort());
    setLook(highlightTube, {1.0, 0.17, 0.84}, 0.45, 0.7, 0.35);
    ren->AddActor(highlightTube);
    highlightLegend = vtkSmartPointer<vtkTextActor>::New();
    highlightLegend->SetInput(label(QStringLiteral("\u2501 level %1").arg(s.highlight)).c_str());
    styleText(highlightLegend->GetTextProperty(), 12 * fs, false, {1.0, 0.35, 0.88});
    highlightLegend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    highlightLegend->SetPosition(s.data.ridge.empty() ? 0.018 : 0.20, 0.025);
    ren->AddViewProp(highlightLegend);
}

void Scene::setColorRange(const ViewState& s) {
    if (!lut) return;
    lut->SetTableRange(s.colorLo, s.colorHi);
    lut->SetRange(s.colorLo, s.colorHi);
    if (colorBar) {
        const auto ticks = niceTicks(s.colorLo, s.colorHi);
        vtkNew<vtkDoubleArray> tv;
        for (double v : ticks.values) tv->InsertNextValue(v);
        colorBar->SetCustomLabels(tv);
        colorBar->SetLabelFormat(ticks.format.c_str());
    }
}

}   // namespace gp::ui::fingerprint
