#pragma once
// Whether this platform can give the preview an OpenGL context. The offscreen platform cannot
// (a window holding a QOpenGLWidget crashes there), so the preview falls back to a placeholder.

class QWidget;

namespace kg::widgets {

// True when a QOpenGLContext can be created on the current platform.
bool openGlAvailable();

} // namespace kg::widgets
