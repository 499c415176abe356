#include "vtk_surface_format.hpp"

#include <QByteArray>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QtGlobal>

namespace gp::ui {

void installDefaultSurfaceFormat() {
    if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION"))
        qputenv("QT_XCB_GL_INTEGRATION", QByteArray("xcb_glx"));

    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 2);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    fmt.setRedBufferSize(8);
    fmt.setGreenBufferSize(8);
    fmt.setBlueBufferSize(8);
    fmt.setAlphaBufferSize(8);
    fmt.setDepthBufferSize(24);
    fmt.setStencilBufferSize(8);
    fmt.setSamples(0);   // VTK multisamples in its own framebuffer
    fmt.setStereo(false);
    QSurfaceFormat::setDefaultFormat(fmt);
}

namespace detail {
// Lives here (not in fingerprint_view.cpp) because <QOpenGLContext> must not follow glew.h.
QOpenGLContext* currentGLContext() { return QOpenGLContext::currentContext(); }
}   // namespace detail

}   // namespace gp::ui
