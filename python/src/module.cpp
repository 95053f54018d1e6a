// The _mot3d extension module; mot3d/__init__.py re-exports it with docstrings.
#include "bindings.hpp"

#include "mot3d/field_error.hpp"
#include "mot3d/io/errors.hpp"

namespace mot3d::python {

PYBIND11_MODULE(_mot3d, m) {
  m.doc() = "C++ core of the mot3d package (use `import mot3d`).";
  m.attr("__version__") = MOT3D_VERSION;
  // "path:line: message" errors of the readers; a ValueError, so callers may catch either.
  py::register_exception<io::ParseError>(m, "ParseError", PyExc_ValueError);
  bind_config(m);
  bind_tracker(m);
  auto io = m.def_submodule("io", "Readers and writers (KITTI, point clouds).");
  bind_io(io);
  auto eval = m.def_submodule("eval", "KITTI and nuScenes tracking metrics.");
  bind_eval(eval);
  auto render = m.def_submodule("render", "Headless renderer (VTK).");
  bind_render(render);
}

}  // namespace mot3d::python

#ifndef MOT3D_PY_WITH_VIEWER
namespace mot3d::python {
// Built without the viewer: mot3d.render reports it (python/mot3d/render.py).
void bind_render(py::module_& m) { m.attr("available") = false; }
}  // namespace mot3d::python
#endif
