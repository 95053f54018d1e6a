// Every viewer test runs with DISPLAY unset, as on a headless server: the renderer must
// never touch X. Done before main() so it also covers gtest's own setup.
#include <cstdlib>

namespace {
const bool kDisplayUnset = [] {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  return true;
}();
}  // namespace
