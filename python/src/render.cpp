// mot3d.render (built with the viewer only): one frame through viewer::render_frame_rgb.
#include "bindings.hpp"

#include "mot3d/viewer/render_frame.hpp"

#include <pybind11/stl.h>

#include <memory>

namespace mot3d::python {

namespace {

std::shared_ptr<const pointcloud::PointCloud> cloud_arg(py::handle obj) {
  if (obj.is_none()) return nullptr;
  const auto p = matrix_arg(obj, "points", 4).unchecked<2>();
  auto c = std::make_shared<pointcloud::PointCloud>();
  c->reserve(static_cast<std::size_t>(p.shape(0)));
  for (py::ssize_t i = 0; i < p.shape(0); ++i)
    c->push_back(static_cast<float>(p(i, 0)), static_cast<float>(p(i, 1)), static_cast<float>(p(i, 2)),
                 static_cast<float>(p(i, 3)));
  c->has_intensity = true;
  return c;
}

std::vector<Box3D> boxes_arg(py::handle obj, const char* name) {
  std::vector<Box3D> out;
  if (obj.is_none()) return out;
  const auto b = matrix_arg(obj, name, 7).unchecked<2>();
  for (py::ssize_t i = 0; i < b.shape(0); ++i) out.push_back({b(i, 0), b(i, 1), b(i, 2), b(i, 3), b(i, 4), b(i, 5), b(i, 6)});
  return out;
}

py::array_t<std::uint8_t> render_frame(py::handle points, py::handle result, py::handle det_boxes,
                                       py::handle det_categories, py::handle gt_boxes, int width, int height,
                                       const std::string& view, const std::string& style_file) {
  viewer::FrameInput in;
  in.points = cloud_arg(points);
  if (!result.is_none()) {
    if (!py::isinstance<PyFrameResult>(result))
      throw py::type_error("result must be None or a mot3d.FrameResult, got " +
                           std::string(py::str(py::type::of(result).attr("__name__"))));
    const auto& r = result.cast<const PyFrameResult&>();
    in.frame = r.result.frame;
    in.time = r.result.time;
    in.tracks = r.result.tracks;
  }
  for (const Box3D& b : boxes_arg(det_boxes, "detections")) in.detections.push_back(Detection{b, Category::Unknown, 1.0, {}, {}});
  if (!det_categories.is_none()) {
    const auto c = categories_arg(det_categories, "categories", static_cast<py::ssize_t>(in.detections.size()));
    for (std::size_t i = 0; i < c.size(); ++i) in.detections[i].category = c[i];
  }
  for (const Box3D& b : boxes_arg(gt_boxes, "gt")) in.ground_truth.push_back({-1, "Car", b});
  in.sequence_has_tracks = !result.is_none();
  in.sequence_has_detections = !in.detections.empty();
  in.sequence_has_ground_truth = !in.ground_truth.empty();
  viewer::Style style = style_file.empty() ? viewer::Style{} : viewer::load_style(style_file);
  style.view = viewer::view_mode_from_string(view);
  auto image = std::make_unique<viewer::Image>();
  {
    py::gil_scoped_release unlocked;
    *image = viewer::render_frame_rgb(in, style, width, height);
  }
  // The array is a view of the image's pixels; the capsule frees them with the array.
  viewer::Image* raw = image.release();
  py::capsule owner(raw, [](void* p) { delete static_cast<viewer::Image*>(p); });
  return py::array_t<std::uint8_t>({static_cast<py::ssize_t>(raw->height), static_cast<py::ssize_t>(raw->width),
                                    py::ssize_t{3}},
                                   raw->rgb.data(), owner);
}

}  // namespace

void bind_render(py::module_& m) {
  m.attr("available") = true;
  m.def("frame", &render_frame, py::arg("points"), py::arg("result"), py::arg("detections"), py::arg("categories"),
        py::arg("gt"), py::arg("width"), py::arg("height"), py::arg("view"), py::arg("style"),
        "One frame as (height, width, 3) uint8 RGB (see mot3d.render.frame).");
}

}  // namespace mot3d::python
