// Software GL context through OSMesa, plus the glX* interposition that lets Debian's
// GLX-built GLEW initialise on it. This file is compiled into an OBJECT library whose
// objects go straight into every executable that links mot3d_viewer, so the glX*
// definitions are always present (an archive member would only be pulled in when
// referenced, and nothing in our code references them: libGLEW does, at run time).
#include "gl_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>
#include <cstring>

namespace mot3d::viewer::detail {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,  OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_)
      throw std::runtime_error(
          "cannot create an OSMesa OpenGL 3.2 core context: Mesa's software renderer refused (check that "
          "libosmesa6 is installed and that no MESA_GL_VERSION_OVERRIDE below 3.2 is set)");
    make_current(width, height);
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

  void make_current(int width, int height) override {
    // VTK's framebuffer needs renderbuffers of this size; Mesa's limit is 16384 per side.
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
      throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixel GL buffer (1 to 16384 pixels per side)");
    const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    if (buffer_.size() != bytes) buffer_.assign(bytes, 0);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("OSMesa cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixel context current (out of memory?)");
  }

  std::string description() const override { return "OSMesa (software, Mesa llvmpipe)"; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace mot3d::viewer::detail

// The glX functions GLEW calls are defined once, in glx_interposition.cpp; this context
// answers their gl* lookups.
void* mot3d_viewer_gl_proc_address(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
