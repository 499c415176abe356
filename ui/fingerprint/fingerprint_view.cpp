// vtk_glew.h must come before any Qt OpenGL header in this translation unit.
#include <vtk_glew.h>

#include "fingerprint_view.hpp"

#include "fingerprint_camera.hpp"
#include "fingerprint_scene.hpp"
#include "fingerprint_text.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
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

using namespace fingerprint;

namespace detail {
QOpenGLContext* currentGLContext();   // vtk_surface_format.cpp
}

namespace {

// VTK is not thread-safe across render windows (the FreeType text cache, GLEW's entry points
// filled in by each new context): every VTK render, context creation and teardown in the
// process holds this lock. Export workers render under it; the on-screen views only try it.
std::mutex& vtkRenderLock() {
    static std::mutex m;
    return m;
}

bool g_cameraSyncing = false;

double widgetFontScale(int w, int h) {
    return std::clamp(std::sqrt(static_cast<double>(w) * h) / 760.0, 0.85, 1.25);
}

}   // namespace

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
    bool autoFramed = true;   // camera still where a preset put it (refit on resize / export)
    int builds = 0;

    double aspect() const {
        return q->height() > 0 ? static_cast<double>(q->width()) / q->height() : 1.5;
    }
    void applyPreset(Preset p) {
        preset = p;
        autoFramed = true;
        presetCamera(scene.ren, state, p, aspect());
        q->update();
    }

    explicit Impl(FingerprintView* view) : q(view) {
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

        cameraObserver = scene.ren->GetActiveCamera()->AddObserver(vtkCommand::ModifiedEvent, this,
                                                                   &Impl::onCameraModified);
    }

    ~Impl() {
        scene.ren->GetActiveCamera()->RemoveObserver(cameraObserver);
        window->RemoveAllObservers();
        iren->RemoveAllObservers();
    }

    void onMakeCurrent(vtkObject*, unsigned long, void*) {
        // Pitfall: re-making the widget context current inside VTK's render rebinds Qt's FBO.
        if (detail::currentGLContext() != q->context()) q->makeCurrent();
    }
    void onIsCurrent(vtkObject*, unsigned long, void* callData) {
        *static_cast<bool*>(callData) =
            detail::currentGLContext() == q->context() && q->context() != nullptr;
    }
    void onSupportsOpenGL(vtkObject*, unsigned long, void*) { window->SetSupportsOpenGL(1); }
    void onFrame(vtkObject*, unsigned long, void*) {}
    void onRenderRequest(vtkObject*, unsigned long, void*) { q->update(); }

    void onCameraModified(vtkObject*, unsigned long, void*) {
        if (g_cameraSyncing || !linked) return;
        CameraState mine, theirs;
        mine.read(scene.ren->GetActiveCamera());
        vtkCamera* other = linked->d_->scene.ren->GetActiveCamera();
        theirs.read(other);
        if (mine == theirs) return;
        g_cameraSyncing = true;
        linked->d_->preset = preset;
        linked->d_->autoFramed = autoFramed;
        mine.write(other);
        linked->d_->scene.ren->ResetCameraClippingRange();
        g_cameraSyncing = false;
        linked->update();
    }

    void rebuild() {
        ++builds;
        scene.rebuild(state, fontScale, true);
        picker->InitializePickList();
        if (scene.surface) picker->AddPickList(scene.surface);
        lastHoverLevel = lastHoverIndex = -2;
        q->update();
    }

    // Display coordinates (device pixels, VTK's origin bottom-left) of a widget position.
    std::pair<int, int> toDisplay(const QPointF& p) const {
        const double dpr = q->devicePixelRatioF();
        const int h = static_cast<int>(std::lround(q->height() * dpr));
        return {static_cast<int>(std::lround(p.x() * dpr)),
                h - 1 - static_cast<int>(std::lround(p.y() * dpr))};
    }

    // Picks the surface; returns (level, tau index) of the nearest grid node, or (-1,-1).
    std::pair<int, int> pickNode(const QPointF& pos) {
        if (!state.hasData || !scene.surface) return {-1, -1};
        const auto [x, y] = toDisplay(pos);
        if (!picker->Pick(x, y, 0.0, scene.ren) || picker->GetCellId() < 0) return {-1, -1};
        double w[3];
        picker->GetPickPosition(w);
        const int L = state.data.levels;
        const int level = std::clamp(static_cast<int>(std::lround(state.levelOfY(w[1]))), 0, L - 1);
        const double lt = state.xmin + w[0] / state.sx;
        const auto& t = state.data.log10_tau;
        int best = 0;
        for (int i = 1; i < static_cast<int>(t.size()); ++i)
            if (std::abs(t[i] - lt) < std::abs(t[best] - lt)) best = i;
        return {level, best};
    }

    void hideHover() {
        if (scene.hoverMarker && scene.hoverMarker->GetVisibility()) {
            scene.hoverMarker->VisibilityOff();
            scene.hoverText->VisibilityOff();
            q->update();
        }
        lastHoverLevel = lastHoverIndex = -2;
    }

    void hover(const QPointF& pos) {
        const auto [level, i] = pickNode(pos);
        if (level < 0) {
            hideHover();
            return;
        }
        if (level == lastHoverLevel && i == lastHoverIndex) return;
        lastHoverLevel = level;
        lastHoverIndex = i;
        const double lt = state.data.log10_tau[static_cast<std::size_t>(i)];
        const double la = state.value(level, i);
        const double tau = std::pow(10.0, lt);
        const double av = std::isfinite(la) ? std::pow(10.0, la) : kNaN;
        if (scene.hoverMarker && std::isfinite(la)) {
            scene.hoverMarker->SetPosition(state.X(lt), state.Y(level),
                                           state.Z(la) + 0.01 * kHeight);
            scene.hoverMarker->VisibilityOn();
            const QString what =
                state.data.diverging ? QStringLiteral("ratio") : QStringLiteral("AV");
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

    void sendMouse(QMouseEvent* e, unsigned long event, bool doubleClick = false) {
        const auto [x, y] = toDisplay(e->position());
        iren->SetEventInformation(x, y, (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                  (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                  doubleClick ? 1 : 0);
        iren->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
        iren->InvokeEvent(event, e);
    }
};

FingerprintView::FingerprintView(QWidget* parent)
    : QOpenGLWidget(parent), d_(std::make_unique<Impl>(this)) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    d_->rebuild();
    d_->applyPreset(Preset::Iso);
}

FingerprintView::~FingerprintView() {
    if (d_->linked && d_->linked->d_->linked == this) d_->linked->d_->linked = nullptr;
    std::lock_guard<std::mutex> lock(vtkRenderLock());
    makeCurrent();
    d_->window->Finalize();
    doneCurrent();
}

void FingerprintView::setData(const FingerprintData& fd) {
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
    s.hasData =
        n >= 2 && dd.levels >= 1 && std::isfinite(lo) &&
        dd.log10_avar.size() >= static_cast<std::size_t>(n) * static_cast<std::size_t>(dd.levels);
    if (s.hasData) {
        // The x box spans whole decades so the tick labels are integers.
        s.xmin = std::floor(dd.log10_tau.front() + 1e-9);
        s.xmax = std::ceil(dd.log10_tau.back() - 1e-9);
        if (!(s.xmax > s.xmin)) s.xmax = s.xmin + 1.0;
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
    if (s.highlight >= dd.levels) s.highlight = -1;
    d_->rebuild();
    resetCamera();
}

void FingerprintView::clear() {
    d_->state.data = FingerprintData{};
    d_->state.hasData = false;
    d_->state.highlight = -1;
    d_->rebuild();
    resetCamera();
}

void FingerprintView::setColorRange(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return;
    if (hi < lo) std::swap(lo, hi);
    if (hi == lo) hi = lo + 1e-6;
    d_->state.colorLo = lo;
    d_->state.colorHi = hi;
    d_->scene.setColorRange(d_->state);
    update();
}

std::pair<double, double> FingerprintView::dataRange() const {
    double a = std::numeric_limits<double>::infinity(), b = -a;
    if (d_->state.hasData)
        for (double v : d_->state.data.log10_avar)
            if (std::isfinite(v)) {
                a = std::min(a, v);
                b = std::max(b, v);
            }
    if (!std::isfinite(a)) return {kNaN, kNaN};
    return {a, b};
}

void FingerprintView::setHighlightedLevel(int level) {
    if (level < -1 || (d_->state.hasData && level >= d_->state.data.levels)) level = -1;
    if (level == d_->state.highlight) return;
    d_->state.highlight = level;
    // Only the tube and its legend change: the surface, axes and camera stay as they are.
    d_->scene.setHighlight(d_->state);
    update();
}

void FingerprintView::resetCamera() { setPreset(Preset::Iso); }

void FingerprintView::setPreset(Preset p) { d_->applyPreset(p); }

void FingerprintView::linkCamera(FingerprintView* other) {
    if (other == this) return;
    if (d_->linked && d_->linked->d_->linked == this) d_->linked->d_->linked = nullptr;
    d_->linked = other;
    if (!other) return;
    if (other->d_->linked && other->d_->linked != this) other->d_->linked->d_->linked = nullptr;
    other->d_->linked = this;
    d_->onCameraModified(nullptr, 0, nullptr);   // bring the partner to our view
}

struct FingerprintSnapshot {
    ViewState state;
    bool autoFramed = true;
    FingerprintView::Preset preset = FingerprintView::Preset::Iso;
    CameraState camera{};
};

std::shared_ptr<const FingerprintSnapshot> FingerprintView::snapshot() const {
    auto s = std::make_shared<FingerprintSnapshot>();
    s->state = d_->state;
    s->autoFramed = d_->autoFramed;
    s->preset = d_->preset;
    s->camera.read(d_->scene.ren->GetActiveCamera());
    return s;
}

QImage FingerprintView::renderSnapshot(const FingerprintSnapshot& snap, QSize size) {
    if (!size.isValid() || size.isEmpty()) size = QSize(1600, 1000);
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

QImage FingerprintView::renderToImage(QSize size) {
    if (!size.isValid() || size.isEmpty()) size = QSize(1600, 1000);
    QImage out = renderSnapshot(*snapshot(), size);

    // Never hand back a blank image: fall back to the widget's own framebuffer.
    auto uniform = [](const QImage& im) {
        if (im.isNull()) return true;
        const QRgb first = im.pixel(0, 0);
        for (int y = 0; y < im.height(); y += 3)
            for (int x = 0; x < im.width(); x += 3)
                if (im.pixel(x, y) != first) return false;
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
std::pair<double, double> FingerprintView::colorRange() const {
    return {d_->state.colorLo, d_->state.colorHi};
}

void FingerprintView::setAxesVisible(bool on) {
    if (d_->state.axes == on) return;
    d_->state.axes = on;
    d_->rebuild();
}

bool FingerprintView::axesVisible() const { return d_->state.axes; }

int FingerprintView::sceneBuilds() const { return d_->builds; }

void FingerprintView::setBackground(const QColor& bottom, const QColor& top) {
    d_->state.bgBottom = bottom;
    d_->state.bgTop = top;
    d_->scene.setBackground(d_->state);
    update();
}

std::pair<QColor, QColor> FingerprintView::background() const {
    return {d_->state.bgBottom, d_->state.bgTop};
}

void FingerprintView::initializeGL() {
    std::lock_guard<std::mutex> lock(vtkRenderLock());
    d_->window->SetReadyForRendering(true);
    d_->window->SetUseOffScreenBuffers(false);
    d_->window->OpenGLInitContext();
    d_->glReady = true;
}

void FingerprintView::resizeGL(int w, int h) {
    const double dpr = devicePixelRatioF();
    const int dw = static_cast<int>(std::lround(w * dpr)),
              dh = static_cast<int>(std::lround(h * dpr));
    d_->window->SetSize(dw, dh);
    d_->iren->SetSize(dw, dh);
    d_->iren->UpdateSize(dw, dh);
    const double fs = dpr * widgetFontScale(w, h);
    if (std::abs(fs - d_->fontScale) > 0.04) {
        d_->fontScale = fs;
        d_->rebuild();
    }
    if (d_->autoFramed) d_->applyPreset(d_->preset);
}

void FingerprintView::paintGL() {
    if (!d_->glReady) return;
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

void FingerprintView::mousePressEvent(QMouseEvent* e) {
    d_->pressPos = e->position().toPoint();
    d_->autoFramed = false;
    if (d_->linked) d_->linked->d_->autoFramed = false;
    d_->pressed = true;
    const bool dbl = e->type() == QEvent::MouseButtonDblClick;
    switch (e->button()) {
        case Qt::LeftButton:
            d_->sendMouse(e, vtkCommand::LeftButtonPressEvent, dbl);
            break;
        case Qt::MiddleButton:
            d_->sendMouse(e, vtkCommand::MiddleButtonPressEvent, dbl);
            break;
        case Qt::RightButton:
            d_->sendMouse(e, vtkCommand::RightButtonPressEvent, dbl);
            break;
        default:
            break;
    }
    e->accept();
}

void FingerprintView::mouseReleaseEvent(QMouseEvent* e) {
    switch (e->button()) {
        case Qt::LeftButton:
            d_->sendMouse(e, vtkCommand::LeftButtonReleaseEvent);
            break;
        case Qt::MiddleButton:
            d_->sendMouse(e, vtkCommand::MiddleButtonReleaseEvent);
            break;
        case Qt::RightButton:
            d_->sendMouse(e, vtkCommand::RightButtonReleaseEvent);
            break;
        default:
            break;
    }
    d_->pressed = e->buttons() != Qt::NoButton;
    if (e->button() == Qt::LeftButton &&
        (e->position().toPoint() - d_->pressPos).manhattanLength() <= 4) {
        const auto [level, i] = d_->pickNode(e->position());
        (void)i;
        if (level >= 0) emit levelPicked(level);
    }
    e->accept();
}

void FingerprintView::mouseMoveEvent(QMouseEvent* e) {
    d_->sendMouse(e, vtkCommand::MouseMoveEvent);
    if (e->buttons() == Qt::NoButton)
        d_->hover(e->position());
    else
        d_->hideHover();
    e->accept();
}

void FingerprintView::wheelEvent(QWheelEvent* e) {
    const auto [x, y] = d_->toDisplay(e->position());
    d_->iren->SetEventInformation(x, y, (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                  (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    d_->autoFramed = false;
    if (d_->linked) d_->linked->d_->autoFramed = false;
    const int dy = e->angleDelta().y();
    if (dy > 0)
        d_->iren->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
    else if (dy < 0)
        d_->iren->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
    e->accept();
}

void FingerprintView::leaveEvent(QEvent* e) {
    d_->hideHover();
    d_->iren->InvokeEvent(vtkCommand::LeaveEvent, e);
    QOpenGLWidget::leaveEvent(e);
}

}   // namespace gp::ui