// GL context through EGL with no surface (GPU servers; Mesa's software device otherwise),
// plus the glX* interposition that lets Debian's GLX-built GLEW initialise on it. Compiled
// into an OBJECT library linked straight into every rendering executable (see
// gl_context_osmesa.cpp for why). Built instead of OSMesa with -DMOT3D_GL=EGL.
#include "gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace mot3d::viewer::detail {

namespace {

std::string egl_error() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(eglGetError()));
  return buf;
}

// A core 3.2 context on `dpy`, or EGL_NO_CONTEXT with the reason appended to `why`.
EGLContext try_display(EGLDisplay dpy, std::string& why) {
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
    why += " eglInitialize failed (" + egl_error() + ");";
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why += " no desktop OpenGL API;";
    return EGL_NO_CONTEXT;
  }
  const EGLint with_pbuffer[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                 EGL_DEPTH_SIZE, 24, EGL_NONE};
  const EGLint any_surface[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, with_pbuffer, &config, 1, &n) || n < 1)
    if (!eglChooseConfig(dpy, any_surface, &config, 1, &n) || n < 1) {
      why += " no RGBA8 + depth24 OpenGL config;";
      return EGL_NO_CONTEXT;
    }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) {
    why += " eglCreateContext(3.2 core) failed (" + egl_error() + ");";
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    why += " surfaceless eglMakeCurrent failed (" + egl_error() + ");";
    eglDestroyContext(dpy, ctx);
    return EGL_NO_CONTEXT;
  }
  return ctx;
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    std::string why;
    // Devices first: GPU drivers (NVIDIA) and Mesa's software device both appear here.
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (query_devices && platform_display) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (query_devices(16, devices, &count)) {
        for (EGLint i = 0; i < count && ctx_ == EGL_NO_CONTEXT; ++i) {
          dpy_ = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          why += " device " + std::to_string(i) + ":";
          ctx_ = try_display(dpy_, why);
          if (ctx_ != EGL_NO_CONTEXT) kind_ = "EGL device " + std::to_string(i);
        }
      } else {
        why += " eglQueryDevicesEXT failed;";
      }
      if (ctx_ == EGL_NO_CONTEXT) {
        dpy_ = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        why += " surfaceless:";
        ctx_ = try_display(dpy_, why);
        if (ctx_ != EGL_NO_CONTEXT) kind_ = "EGL surfaceless";
      }
    } else {
      why += " EGL_EXT_device_enumeration/platform_base missing;";
    }
    if (ctx_ == EGL_NO_CONTEXT)
      throw std::runtime_error("cannot create an EGL OpenGL 3.2 core context:" + why +
                               " (on CPU machines install libegl-mesa0, or build with -DMOT3D_GL=OSMESA)");
    const char* vendor = eglQueryString(dpy_, EGL_VENDOR);
    kind_ += std::string(" (") + (vendor ? vendor : "?") + ")";
  }
  // The display is not terminated: EGL hands every context on a device the same display,
  // and eglTerminate would destroy the other renderers' contexts with it.
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_) eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy_, ctx_);
  }
  // VTK renders into its own framebuffer object, so there is no surface to resize.
  void make_current(int width, int height) override {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
      throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixel GL buffer (1 to 16384 pixels per side)");
    if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw std::runtime_error("eglMakeCurrent failed (" + egl_error() + ")");
  }
  std::string description() const override { return kind_; }

 private:
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  std::string kind_;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create(int width, int height) {
  auto ctx = std::make_unique<EglContext>();
  ctx->make_current(width, height);
  return ctx;
}

}  // namespace mot3d::viewer::detail

// The glX functions GLEW calls are defined once, in glx_interposition.cpp; this context
// answers their gl* lookups.
void* mot3d_viewer_gl_proc_address(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
