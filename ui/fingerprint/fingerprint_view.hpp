#pragma once
// EMDAV "fingerprint" view: a colour-mapped 3D surface of log10 AV over (log10 tau, IMF level),
// rendered with VTK 9.1 inside a plain QOpenGLWidget (no QVTKOpenGLNativeWidget: that is Qt5-only
// on Debian 12).  Call gp::ui::installDefaultSurfaceFormat() before creating the QApplication.
#include "fingerprint_data.hpp"

#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QSize>

#include <memory>
#include <utility>

namespace gp::ui {

// What the view shows (surface, colours, camera), copied: any thread can render it offscreen.
struct FingerprintSnapshot;

class FingerprintView : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class Preset { Iso, Top, Side };

    explicit FingerprintView(QWidget* parent = nullptr);
    ~FingerprintView() override;

    void setData(const FingerprintData& d);   // rebuilds the surface
    void clear();                             // back to the empty state ("No analysis yet")
    void setColorRange(double lo,
                       double hi);   // shared colour scale (log10 AV); call after setData
    std::pair<double, double> dataRange() const;   // min/max finite log10 AV ({NaN,NaN} if none)
    void setHighlightedLevel(int level);           // thicker curve in a highlight colour; -1 = none
    void resetCamera();
    void setPreset(Preset p);
    void linkCamera(
        FingerprintView* other);        // camera changes mirrored both ways (nullptr unlinks)
    QImage renderToImage(QSize size);   // offscreen render at the given size (GUI thread)
    // The view as it is now, for renderSnapshot on another thread (an export worker).
    std::shared_ptr<const FingerprintSnapshot> snapshot() const;
    // Offscreen render of a snapshot in its own VTK window and GL context; callable from any
    // thread. All VTK rendering in the process is serialised by one lock: while a worker
    // renders, the on-screen views keep their last frame instead of blocking the GUI thread.
    // May return a blank image where offscreen GL fails (renderToImage then falls back).
    static QImage renderSnapshot(const FingerprintSnapshot& s, QSize size);

    // Extras (not needed by the main window, used by tests / export options).
    bool hasData() const;
    int highlightedLevel() const;
    std::pair<double, double> colorRange() const;
    void setAxesVisible(bool on);
    bool axesVisible() const;
    // Vertical background gradient; pass the same colour twice for a solid background.
    void setBackground(const QColor& bottom, const QColor& top);
    std::pair<QColor, QColor> background() const;   // (bottom, top)
    // How often the on-screen scene was built from scratch (new data, axes, font scale); a
    // highlight, colour range or background change updates its props in place.
    int sceneBuilds() const;

signals:
    void levelPicked(int level);                               // click on the surface
    void pointHovered(int level, double tau_s, double avar);   // hover readout (grid node)

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void leaveEvent(QEvent* e) override;

private:
    struct Impl;
    friend struct Impl;
    std::unique_ptr<Impl> d_;
};

}   // namespace gp::ui
