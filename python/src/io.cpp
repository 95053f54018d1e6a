// mot3d.io: the readers and the result writer of `mot3d track`, over numpy.
#include "bindings.hpp"

#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/pipeline/track_sequence.hpp"
#ifdef MOT3D_PY_WITH_POINTCLOUD
#include "mot3d/pointcloud/pointcloud.hpp"
#endif

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace mot3d::python {

namespace {

/// One frame of a detection file as the tracker is stepped with it.
struct DetectionFrame {
  int frame = 0;
  double time = 0;     ///< seconds
  py::object ego_pose; ///< None or (4,) [x, y, z, yaw]
  py::array_t<double> boxes, scores, image_boxes;
  py::array_t<std::int64_t> categories;
};

DetectionFrame make_frame(int frame, double time, const std::optional<EgoPose>& pose,
                          const io::KittiDetection* first, std::size_t n) {
  DetectionFrame f;
  f.frame = frame;
  f.time = time;
  f.ego_pose = py::none();
  if (pose) {
    py::array_t<double> p(4);
    double* d = p.mutable_data();
    d[0] = pose->x, d[1] = pose->y, d[2] = pose->z, d[3] = pose->yaw;
    f.ego_pose = p;
  }
  const auto rows = static_cast<py::ssize_t>(n);
  f.boxes = new_array({rows, 7});
  f.scores = new_array({rows});
  f.image_boxes = new_array({rows, 4});
  f.categories = py::array_t<std::int64_t>(rows);
  double *b = f.boxes.mutable_data(), *s = f.scores.mutable_data(), *ib = f.image_boxes.mutable_data();
  std::int64_t* c = f.categories.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    const Detection& d = first[i].detection;
    put_box(b + 7 * i, d.box);
    s[i] = d.score;
    c[i] = static_cast<std::int64_t>(d.category);
    const Box2D x = d.image_box.value_or(Box2D{});  // the KITTI reader always sets it
    ib[4 * i] = x.x1, ib[4 * i + 1] = x.y1, ib[4 * i + 2] = x.x2, ib[4 * i + 3] = x.y2;
  }
  return f;
}

// Frames 0 .. num_frames-1 exactly as pipeline::track_sequence steps them (time from the
// pose when there are poses, else frame / frame_rate), empty frames included.
py::tuple read_sequence(const std::string& path, const std::vector<std::string>& categories,
                        const std::string& sequence, const std::string& calib_file, const std::string& poses_file,
                        double frame_rate) {
  const io::DetectionSource source(path, category_names(categories, "categories"));
  const std::string name = sequence.empty() ? source.sequences().at(0) : sequence;
  pipeline::SequenceInput in;
  {
    py::gil_scoped_release unlocked;
    in = pipeline::read_sequence_input(source, name, calib_file, poses_file, frame_rate);
  }
  py::list frames;
  std::size_t next = 0;
  for (int frame = 0; frame < in.num_frames; ++frame) {
    const std::size_t first = next;
    while (next < in.detections.size() && in.detections[next].frame == frame) ++next;
    double time = frame / in.frame_rate;
    std::optional<EgoPose> pose;
    if (!in.poses.empty()) {
      const auto& p = in.poses.at(frame);  // validate_sequence_input checked coverage
      time = p.time;
      pose = p.pose;
    }
    frames.append(make_frame(frame, time, pose, in.detections.data() + first, next - first));
  }
  return py::make_tuple(name, frames, in.calib ? py::cast(*in.calib) : py::none());
}

void write_tracking(const std::string& path, py::iterable results, const std::optional<io::KittiCalib>& calib) {
  std::vector<io::KittiObject> objects;
  for (py::handle item : results) {
    if (!py::isinstance<PyFrameResult>(item))
      throw py::type_error("results must hold mot3d.FrameResult objects (from Tracker.step), got " +
                           std::string(py::str(py::type::of(item).attr("__name__"))));
    const auto& r = item.cast<const PyFrameResult&>();
    pipeline::append_kitti_results(static_cast<int>(r.result.frame), r.result, r.detections, r.policy,
                                   calib ? &*calib : nullptr, objects);
  }
  py::gil_scoped_release unlocked;
  io::write_kitti_tracking(path, objects);
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<DetectionFrame>(m, "DetectionFrame", R"doc(
One frame of detections, ready for Tracker.step: frame, time (seconds), ego_pose (None or
[x, y, z, yaw]), boxes (N, 7) ground frame [x, y, z, l, w, h, yaw], scores (N,),
categories (N,) Category integers, image_boxes (N, 4) [x1, y1, x2, y2] pixels.
)doc")
      .def_readonly("frame", &DetectionFrame::frame)
      .def_readonly("time", &DetectionFrame::time)
      .def_readonly("ego_pose", &DetectionFrame::ego_pose)
      .def_readonly("boxes", &DetectionFrame::boxes)
      .def_readonly("scores", &DetectionFrame::scores)
      .def_readonly("categories", &DetectionFrame::categories)
      .def_readonly("image_boxes", &DetectionFrame::image_boxes)
      .def("__len__", [](const DetectionFrame& f) { return f.scores.shape(0); })
      .def("__repr__", [](const DetectionFrame& f) {
        return "<mot3d.io.DetectionFrame frame=" + std::to_string(f.frame) + " detections=" +
               std::to_string(f.scores.shape(0)) + ">";
      });

  py::class_<io::KittiCalib>(m, "KittiCalib", "KITTI calibration of one sequence: P2 (3, 4), R_rect (3, 3), Tr_velo_cam (3, 4).")
      .def_readonly("P2", &io::KittiCalib::P2)
      .def_readonly("R_rect", &io::KittiCalib::R_rect)
      .def_readonly("Tr_velo_cam", &io::KittiCalib::Tr_velo_cam);
  m.def("read_kitti_calib", &io::read_kitti_calib, py::arg("path"), "Reads calib/SSSS.txt.");
  m.def(
      "_list_sequences",
      [](const std::string& path, const std::vector<std::string>& categories) {
        return io::DetectionSource(path, category_names(categories, "categories")).sequences();
      },
      py::arg("path"), py::arg("categories"));
  m.def("_read_kitti_sequence", &read_sequence, py::arg("path"), py::arg("categories"), py::arg("sequence"),
        py::arg("calib_file"), py::arg("poses_file"), py::arg("frame_rate"));
  m.def("_write_kitti_tracking", &write_tracking, py::arg("path"), py::arg("results"), py::arg("calib"));
  m.def(
      "read_point_cloud",
      [](const std::string& path) -> py::array_t<float> {
#ifdef MOT3D_PY_WITH_POINTCLOUD
        pointcloud::PointCloud c;
        {
          py::gil_scoped_release unlocked;
          c = pointcloud::read_point_cloud(path);
        }
        py::array_t<float> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(c.size()), 4});
        float* out = a.mutable_data();
        for (std::size_t i = 0; i < c.size(); ++i, out += 4)
          out[0] = c.x[i], out[1] = c.y[i], out[2] = c.z[i], out[3] = c.intensity[i];
        return a;
#else
        (void)path;
        throw std::runtime_error("mot3d was built without point clouds (-DMOT3D_WITH_POINTCLOUD=OFF)");
#endif
      },
      py::arg("path"),
      "Reads a PCD, PLY, KITTI .bin or nuScenes .pcd.bin cloud: (N, 4) float32 [x, y, z, intensity], "
      "metres, the file's frame; points with a NaN coordinate are dropped.");
}

}  // namespace mot3d::python
