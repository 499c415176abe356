#pragma once

namespace gp::ui {

// Installs the default QSurfaceFormat VTK's OpenGL2 backend needs (OpenGL 3.2 core, depth 24,
// stencil 8, alpha 8, no multisampling in Qt's context) and, if the variable is unset, selects
// Qt's GLX integration (QT_XCB_GL_INTEGRATION=xcb_glx; Debian's GLEW is GLX-only).
// Call it before the QApplication is constructed.
void installDefaultSurfaceFormat();

}   // namespace gp::ui
