// Shared declarations of the _mot3d extension: one bind_* function per source file, the
// frame result the tracker returns, and the array checks every entry point uses.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/types.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace mot3d::python {

namespace py = pybind11;

/// What Tracker.step returns: the C++ result plus what writing it as KITTI lines needs
/// (the frame's detections and the tracker's output policy), so that
/// io.write_kitti_tracking writes what `mot3d track` writes.
struct PyFrameResult {
  FrameResult result;
  std::vector<Detection> detections;
  OutputPolicy policy;
};

void bind_config(py::module_& m);
void bind_tracker(py::module_& m);
void bind_io(py::module_& m);
void bind_eval(py::module_& m);
void bind_render(py::module_& m);

// --- array arguments (arrays.cpp) ---

/// `obj` as a 2-D float64 array of `cols` columns: a view when it already is one, else
/// converted (any real dtype). N = 0 may also be given as an empty sequence. Throws
/// TypeError for non-array-like objects and ValueError ("boxes must be (N, 7), got (3, 6)")
/// for wrong shapes, dtypes, a row count other than `rows` (>= 0) or non-finite values.
py::array_t<double> matrix_arg(py::handle obj, const char* name, py::ssize_t cols, py::ssize_t rows = -1);
/// Same for a 1-D array of `rows` entries (>= 0: required length).
py::array_t<double> vector_arg(py::handle obj, const char* name, py::ssize_t rows = -1);
/// Categories as names ("Car", case-insensitive) or integers (Category values), one per row.
std::vector<Category> categories_arg(py::handle obj, const char* name, py::ssize_t rows);
/// Category names, e.g. ["Car", "Cyclist"]; ValueError for unknown ones.
std::vector<Category> category_names(const std::vector<std::string>& names, const char* argument);

/// A new (rows, cols) float64 array / (rows, a, b) array, filled by the caller.
py::array_t<double> new_array(std::vector<py::ssize_t> shape);

/// The 7 numbers [x, y, z, l, w, h, yaw] of a box (metres, radians).
void put_box(double* out, const Box3D& b);

}  // namespace mot3d::python
