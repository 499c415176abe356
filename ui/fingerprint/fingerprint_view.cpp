// vtk_glew.h must come before any Qt OpenGL header in this translation unit.
#include <vtk_glew.h>

#include "fingerprint_view.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextRenderer.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <QFile>
#include <QMouseEvent>
#include <QPointer>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <mutex>

namespace gp::ui {

namespace detail {
QOpenGLContext* currentGLContext(); // vtk_surface_format.cpp
}

namespace {

// VTK is not thread-safe across render windows (the FreeType text cache, GLEW's entry points
// filled in by each new context): every VTK render, context creation and teardown in the
// process holds this lock. Export workers render under it; the on-screen views only try it.
std::mutex& vtkRenderLock()
{
    static std::mutex m;
    return m;
}

// World-space box the surface is scaled into: width (log10 tau) x depth (level) x height (AV).
constexpr double kWidth = 10.0;
constexpr double kDepth = 6.5;
constexpr double kHeight = 5.6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const char* const kBoldFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

bool haveUnicodeFont()
{
    static const bool have = QFile::exists(QString::fromLatin1(kFontFile))
        && QFile::exists(QString::fromLatin1(kBoldFontFile));
    return have;
}

// Falls back to ASCII spellings when no font with Greek glyphs is available.
std::string label(const QString& s)
{
    QString t = s;
    if (!haveUnicodeFont()) {
        t.replace(QChar(0x03C4), QStringLiteral("tau"));
        t.replace(QChar(0x00B2), QStringLiteral("^2"));
        t.replace(QChar(0x2014), QStringLiteral("-"));
        t.replace(QChar(0x00B7), QStringLiteral("-"));
        t.replace(QChar(0x00D7), QStringLiteral("x"));
    }
    return t.toStdString();
}

void styleText(vtkTextProperty* p, double size, bool bold, const std::array<double, 3>& rgb,
               double opacity = 1.0)
{
    if (haveUnicodeFont()) {
        p->SetFontFamily(VTK_FONT_FILE);
        p->SetFontFile(bold ? kBoldFontFile : kFontFile);
    } else {
        p->SetFontFamilyToArial();
        p->SetBold(bold);
    }
    p->SetFontSize(std::max(6, static_cast<int>(std::lround(size))));
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetOpacity(opacity);
    p->SetShadow(false);
    p->SetItalic(false);
}

// matplotlib's viridis sampled at 10 evenly spaced points.
constexpr std::array<std::array<double, 3>, 10> kViridis = {{
    {0x44 / 255.0, 0x01 / 255.0, 0x54 / 255.0},
    {0x48 / 255.0, 0x28 / 255.0, 0x78 / 255.0},
    {0x3e / 255.0, 0x49 / 255.0, 0x89 / 255.0},
    {0x31 / 255.0, 0x68 / 255.0, 0x8e / 255.0},
    {0x26 / 255.0, 0x82 / 255.0, 0x8e / 255.0},
    {0x1f / 255.0, 0x9e / 255.0, 0x89 / 255.0},
    {0x35 / 255.0, 0xb7 / 255.0, 0x79 / 255.0},
    {0x6e / 255.0, 0xce / 255.0, 0x58 / 255.0},
    {0xb5 / 255.0, 0xde / 255.0, 0x2b / 255.0},
    {0xfd / 255.0, 0xe7 / 255.0, 0x25 / 255.0},
}};

// ColorBrewer RdBu (reversed): blue for negative, white at 0, red for positive.
constexpr std::array<std::array<double, 3>, 7> kDiverging = {{
    {0x21 / 255.0, 0x66 / 255.0, 0xac / 255.0},
    {0x67 / 255.0, 0xa9 / 255.0, 0xcf / 255.0},
    {0xd1 / 255.0, 0xe5 / 255.0, 0xf0 / 255.0},
    {0xf7 / 255.0, 0xf7 / 255.0, 0xf7 / 255.0},
    {0xfd / 255.0, 0xdb / 255.0, 0xc7 / 255.0},
    {0xef / 255.0, 0x8a / 255.0, 0x62 / 255.0},
    {0xb2 / 255.0, 0x18 / 255.0, 0x2b / 255.0},
}};

template <std::size_t N>
void fillLut(vtkLookupTable* lut, const std::array<std::array<double, 3>, N>& stops)
{
    constexpr int kEntries = 256;
    lut->SetNumberOfTableValues(kEntries);
    for (int i = 0; i < kEntries; ++i) {
        const double t = static_cast<double>(i) / (kEntries - 1) * (N - 1);
        const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), N - 2);
        const double f = t - static_cast<double>(k);
        std::array<double, 3> c{};
        for (int j = 0; j < 3; ++j)
            c[j] = stops[k][j] * (1.0 - f) + stops[k + 1][j] * f;
        lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    lut->SetNanColor(0.5, 0.5, 0.5, 1.0);
    lut->Build();
}

struct Ticks {
    std::vector<double> values;
    std::string format;
};

// "Nice" tick values (1, 2, 2.5, 5 x 10^k steps) inside [lo, hi], about 5-8 of them.
Ticks niceTicks(double lo, double hi)
{
    Ticks t;
    const double span = hi - lo;
    if (!(span > 0.0)) {
        t.values = {lo};
        t.format = "%.2f";
        return t;
    }
    const double raw = span / 6.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    const double eps = step * 1e-6;
    for (double v = std::ceil((lo - eps) / step) * step; v <= hi + eps; v += step)
        t.values.push_back(std::abs(v) < eps ? 0.0 : v);
    const int digits = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    t.format = "%." + std::to_string(digits + (std::fmod(step / mag, 1.0) > 0.01 ? 1 : 0)) + "f";
    return t;
}

std::array<double, 3> rgbOf(const QColor& c)
{
    return {c.redF(), c.greenF(), c.blueF()};
}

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

vtkSmartPointer<vtkActor> makeActor(vtkAlgorithmOutput* port)
{
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputConnection(port);
    m->ScalarVisibilityOff();
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(m);
    return a;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* pd)
{
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputData(pd);
    m->ScalarVisibilityOff();
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(m);
    return a;
}

void setLook(vtkActor* a, const std::array<double, 3>& rgb, double ambient, double diffuse,
             double specular)
{
    auto* p = a->GetProperty();
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetAmbient(ambient);
    p->SetDiffuse(diffuse);
    p->SetSpecular(specular);
    p->SetSpecularPower(30.0);
}

// One renderer with all props. Rebuilt from a ViewState whenever something changes.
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

    Scene()
    {
        vtkNew<vtkCallbackCommand> cb;
        cb->SetClientData(this);
        cb->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
            static_cast<Scene*>(self)->placeZTitle();
            static_cast<Scene*>(self)->placeBar();
        });
        ren->AddObserver(vtkCommand::StartEvent, cb);
    }
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // vtkCubeAxesActor's 2D-mode Z title collides with its tick labels, so the z title is drawn as
    // a horizontal caption just above the top of the vertical box edge that is leftmost on screen
    // (the edge the cube axes use for Z in outer-edges fly mode).
    void placeZTitle()
    {
        if (!zTitle || !zTitleAnchor || !axes)
            return;
        // An axis seen end-on (top view: z; side view: level) collapses to a point: hide it.
        double dop[3];
        ren->GetActiveCamera()->GetDirectionOfProjection(dop);
        const bool zOn = std::abs(dop[2]) < 0.97, yOn = std::abs(dop[1]) < 0.97,
                   xOn = std::abs(dop[0]) < 0.97;
        // (In 2D mode the labels and titles are overlays that ignore *AxisVisibility.)
        const std::array<bool, 3> on{xOn, yOn, zOn};
        for (int i = 0; i < 3; ++i) {
            if (axisShown[i] == on[i])
                continue;
            axisShown[i] = on[i];
            const std::string& t = on[i] ? axisTitles[i] : std::string();
            switch (i) {
            case 0: axes->SetXAxisVisibility(on[i]); axes->SetXAxisLabelVisibility(on[i]); axes->SetXTitle(t.c_str()); break;
            case 1: axes->SetYAxisVisibility(on[i]); axes->SetYAxisLabelVisibility(on[i]); axes->SetYTitle(t.c_str()); break;
            default: axes->SetZAxisVisibility(on[i]); axes->SetZAxisLabelVisibility(on[i]); break;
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
    // the widest label in pixels and move the bar left just enough.
    void placeBar()
    {
        if (!colorBar)
            return;
        const int* vp = ren->GetSize();
        if (!vp || vp[0] < 50)
            return;
        vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
        const int dpi = ren->GetRenderWindow() ? ren->GetRenderWindow()->GetDPI() : 72;
        int bb[4] = {0, 0, 0, 0};
        double titleW = 0.0;
        if (tr && colorBar->GetTitle() && tr->GetBoundingBox(colorBar->GetTitleTextProperty(), colorBar->GetTitle(), bb, dpi))
            titleW = bb[1] - bb[0];
        const double boxW = std::min(0.10 * vp[0], static_cast<double>(colorBar->GetMaximumWidthInPixels()));
        const double need = std::max(titleW, boxW) + 6.0 * fontScale;
        const double x = std::clamp(1.0 - need / vp[0], 0.5, 0.885);
        double* pos = colorBar->GetPosition();
        if (std::abs(pos[0] - x) > 1e-4)
            colorBar->SetPosition(x, pos[1]);
    }

    void rebuild(const ViewState& s, double fs, bool interactive)
    {
        fontScale = fs;
        ren->RemoveAllViewProps();
        zTitle = nullptr;
        zTitleAnchor = nullptr;
        axes = nullptr;
        colorBar = nullptr;
        surface = nullptr;
        hoverMarker = nullptr;
        hoverText = nullptr;
        ren->GradientBackgroundOn();
        const auto bottom = rgbOf(s.bgBottom), top = rgbOf(s.bgTop);
        ren->SetBackground(bottom[0], bottom[1], bottom[2]);
        ren->SetBackground2(top[0], top[1], top[2]);
        ren->SetUseFXAA(false);

        const std::array<double, 3> fg{0.90, 0.92, 0.95};
        const std::array<double, 3> dim{0.62, 0.67, 0.74};

        if (!s.hasData) {
            vtkNew<vtkTextActor> t;
            t->SetInput(label(QStringLiteral("No analysis yet")).c_str());
            styleText(t->GetTextProperty(), 26 * fs, true, fg, 0.85);
            t->GetTextProperty()->SetJustificationToCentered();
            t->GetTextProperty()->SetVerticalJustificationToCentered();
            t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
            t->SetPosition(0.5, 0.53);
            ren->AddViewProp(t);
            vtkNew<vtkTextActor> sub;
            sub->SetInput(label(QStringLiteral(
                "Run an EMDAV analysis to see the gyro fingerprint")).c_str());
            styleText(sub->GetTextProperty(), 14 * fs, false, dim, 0.85);
            sub->GetTextProperty()->SetJustificationToCentered();
            sub->GetTextProperty()->SetVerticalJustificationToCentered();
            sub->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
            sub->SetPosition(0.5, 0.45);
            ren->AddViewProp(sub);
            return;
        }

        const auto& d = s.data;
        const int n = s.taus();
        const int L = d.levels;

        // --- colour map
        lut = vtkSmartPointer<vtkLookupTable>::New();
        if (d.diverging)
            fillLut(lut.GetPointer(), kDiverging);
        else
            fillLut(lut.GetPointer(), kViridis);
        lut->SetTableRange(s.colorLo, s.colorHi);
        lut->SetRange(s.colorLo, s.colorHi);

        // --- surface: only finite nodes become points; quads (or triangles) skip NaN
        std::vector<vtkIdType> id(static_cast<std::size_t>(L) * n, -1);
        vtkNew<vtkPoints> pts;
        vtkNew<vtkDoubleArray> scal;
        scal->SetName("log10_avar");
        for (int l = 0; l < L; ++l)
            for (int i = 0; i < n; ++i) {
                const double v = s.value(l, i);
                if (!std::isfinite(v))
                    continue;
                id[static_cast<std::size_t>(l) * n + i] =
                    pts->InsertNextPoint(s.X(d.log10_tau[i]), s.Y(l), s.Z(v));
                scal->InsertNextValue(v);
            }
        vtkNew<vtkCellArray> polys;
        for (int l = 0; l + 1 < L; ++l)
            for (int i = 0; i + 1 < n; ++i) {
                const std::array<vtkIdType, 4> q = {
                    id[static_cast<std::size_t>(l) * n + i],
                    id[static_cast<std::size_t>(l) * n + i + 1],
                    id[static_cast<std::size_t>(l + 1) * n + i + 1],
                    id[static_cast<std::size_t>(l + 1) * n + i]};
                std::array<vtkIdType, 4> ok{};
                int m = 0;
                for (auto v : q)
                    if (v >= 0)
                        ok[m++] = v;
                if (m >= 3)
                    polys->InsertNextCell(m, ok.data());
            }
        vtkNew<vtkPolyData> surf;
        surf->SetPoints(pts);
        surf->SetPolys(polys);
        surf->GetPointData()->SetScalars(scal);

        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(surf);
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

        // --- level curves (each IMF's AV curve), split at NaN gaps
        const double lift = 0.012 * kHeight;
        auto levelPolyline = [&](int l, vtkPoints* p, vtkCellArray* lines, double zoff) {
            std::vector<vtkIdType> run;
            auto flush = [&] {
                if (run.size() >= 2)
                    lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
                run.clear();
            };
            for (int i = 0; i < n; ++i) {
                const double v = s.value(l, i);
                if (!std::isfinite(v)) {
                    flush();
                    continue;
                }
                run.push_back(p->InsertNextPoint(s.X(d.log10_tau[i]), s.Y(l), s.Z(v) + zoff));
            }
            flush();
        };
        {
            vtkNew<vtkPoints> p;
            vtkNew<vtkCellArray> lines;
            for (int l = 1; l < L; ++l)
                levelPolyline(l, p, lines, lift);
            vtkNew<vtkPolyData> pd;
            pd->SetPoints(p);
            pd->SetLines(lines);
            auto a = makeActor(pd);
            setLook(a, {0.05, 0.06, 0.09}, 1.0, 0.0, 0.0);
            a->GetProperty()->SetOpacity(0.55);
            a->GetProperty()->SetLineWidth(static_cast<float>(1.3 * fs));
            a->GetProperty()->LightingOff();
            ren->AddActor(a);
        }
        {
            // Level 0 = the classical AV curve of the original signal: drawn light and thicker.
            vtkNew<vtkPoints> p;
            vtkNew<vtkCellArray> lines;
            levelPolyline(0, p, lines, lift);
            vtkNew<vtkPolyData> pd;
            pd->SetPoints(p);
            pd->SetLines(lines);
            auto a = makeActor(pd);
            setLook(a, {0.96, 0.96, 0.98}, 1.0, 0.0, 0.0);
            a->GetProperty()->SetLineWidth(static_cast<float>(2.6 * fs));
            a->GetProperty()->LightingOff();
            ren->AddActor(a);
        }

        // --- highlighted level: a magenta tube (magenta is absent from viridis and RdBu)
        if (s.highlight >= 0 && s.highlight < L) {
            vtkNew<vtkPoints> p;
            vtkNew<vtkCellArray> lines;
            levelPolyline(s.highlight, p, lines, 0.02 * kHeight);
            vtkNew<vtkPolyData> pd;
            pd->SetPoints(p);
            pd->SetLines(lines);
            vtkNew<vtkTubeFilter> tube;
            tube->SetInputData(pd);
            tube->SetRadius(0.055);
            tube->SetNumberOfSides(14);
            tube->CappingOn();
            auto a = makeActor(tube->GetOutputPort());
            setLook(a, {1.0, 0.17, 0.84}, 0.45, 0.7, 0.35);
            ren->AddActor(a);
        }

        // --- ridge: zero-slope points, joined level by level
        if (!d.ridge.empty()) {
            auto ridge = d.ridge;
            std::sort(ridge.begin(), ridge.end());
            vtkNew<vtkPoints> p;
            vtkNew<vtkCellArray> lines;
            std::vector<vtkIdType> run;
            for (const auto& [lvl, lt] : ridge) {
                const double z = s.surfaceZ(lvl, lt);
                if (!std::isfinite(z) || !std::isfinite(lt))
                    continue;
                run.push_back(p->InsertNextPoint(s.X(lt), s.Y(lvl), z + 0.03 * kHeight));
            }
            vtkNew<vtkPolyData> pd;
            pd->SetPoints(p);
            if (run.size() >= 2) {
                lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
                pd->SetLines(lines);
                vtkNew<vtkTubeFilter> tube;
                tube->SetInputData(pd);
                tube->SetRadius(0.032);
                tube->SetNumberOfSides(12);
                auto a = makeActor(tube->GetOutputPort());
                setLook(a, {1.0, 0.36, 0.12}, 0.45, 0.7, 0.3);
                ren->AddActor(a);
            }
            if (!run.empty()) {
                vtkNew<vtkPolyData> verts;
                verts->SetPoints(p);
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

        // --- axes with data-valued labels
        if (s.axes) {
            vtkNew<vtkCubeAxesActor> ax;
            ax->SetCamera(ren->GetActiveCamera());
            ax->SetBounds(0.0, kWidth, 0.0, s.depth(), 0.0, kHeight);
            ax->SetXAxisRange(s.xmin, s.xmax);
            // vtkCubeAxesActor 9.1 ignores the X label format for some ranges ("-2.0"); when the
            // axis spans whole decades (1..9) its ticks are the integers, so label them directly.
            const double xspan = s.xmax - s.xmin;
            if (std::abs(s.xmin - std::round(s.xmin)) < 1e-9 && std::abs(xspan - std::round(xspan)) < 1e-9
                && xspan >= 1.0 && xspan <= 9.0) {
                vtkNew<vtkStringArray> xl;
                for (int k = static_cast<int>(std::lround(s.xmin)); k <= static_cast<int>(std::lround(s.xmax)); ++k)
                    xl->InsertNextValue(std::to_string(k));
                ax->SetAxisLabels(0, xl);
            }
            const int ymax = std::max(1, L - 1);
            if (ymax <= 9) {
                vtkNew<vtkStringArray> yl;
                for (int k = 0; k <= ymax; ++k)
                    yl->InsertNextValue(std::to_string(k));
                ax->SetAxisLabels(1, yl);
            }
            ax->SetYAxisRange(0.0, std::max(1, L - 1));
            ax->SetLabelScaling(false, 0, 0, 0);        // keep our label formats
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
            styleText(zTitle->GetTextProperty(), 15 * fs, true, fg);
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
                styleText(ax->GetTitleTextProperty(i), 15 * fs, true, fg);
                styleText(ax->GetLabelTextProperty(i), 13 * fs, false, fg);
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
            axisTitles = {ax->GetXTitle() ? ax->GetXTitle() : "", ax->GetYTitle() ? ax->GetYTitle() : "", ""};
            axisShown = {true, true, true};
        }

        // --- scalar bar
        {
            vtkNew<vtkScalarBarActor> bar;
            bar->SetLookupTable(lut);
            QString t = d.diverging ? QStringLiteral("log10 AV\nratio") : QStringLiteral("log10 AV");
            if (!d.unit.isEmpty() && !d.diverging)
                t += QStringLiteral("\n") + d.unit;
            bar->SetTitle(label(t).c_str());
            const auto ticks = niceTicks(s.colorLo, s.colorHi);
            vtkNew<vtkDoubleArray> tv;
            for (double v : ticks.values)
                tv->InsertNextValue(v);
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
            styleText(bar->GetTitleTextProperty(), 14 * fs, true, fg);
            styleText(bar->GetLabelTextProperty(), 12 * fs, false, fg);
            bar->GetTitleTextProperty()->SetJustificationToLeft();
            bar->DrawFrameOff();
            ren->AddViewProp(bar);
            colorBar = bar.GetPointer();
        }

        // --- title and subtitle, top-left
        {
            vtkNew<vtkTextActor> t;
            const QString title = d.title.isEmpty() ? QStringLiteral("EMDAV fingerprint") : d.title;
            t->SetInput(label(title).c_str());
            styleText(t->GetTextProperty(), 20 * fs, true, fg);
            t->GetTextProperty()->SetVerticalJustificationToTop();
            t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
            t->SetPosition(0.018, 0.975);
            ren->AddViewProp(t);

            vtkNew<vtkTextActor> sub;
            const QString st = d.diverging
                ? QString::fromUtf8("Difference surface \u00b7 log10 AV ratio over log10 \u03c4 and IMF level")
                : QString::fromUtf8("EMDAV fingerprint \u00b7 %1 levels \u00d7 %2 \u03c4 \u00b7 level 0 = original signal")
                      .arg(L).arg(n);
            sub->SetInput(label(st).c_str());
            styleText(sub->GetTextProperty(), 12.5 * fs, false, dim);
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

            if (!d.ridge.empty() || s.highlight >= 0) {
                // Legend for the ridge and highlight colours, bottom-left.
                vtkNew<vtkTextActor> leg;
                QString lt;
                if (!d.ridge.empty())
                    lt += QStringLiteral("\u25cf ridge (zero slope)");
                vtkNew<vtkTextActor> leg2;
                leg->SetInput(label(lt).c_str());
                styleText(leg->GetTextProperty(), 12 * fs, false, {1.0, 0.42, 0.2});
                leg->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
                leg->SetPosition(0.018, 0.025);
                if (!lt.isEmpty())
                    ren->AddViewProp(leg);
                if (s.highlight >= 0 && s.highlight < L) {
                    leg2->SetInput(label(QStringLiteral("\u2501 level %1").arg(s.highlight)).c_str());
                    styleText(leg2->GetTextProperty(), 12 * fs, false, {1.0, 0.35, 0.88});
                    leg2->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
                    leg2->SetPosition(lt.isEmpty() ? 0.018 : 0.20, 0.025);
                    ren->AddViewProp(leg2);
                }
            }
        }

        if (interactive) {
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
            styleText(hoverText->GetTextProperty(), 12.5 * fs, false, fg);
            hoverText->GetTextProperty()->SetJustificationToRight();
            hoverText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
            hoverText->SetPosition(0.985, 0.025);
            hoverText->VisibilityOff();
            ren->AddViewProp(hoverText);
        }
    }
};

// Pans and dollies the camera until the projected data box fills the target rectangle (NDC).
void fitBox(vtkCamera* cam, const double b[6], double aspect, double x0, double x1, double y0,
            double y1)
{
    for (int iter = 0; iter < 6; ++iter) {
        vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
        double mnx = 1e300, mxx = -1e300, mny = 1e300, mxy = -1e300;
        for (int c = 0; c < 8; ++c) {
            const double in[4] = {b[c & 1 ? 1 : 0], b[c & 2 ? 3 : 2], b[c & 4 ? 5 : 4], 1.0};
            double out[4];
            m->MultiplyPoint(in, out);
            if (out[3] <= 1e-9)
                continue;
            const double x = out[0] / out[3], y = out[1] / out[3];
            mnx = std::min(mnx, x);
            mxx = std::max(mxx, x);
            mny = std::min(mny, y);
            mxy = std::max(mxy, y);
        }
        if (mnx > mxx)
            return;
        double dop[3], up[3], right[3];
        cam->GetDirectionOfProjection(dop);
        cam->GetViewUp(up);
        vtkMath::Cross(dop, up, right);
        vtkMath::Normalize(right);
        vtkMath::Cross(right, dop, up);
        vtkMath::Normalize(up);
        const double halfH = cam->GetParallelProjection()
            ? cam->GetParallelScale()
            : cam->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle() / 2.0));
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
        if (f <= 0.0)
            return;
        if (cam->GetParallelProjection())
            cam->SetParallelScale(cam->GetParallelScale() * f);
        else
            cam->Dolly(1.0 / f);
    }
}

void presetCamera(vtkRenderer* ren, const ViewState& s, FingerprintView::Preset p, double aspect)
{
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
    if (!(aspect > 0.0))
        aspect = 1.5;
    // Target rectangle in NDC: room for the title (top), the scalar bar (right) and axis labels.
    if (p == FingerprintView::Preset::Iso)
        fitBox(cam, b, aspect, -0.84, 0.60, -0.78, 0.66);
    else
        fitBox(cam, b, aspect, -0.72, 0.55, -0.68, 0.62);
    ren->ResetCameraClippingRange(b);
}

struct CameraState {
    double pos[3], fp[3], up[3], angle, scale;
    int parallel;
    double wc[2];
    void read(vtkCamera* c)
    {
        c->GetPosition(pos);
        c->GetFocalPoint(fp);
        c->GetViewUp(up);
        angle = c->GetViewAngle();
        scale = c->GetParallelScale();
        parallel = c->GetParallelProjection();
        c->GetWindowCenter(wc);
    }
    void write(vtkCamera* c) const
    {
        c->SetPosition(pos);
        c->SetFocalPoint(fp);
        c->SetViewUp(up);
        c->SetViewAngle(angle);
        c->SetParallelScale(scale);
        c->SetParallelProjection(parallel);
        c->SetWindowCenter(wc[0], wc[1]);
    }
    bool operator==(const CameraState& o) const
    {
        for (int i = 0; i < 3; ++i)
            if (pos[i] != o.pos[i] || fp[i] != o.fp[i] || up[i] != o.up[i])
                return false;
        return angle == o.angle && scale == o.scale && parallel == o.parallel && wc[0] == o.wc[0]
            && wc[1] == o.wc[1];
    }
};

bool g_cameraSyncing = false;

double widgetFontScale(int w, int h)
{
    return std::clamp(std::sqrt(static_cast<double>(w) * h) / 760.0, 0.85, 1.25);
}

} // namespace

struct FingerprintView::Impl {
    FingerprintView* q;
    ViewState state;
    Scene scene;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window =
        vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    vtkSmartPointer<vtkGenericRenderWindowInteractor> iren =
        vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    vtkSmartPointer<vtkInteractorStyleTrackballCamera> style =
        vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    vtkSmartPointer<vtkCellPicker> picker = vtkSmartPointer<vtkCellPicker>::New();
    QPointer<FingerprintView> linked;
    QPoint pressPos;
    bool pressed = false;
    bool glReady = false;
    int lastHoverLevel = -2, lastHoverIndex = -2;
    double fontScale = 1.0;
    unsigned long cameraObserver = 0;
    Preset preset = Preset::Iso;
    bool autoFramed = true; // camera still where a preset put it (refit on resize / export)

    double aspect() const
    {
        return q->height() > 0 ? static_cast<double>(q->width()) / q->height() : 1.5;
    }
    void applyPreset(Preset p)
    {
        preset = p;
        autoFramed = true;
        presetCamera(scene.ren, state, p, aspect());
        q->update();
    }

    explicit Impl(FingerprintView* view) : q(view)
    {
        window->SetOwnContext(false);
        window->SetReadyForRendering(false);
        window->SetFrameBlitModeToNoBlit();
        window->SetMultiSamples(4);
        window->AddRenderer(scene.ren);
        window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &Impl::onMakeCurrent);
        window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &Impl::onIsCurrent);
        window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this, &Impl::onSupportsOpenGL);
        window->AddObserver(vtkCommand::WindowFrameEvent, this, &Impl::onFrame);

        iren->SetRenderWindow(window);
        iren->SetInteractorStyle(style);
        iren->EnableRenderOff();
        iren->AddObserver(vtkCommand::RenderEvent, this, &Impl::onRenderRequest);
        iren->Initialize();

        picker->SetTolerance(0.002);
        picker->PickFromListOn();

        cameraObserver = scene.ren->GetActiveCamera()->AddObserver(
            vtkCommand::ModifiedEvent, this, &Impl::onCameraModified);
    }

    ~Impl()
    {
        scene.ren->GetActiveCamera()->RemoveObserver(cameraObserver);
        window->RemoveAllObservers();
        iren->RemoveAllObservers();
    }

    void onMakeCurrent(vtkObject*, unsigned long, void*)
    {
        // Pitfall: re-making the widget context current inside VTK's render rebinds Qt's FBO.
        if (detail::currentGLContext() != q->context())
            q->makeCurrent();
    }
    void onIsCurrent(vtkObject*, unsigned long, void* callData)
    {
        *static_cast<bool*>(callData) = detail::currentGLContext() == q->context()
            && q->context() != nullptr;
    }
    void onSupportsOpenGL(vtkObject*, unsigned long, void*) { window->SetSupportsOpenGL(1); }
    void onFrame(vtkObject*, unsigned long, void*) {}
    void onRenderRequest(vtkObject*, unsigned long, void*) { q->update(); }

    void onCameraModified(vtkObject*, unsigned long, void*)
    {
        if (g_cameraSyncing || !linked)
            return;
        CameraState mine, theirs;
        mine.read(scene.ren->GetActiveCamera());
        vtkCamera* other = linked->d_->scene.ren->GetActiveCamera();
        theirs.read(other);
        if (mine == theirs)
            return;
        g_cameraSyncing = true;
        linked->d_->preset = preset;
        linked->d_->autoFramed = autoFramed;
        mine.write(other);
        linked->d_->scene.ren->ResetCameraClippingRange();
        g_cameraSyncing = false;
        linked->update();
    }

    void rebuild()
    {
        scene.rebuild(state, fontScale, true);
        picker->InitializePickList();
        if (scene.surface)
            picker->AddPickList(scene.surface);
        lastHoverLevel = lastHoverIndex = -2;
        q->update();
    }

    // Display coordinates (device pixels, VTK's origin bottom-left) of a widget position.
    std::pair<int, int> toDisplay(const QPointF& p) const
    {
        const double dpr = q->devicePixelRatioF();
        const int h = static_cast<int>(std::lround(q->height() * dpr));
        return {static_cast<int>(std::lround(p.x() * dpr)),
                h - 1 - static_cast<int>(std::lround(p.y() * dpr))};
    }

    // Picks the surface; returns (level, tau index) of the nearest grid node, or (-1,-1).
    std::pair<int, int> pickNode(const QPointF& pos)
    {
        if (!state.hasData || !scene.surface)
            return {-1, -1};
        const auto [x, y] = toDisplay(pos);
        if (!picker->Pick(x, y, 0.0, scene.ren) || picker->GetCellId() < 0)
            return {-1, -1};
        double w[3];
        picker->GetPickPosition(w);
        const int L = state.data.levels;
        const int level = std::clamp(static_cast<int>(std::lround(state.levelOfY(w[1]))), 0, L - 1);
        const double lt = state.xmin + w[0] / state.sx;
        const auto& t = state.data.log10_tau;
        int best = 0;
        for (int i = 1; i < static_cast<int>(t.size()); ++i)
            if (std::abs(t[i] - lt) < std::abs(t[best] - lt))
                best = i;
        return {level, best};
    }

    void hideHover()
    {
        if (scene.hoverMarker && scene.hoverMarker->GetVisibility()) {
            scene.hoverMarker->VisibilityOff();
            scene.hoverText->VisibilityOff();
            q->update();
        }
        lastHoverLevel = lastHoverIndex = -2;
    }

    void hover(const QPointF& pos)
    {
        const auto [level, i] = pickNode(pos);
        if (level < 0) {
            hideHover();
            return;
        }
        if (level == lastHoverLevel && i == lastHoverIndex)
            return;
        lastHoverLevel = level;
        lastHoverIndex = i;
        const double lt = state.data.log10_tau[static_cast<std::size_t>(i)];
        const double la = state.value(level, i);
        const double tau = std::pow(10.0, lt);
        const double av = std::isfinite(la) ? std::pow(10.0, la) : kNaN;
        if (scene.hoverMarker && std::isfinite(la)) {
            scene.hoverMarker->SetPosition(state.X(lt), state.Y(level), state.Z(la) + 0.01 * kHeight);
            scene.hoverMarker->VisibilityOn();
            const QString what = state.data.diverging ? QStringLiteral("ratio") : QStringLiteral("AV");
            const QString txt = QString::fromUtf8("level %1 \u00b7 \u03c4 = %2 s \u00b7 %3 = %4 %5")
                                    .arg(level)
                                    .arg(tau, 0, 'g', 4)
                                    .arg(what)
                                    .arg(av, 0, 'e', 3)
                                    .arg(state.data.diverging ? QString() : state.data.unit);
            scene.hoverText->SetInput(label(txt.trimmed()).c_str());
            scene.hoverText->VisibilityOn();
            q->update();
        }
        emit q->pointHovered(level, tau, av);
    }

    void sendMouse(QMouseEvent* e, unsigned long event, bool doubleClick = false)
    {
        const auto [x, y] = toDisplay(e->position());
        iren->SetEventInformation(x, y, (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                  (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                  doubleClick ? 1 : 0);
        iren->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
        iren->InvokeEvent(event, e);
    }
};

FingerprintView::FingerprintView(QWidget* parent) : QOpenGLWidget(parent), d_(std::make_unique<Impl>(this))
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    d_->rebuild();
    d_->applyPreset(Preset::Iso);
}

FingerprintView::~FingerprintView()
{
    if (d_->linked && d_->linked->d_->linked == this)
        d_->linked->d_->linked = nullptr;
    std::lock_guard<std::mutex> lock(vtkRenderLock());
    makeCurrent();
    d_->window->Finalize();
    doneCurrent();
}

void FingerprintView::setData(const FingerprintData& fd)
{
    auto& s = d_->state;
    s.data = fd;
    const FingerprintData& dd = s.data;
    const int n = static_cast<int>(dd.log10_tau.size());
    const auto [lo, hi] = [&] {
        double a = std::numeric_limits<double>::infinity(), b = -a;
        for (double v : dd.log10_avar)
            if (std::isfinite(v)) {
                a = std::min(a, v);
                b = std::max(b, v);
            }
        return std::pair{a, b};
    }();
    s.hasData = n >= 2 && dd.levels >= 1 && std::isfinite(lo)
        && dd.log10_avar.size() >= static_cast<std::size_t>(n) * static_cast<std::size_t>(dd.levels);
    if (s.hasData) {
        // The x box spans whole decades so the tick labels are integers.
        s.xmin = std::floor(dd.log10_tau.front() + 1e-9);
        s.xmax = std::ceil(dd.log10_tau.back() - 1e-9);
        if (!(s.xmax > s.xmin))
            s.xmax = s.xmin + 1.0;
        s.zmin = lo;
        s.zmax = hi > lo ? hi : lo + 1.0;
        if (dd.diverging) {
            // Keep 0 inside the z range so "no difference" is a visible reference height.
            const double m = std::max({std::abs(lo), std::abs(hi), 1e-3});
            s.zmin = std::min(lo, -0.25 * m);
            s.zmax = std::max(hi, 0.25 * m);
        }
        s.sx = kWidth / (s.xmax - s.xmin);
        s.sy = kDepth / std::max(1, dd.levels - 1);
        s.sz = kHeight / (s.zmax - s.zmin);
        if (dd.diverging) {
            const double m = std::max({std::abs(lo), std::abs(hi), 1e-6});
            s.colorLo = -m;
            s.colorHi = m;
        } else {
            s.colorLo = lo;
            s.colorHi = hi > lo ? hi : lo + 1.0;
        }
    }
    if (s.highlight >= dd.levels)
        s.highlight = -1;
    d_->rebuild();
    resetCamera();
}

void FingerprintView::clear()
{
    d_->state.data = FingerprintData{};
    d_->state.hasData = false;
    d_->state.highlight = -1;
    d_->rebuild();
    resetCamera();
}

void FingerprintView::setColorRange(double lo, double hi)
{
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return;
    if (hi < lo)
        std::swap(lo, hi);
    if (hi == lo)
        hi = lo + 1e-6;
    d_->state.colorLo = lo;
    d_->state.colorHi = hi;
    d_->rebuild();
}

std::pair<double, double> FingerprintView::dataRange() const
{
    double a = std::numeric_limits<double>::infinity(), b = -a;
    if (d_->state.hasData)
        for (double v : d_->state.data.log10_avar)
            if (std::isfinite(v)) {
                a = std::min(a, v);
                b = std::max(b, v);
            }
    if (!std::isfinite(a))
        return {kNaN, kNaN};
    return {a, b};
}

void FingerprintView::setHighlightedLevel(int level)
{
    if (level < -1 || (d_->state.hasData && level >= d_->state.data.levels))
        level = -1;
    if (level == d_->state.highlight)
        return;
    d_->state.highlight = level;
    d_->rebuild();
}

void FingerprintView::resetCamera() { setPreset(Preset::Iso); }

void FingerprintView::setPreset(Preset p)
{
    d_->applyPreset(p);
}

void FingerprintView::linkCamera(FingerprintView* other)
{
    if (other == this)
        return;
    if (d_->linked && d_->linked->d_->linked == this)
        d_->linked->d_->linked = nullptr;
    d_->linked = other;
    if (!other)
        return;
    if (other->d_->linked && other->d_->linked != this)
        other->d_->linked->d_->linked = nullptr;
    other->d_->linked = this;
    d_->onCameraModified(nullptr, 0, nullptr); // bring the partner to our view
}

struct FingerprintSnapshot {
    ViewState state;
    bool autoFramed = true;
    FingerprintView::Preset preset = FingerprintView::Preset::Iso;
    CameraState camera{};
};

std::shared_ptr<const FingerprintSnapshot> FingerprintView::snapshot() const
{
    auto s = std::make_shared<FingerprintSnapshot>();
    s->state = d_->state;
    s->autoFramed = d_->autoFramed;
    s->preset = d_->preset;
    s->camera.read(d_->scene.ren->GetActiveCamera());
    return s;
}

QImage FingerprintView::renderSnapshot(const FingerprintSnapshot& snap, QSize size)
{
    if (!size.isValid() || size.isEmpty())
        size = QSize(1600, 1000);
    const int w = size.width(), h = size.height();
    const double fs = std::clamp(std::sqrt(static_cast<double>(w) * h) / 760.0, 0.6, 4.0);

    std::lock_guard<std::mutex> lock(vtkRenderLock());
    QImage out;
    Scene s;
    s.rebuild(snap.state, fs, false);
    if (snap.autoFramed)
        presetCamera(s.ren, snap.state, snap.preset, static_cast<double>(w) / h);
    else
        snap.camera.write(s.ren->GetActiveCamera());
    if (snap.state.hasData) {
        const double b[6] = {0.0, kWidth, 0.0, snap.state.depth(), 0.0, kHeight};
        s.ren->ResetCameraClippingRange(b);
    }

    vtkNew<vtkRenderWindow> rw;
    rw->SetOffScreenRendering(1);
    rw->SetMultiSamples(8);
    rw->SetSize(w, h);
    rw->AddRenderer(s.ren);
    rw->Render();

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(rw);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    vtkImageData* img = grab->GetOutput();
    int dims[3];
    img->GetDimensions(dims);
    auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
    if (px && dims[0] == w && dims[1] == h && img->GetNumberOfScalarComponents() == 3) {
        out = QImage(w, h, QImage::Format_RGB888);
        for (int row = 0; row < h; ++row)
            std::copy_n(px + static_cast<std::ptrdiff_t>(h - 1 - row) * w * 3, w * 3,
                        out.scanLine(row));
    }
    rw->Finalize();
    return out;
}

QImage FingerprintView::renderToImage(QSize size)
{
    if (!size.isValid() || size.isEmpty())
        size = QSize(1600, 1000);
    QImage out = renderSnapshot(*snapshot(), size);

    // Never hand back a blank image: fall back to the widget's own framebuffer.
    auto uniform = [](const QImage& im) {
        if (im.isNull())
            return true;
        const QRgb first = im.pixel(0, 0);
        for (int y = 0; y < im.height(); y += 3)
            for (int x = 0; x < im.width(); x += 3)
                if (im.pixel(x, y) != first)
                    return false;
        return true;
    };
    if (uniform(out) && isVisible()) {
        const QImage fb = grabFramebuffer();
        if (!uniform(fb))
            out = fb.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
                      .convertToFormat(QImage::Format_RGB888);
    }
    return out;
}

bool FingerprintView::hasData() const { return d_->state.hasData; }
int FingerprintView::highlightedLevel() const { return d_->state.highlight; }
std::pair<double, double> FingerprintView::colorRange() const
{
    return {d_->state.colorLo, d_->state.colorHi};
}

void FingerprintView::setAxesVisible(bool on)
{
    if (d_->state.axes == on)
        return;
    d_->state.axes = on;
    d_->rebuild();
}

bool FingerprintView::axesVisible() const { return d_->state.axes; }

void FingerprintView::setBackground(const QColor& bottom, const QColor& top)
{
    d_->state.bgBottom = bottom;
    d_->state.bgTop = top;
    d_->rebuild();
}

std::pair<QColor, QColor> FingerprintView::background() const
{
    return {d_->state.bgBottom, d_->state.bgTop};
}

void FingerprintView::initializeGL()
{
    std::lock_guard<std::mutex> lock(vtkRenderLock());
    d_->window->SetReadyForRendering(true);
    d_->window->SetUseOffScreenBuffers(false);
    d_->window->OpenGLInitContext();
    d_->glReady = true;
}

void FingerprintView::resizeGL(int w, int h)
{
    const double dpr = devicePixelRatioF();
    const int dw = static_cast<int>(std::lround(w * dpr)), dh = static_cast<int>(std::lround(h * dpr));
    d_->window->SetSize(dw, dh);
    d_->iren->SetSize(dw, dh);
    d_->iren->UpdateSize(dw, dh);
    const double fs = dpr * widgetFontScale(w, h);
    if (std::abs(fs - d_->fontScale) > 0.04) {
        d_->fontScale = fs;
        d_->rebuild();
    }
    if (d_->autoFramed)
        d_->applyPreset(d_->preset);
}

void FingerprintView::paintGL()
{
    if (!d_->glReady)
        return;
    // An export renders on a worker (up to ~1 s under llvmpipe): keep the last frame, try again.
    std::unique_lock<std::mutex> lock(vtkRenderLock(), std::try_to_lock);
    if (!lock.owns_lock()) {
        QTimer::singleShot(40, this, [this] { update(); });
        return;
    }
    vtkOpenGLState* st = d_->window->GetState();
    st->Reset();
    st->Push();
    st->vtkglDepthFunc(GL_LEQUAL);
    d_->window->Render();

    // VTK may have switched contexts; rebind Qt's FBO before blitting into it.
    makeCurrent();
    const double dpr = devicePixelRatioF();
    const int dw = static_cast<int>(std::lround(width() * dpr));
    const int dh = static_cast<int>(std::lround(height() * dpr));
    st->PushDrawFramebufferBinding();
    st->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    st->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
    const int* src = d_->window->GetSize();
    d_->window->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, dw, dh, GL_COLOR_BUFFER_BIT,
                                       GL_LINEAR);
    // Mesa composites a non-opaque alpha channel as transparent: force alpha to 1.
    st->vtkglDisable(GL_SCISSOR_TEST);
    st->vtkglColorMask(false, false, false, true);
    st->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    st->vtkglClear(GL_COLOR_BUFFER_BIT);
    st->vtkglColorMask(true, true, true, true);
    st->PopDrawFramebufferBinding();
    st->Pop();
}

void FingerprintView::mousePressEvent(QMouseEvent* e)
{
    d_->pressPos = e->position().toPoint();
    d_->autoFramed = false;
    if (d_->linked)
        d_->linked->d_->autoFramed = false;
    d_->pressed = true;
    const bool dbl = e->type() == QEvent::MouseButtonDblClick;
    switch (e->button()) {
    case Qt::LeftButton: d_->sendMouse(e, vtkCommand::LeftButtonPressEvent, dbl); break;
    case Qt::MiddleButton: d_->sendMouse(e, vtkCommand::MiddleButtonPressEvent, dbl); break;
    case Qt::RightButton: d_->sendMouse(e, vtkCommand::RightButtonPressEvent, dbl); break;
    default: break;
    }
    e->accept();
}

void FingerprintView::mouseReleaseEvent(QMouseEvent* e)
{
    switch (e->button()) {
    case Qt::LeftButton: d_->sendMouse(e, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: d_->sendMouse(e, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: d_->sendMouse(e, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
    }
    d_->pressed = e->buttons() != Qt::NoButton;
    if (e->button() == Qt::LeftButton
        && (e->position().toPoint() - d_->pressPos).manhattanLength() <= 4) {
        const auto [level, i] = d_->pickNode(e->position());
        (void)i;
        if (level >= 0)
            emit levelPicked(level);
    }
    e->accept();
}

void FingerprintView::mouseMoveEvent(QMouseEvent* e)
{
    d_->sendMouse(e, vtkCommand::MouseMoveEvent);
    if (e->buttons() == Qt::NoButton)
        d_->hover(e->position());
    else
        d_->hideHover();
    e->accept();
}

void FingerprintView::wheelEvent(QWheelEvent* e)
{
    const auto [x, y] = d_->toDisplay(e->position());
    d_->iren->SetEventInformation(x, y, (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                  (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    d_->autoFramed = false;
    if (d_->linked)
        d_->linked->d_->autoFramed = false;
    const int dy = e->angleDelta().y();
    if (dy > 0)
        d_->iren->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
    else if (dy < 0)
        d_->iren->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
    e->accept();
}

void FingerprintView::leaveEvent(QEvent* e)
{
    d_->hideHover();
    d_->iren->InvokeEvent(vtkCommand::LeaveEvent, e);
    QOpenGLWidget::leaveEvent(e);
}

} // namespace gp::ui
