// A headless OpenGL 3.2 core context that VTK's vtkGenericOpenGLRenderWindow draws on.
// One implementation is compiled, chosen by the MOT3D_GL CMake option: gl_context_osmesa.cpp
// (default, software) or gl_context_egl.cpp (GPU servers). Each also defines the glX*
// functions that Debian's GLX-flavoured GLEW calls (see docs/render.md, "Headless").
#pragma once

#include <memory>
#include <string>

namespace mot3d::viewer::detail {

class GlContext {
 public:
  /// Creates the context and makes it current with a width x height pixel buffer.
  /// Throws std::runtime_error with a readable reason when no context can be created.
  static std::unique_ptr<GlContext> create(int width, int height);
  virtual ~GlContext() = default;
  /// Makes the context current (again) for a buffer of this size.
  virtual void make_current(int width, int height) = 0;
  /// e.g. "OSMesa (Mesa 22.3.6, llvmpipe)".
  virtual std::string description() const = 0;
};

}  // namespace mot3d::viewer::detail
