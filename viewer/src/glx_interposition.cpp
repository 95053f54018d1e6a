// glX interposition for the headless contexts (OSMesa and EGL alike).
// GLEW (glewInit/glxewInit) resolves every entry point through glXGetProcAddressARB and
// wants glXGetCurrentDisplay() != NULL. Defining these in the executable overrides libGL's
// for the whole process (ELF interposition): gl* names are answered by the context in use
// (mot3d_viewer_gl_proc_address, in gl_context_osmesa.cpp or gl_context_egl.cpp), glX* ones
// by stubs. Declared with plain pointer types so that no X11 header is needed.
#include <cstring>

void* mot3d_viewer_gl_proc_address(const char* name);

namespace {
using ProcAddress = void (*)();
int dummy_display = 0;  // any non-null pointer satisfies glxewInit; it is never dereferenced
void* fake_current_display() { return &dummy_display; }
}  // namespace

extern "C" {

__attribute__((visibility("default"))) ProcAddress glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strncmp(n, "glX", 3) == 0)
    return std::strcmp(n, "glXGetCurrentDisplay") == 0 ? reinterpret_cast<ProcAddress>(&fake_current_display)
                                                       : nullptr;
  return reinterpret_cast<ProcAddress>(mot3d_viewer_gl_proc_address(n));
}

__attribute__((visibility("default"))) ProcAddress glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) { return ""; }

}  // extern "C"
