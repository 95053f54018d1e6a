// Tracker.step over numpy arrays, its frame result and the per-track reports.
#include "bindings.hpp"

#include "mot3d/io/limits.hpp"
#include "mot3d/tracker.hpp"

#include <cmath>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

namespace mot3d::python {

namespace {

std::vector<Detection> detections_from_arrays(py::handle boxes, py::handle scores, py::handle categories,
                                              py::handle image_boxes, py::handle velocities) {
  const auto b = matrix_arg(boxes, "boxes", 7).unchecked<2>();
  const py::ssize_t n = b.shape(0);
  const auto s = vector_arg(scores, "scores", n).unchecked<1>();
  const std::vector<Category> c = categories_arg(categories, "categories", n);
  std::vector<Detection> dets(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    Detection& d = dets[static_cast<std::size_t>(i)];
    d.box = {b(i, 0), b(i, 1), b(i, 2), b(i, 3), b(i, 4), b(i, 5), b(i, 6)};
    d.score = s(i);
    d.category = c[static_cast<std::size_t>(i)];
  }
  if (!image_boxes.is_none()) {
    const auto ib = matrix_arg(image_boxes, "image_boxes", 4, n).unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) dets[static_cast<std::size_t>(i)].image_box = Box2D{ib(i, 0), ib(i, 1), ib(i, 2), ib(i, 3)};
  }
  if (!velocities.is_none()) {
    const auto v = matrix_arg(velocities, "velocities", 2, n).unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) dets[static_cast<std::size_t>(i)].velocity = Eigen::Vector2d(v(i, 0), v(i, 1));
  }
  return dets;
}

std::optional<EgoPose> pose_arg(py::handle obj) {
  if (obj.is_none()) return std::nullopt;
  if (!py::isinstance<py::array>(obj) && !py::isinstance<py::sequence>(obj))
    throw py::type_error("ego_pose must be None or [x, y, z, yaw] (4,), got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))));
  const auto p = vector_arg(obj, "ego_pose", 4).unchecked<1>();
  return EgoPose{p(0), p(1), p(2), p(3)};
}

// One column per track: out[i] = f(track i).
template <class T, class F>
py::array_t<T> column(const FrameResult& r, F f) {
  py::array_t<T> a(static_cast<py::ssize_t>(r.tracks.size()));
  auto v = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < r.tracks.size(); ++i) v(static_cast<py::ssize_t>(i)) = f(r.tracks[i]);
  return a;
}

// (M, rows, cols) from a fixed-size Eigen matrix of each track.
template <class F>
py::array_t<double> stacked(const FrameResult& r, py::ssize_t rows, py::ssize_t cols, F f) {
  const auto m = static_cast<py::ssize_t>(r.tracks.size());
  py::array_t<double> a(cols == 0 ? std::vector<py::ssize_t>{m, rows} : std::vector<py::ssize_t>{m, rows, cols});
  double* out = a.mutable_data();
  for (const TrackReport& t : r.tracks) {
    const auto e = f(t);  // row-major copy below, whatever Eigen's storage order
    for (py::ssize_t i = 0; i < rows; ++i)
      for (py::ssize_t j = 0; j < (cols == 0 ? 1 : cols); ++j) *out++ = cols == 0 ? e(i) : e(i, j);
  }
  return a;
}

py::array_t<double> box_array(const Box3D& b) {
  py::array_t<double> a(7);
  put_box(a.mutable_data(), b);
  return a;
}

}  // namespace

void bind_tracker(py::module_& m) {
  py::enum_<Category>(m, "Category", "Object classes; arrays hold their integer values.")
      .value("Car", Category::Car)
      .value("Pedestrian", Category::Pedestrian)
      .value("Cyclist", Category::Cyclist)
      .value("Unknown", Category::Unknown);
  py::enum_<MotionModelKind>(m, "MotionModel", "Motion model of a track (state layouts: StateField).")
      .value("CTRV", MotionModelKind::CTRV)
      .value("CV", MotionModelKind::CV)
      .value("SeedCtrv", MotionModelKind::SeedCtrv)
      .value("SeedCv", MotionModelKind::SeedCv);
  py::enum_<StateField>(m, "StateField", "Named filter state quantities (TrackReport.value, covariance_of).")
      .value("X", StateField::X)
      .value("Y", StateField::Y)
      .value("Z", StateField::Z)
      .value("Yaw", StateField::Yaw)
      .value("V", StateField::V)
      .value("YawRate", StateField::YawRate)
      .value("Vx", StateField::Vx)
      .value("Vy", StateField::Vy)
      .value("Vz", StateField::Vz);

  using TR = TrackReport;
  py::class_<TR>(m, "TrackReport", R"doc(
What the tracker reports about one live track after a frame (C++ TrackReport). Ground
frame of the detections (ego frame when step got an ego pose); metres, radians, seconds.
A view into its FrameResult, read-only.
)doc")
      .def_readonly("id", &TR::id)
      .def_readonly("category", &TR::category)
      .def_property_readonly("box", [](const TR& t) { return box_array(t.box); }, "Filtered box [x, y, z, l, w, h, yaw].")
      .def_readonly("confidence", &TR::confidence, "Paper eq. 2, in [0, 1].")
      .def_readonly("high_confidence", &TR::high_confidence, "confidence > tau_c.")
      .def_readonly("associated", &TR::associated, "Got a detection this frame.")
      .def_readonly("reported", &TR::reported, "Passes the output policy (written to result files).")
      .def_readonly("score", &TR::score, "Score written to result files.")
      .def_readonly("detection_index", &TR::detection_index, "Row of this frame's detections, -1 if none.")
      .def_readonly("birth_frame", &TR::birth_frame)
      .def_readonly("num_associated", &TR::num_associated, "L: frames with an associated detection.")
      .def_readonly("num_missed", &TR::num_missed, "W: frames since birth without one.")
      .def_readonly("speed", &TR::speed, "m/s on the ground plane.")
      .def_readonly("motion", &TR::motion)
      .def_readonly("state", &TR::state, "Full filter state, layout of StateField for `motion`.")
      .def_readonly("covariance", &TR::covariance, "Full state covariance.")
      .def_readonly("predicted_xy", &TR::predicted_xy, "Position predicted predict_dt ahead, metres.")
      .def_readonly("predicted_cov_xy", &TR::predicted_cov_xy, "Its 2x2 covariance, square metres.")
      .def("x", &TR::x, "metres")
      .def("y", &TR::y, "metres")
      .def("z", &TR::z, "metres")
      .def("yaw", &TR::yaw, "radians, (-pi, pi]")
      .def("v", &TR::v, "Speed along the heading, m/s (negative backwards).")
      .def("yaw_rate", &TR::yaw_rate, "rad/s")
      .def("vz", &TR::vz, "m/s")
      .def("value", &TR::value, py::arg("field"), "Any StateField, derived ones included.")
      .def("pose_covariance", &TR::pose_covariance, "4x4 covariance of (x, y, z, yaw).")
      .def("covariance_of", &TR::covariance_of, py::arg("fields"), "Covariance of the listed StateFields.")
      .def("__repr__", [](const TR& t) {
        return "<mot3d.TrackReport id=" + std::to_string(t.id) + " " + to_string(t.category) +
               " confidence=" + std::to_string(t.confidence) + (t.reported ? " reported" : "") + ">";
      });

  py::class_<PyFrameResult>(m, "FrameResult", R"doc(
Result of Tracker.step: every live track (filter on `reported` for what result files hold).
Array attributes have one row per track, built from the C++ result on each access:
ids (M,) int64, boxes (M, 7) [x, y, z, l, w, h, yaw], categories (M,) int (Category values),
scores, confidence (M,) float64, high_confidence, reported, associated (M,) bool,
detection_index (M,) int, covariance (M, 4, 4) pose covariance of (x, y, z, yaw),
predicted_xy (M, 2), predicted_cov_xy (M, 2, 2). `tracks` lists TrackReport objects.
)doc")
      .def_property_readonly("frame", [](const PyFrameResult& r) { return r.result.frame; })
      .def_property_readonly("time", [](const PyFrameResult& r) { return r.result.time; }, "seconds")
      .def_property_readonly("ids", [](const PyFrameResult& r) { return column<std::int64_t>(r.result, [](const TR& t) { return t.id; }); })
      .def_property_readonly("boxes", [](const PyFrameResult& r) {
        py::array_t<double> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(r.result.tracks.size()), 7});
        double* out = a.mutable_data();
        for (const TR& t : r.result.tracks) put_box(out, t.box), out += 7;
        return a;
      })
      .def_property_readonly("categories", [](const PyFrameResult& r) {
        return column<std::int64_t>(r.result, [](const TR& t) { return static_cast<std::int64_t>(t.category); });
      })
      .def_property_readonly("scores", [](const PyFrameResult& r) { return column<double>(r.result, [](const TR& t) { return t.score; }); })
      .def_property_readonly("confidence", [](const PyFrameResult& r) { return column<double>(r.result, [](const TR& t) { return t.confidence; }); })
      .def_property_readonly("high_confidence", [](const PyFrameResult& r) { return column<bool>(r.result, [](const TR& t) { return t.high_confidence; }); })
      .def_property_readonly("reported", [](const PyFrameResult& r) { return column<bool>(r.result, [](const TR& t) { return t.reported; }); })
      .def_property_readonly("associated", [](const PyFrameResult& r) { return column<bool>(r.result, [](const TR& t) { return t.associated; }); })
      .def_property_readonly("detection_index", [](const PyFrameResult& r) {
        return column<std::int64_t>(r.result, [](const TR& t) { return static_cast<std::int64_t>(t.detection_index); });
      })
      .def_property_readonly("covariance", [](const PyFrameResult& r) {
        return stacked(r.result, 4, 4, [](const TR& t) { return Eigen::Matrix4d(t.pose_covariance()); });
      })
      .def_property_readonly("predicted_xy", [](const PyFrameResult& r) {
        return stacked(r.result, 2, 0, [](const TR& t) { return t.predicted_xy; });
      })
      .def_property_readonly("predicted_cov_xy", [](const PyFrameResult& r) {
        return stacked(r.result, 2, 2, [](const TR& t) { return t.predicted_cov_xy; });
      })
      .def_property_readonly("tracks", [](py::object self) {
        const auto& r = self.cast<const PyFrameResult&>();
        py::list out;
        for (const TR& t : r.result.tracks) out.append(py::cast(&t, py::return_value_policy::reference_internal, self));
        return out;
      }, "TrackReport of every live track (views, valid as long as the result).")
      .def("__len__", [](const PyFrameResult& r) { return r.result.tracks.size(); })
      .def("__repr__", [](const PyFrameResult& r) {
        std::size_t reported = 0;
        for (const TR& t : r.result.tracks) reported += t.reported;
        return "<mot3d.FrameResult frame=" + std::to_string(r.result.frame) + " tracks=" +
               std::to_string(r.result.tracks.size()) + " reported=" + std::to_string(reported) + ">";
      });

  py::class_<Tracker> tracker(m, "Tracker", R"doc(
Tracker(config=None, frame_rate=10.0)

The two-stage tracker of Dao & Fremont (2021), one per sequence. `config` is a
TrackerConfig (default: the kitti preset); it is validated (ValueError). A predict_dt of 0
(every preset's) means one frame period, 1 / frame_rate seconds, as `mot3d track
--frame-rate` resolves it.

    trk = mot3d.Tracker(mot3d.TrackerConfig.preset("kitti"))
    for f in frames:
        r = trk.step(f.boxes, f.scores, f.categories, f.frame, f.time)
        r.ids[r.reported], r.boxes[r.reported]
)doc");
  tracker
      .def(py::init([](const std::optional<TrackerConfig>& cfg, double frame_rate) {
             if (!(frame_rate > 0) || !std::isfinite(frame_rate))
               throw py::value_error("frame_rate must be a finite number of frames per second > 0");
             const TrackerConfig c = resolved_for_frame_rate(cfg ? *cfg : kitti_preset(), frame_rate);
             validate(c);
             return Tracker(c);
           }),
           py::arg("config") = py::none(), py::arg("frame_rate") = 10.0)
      .def("reset", &Tracker::reset, "Forget every track (new sequence); IDs start again at 1.")
      .def_property_readonly("config", [](const Tracker& t) { return TrackerConfig(t.config()); }, "A copy of the TrackerConfig in use.")
      .def("__len__", &Tracker::size, "Number of live tracks.");
  // Arguments are checked here, not by pybind11, so that errors name the expected shape;
  // the signature pybind11 would print (handles) says less than this one.
  py::options plain;
  plain.disable_function_signatures();
  tracker.def(
          "step",
          [](Tracker& self, py::handle boxes, py::handle scores, py::handle categories, std::int64_t frame,
             double time, py::handle ego_pose, py::handle image_boxes, py::handle velocities) {
            // Checked here as the readers check files: a frame outside the frame bound or a
            // time that is not finite would otherwise reach the tracker.
            if (frame < 0 || frame > io::limits::kMaxFrame)
              throw py::value_error("frame must be in [0, " + std::to_string(io::limits::kMaxFrame) + "], got " +
                                    std::to_string(frame));
            if (!std::isfinite(time)) throw py::value_error("time must be a finite number of seconds, got " + std::to_string(time));
            PyFrameResult out;
            out.detections = detections_from_arrays(boxes, scores, categories, image_boxes, velocities);
            const std::optional<EgoPose> pose = pose_arg(ego_pose);
            out.policy = self.config().output;
            {
              py::gil_scoped_release unlocked;
              out.result = self.step(frame, time, out.detections, pose);
            }
            return out;
          },
          py::arg("boxes"), py::arg("scores"), py::arg("categories"), py::arg("frame"), py::arg("time"),
          py::arg("ego_pose") = py::none(), py::arg("image_boxes") = py::none(), py::arg("velocities") = py::none(),
          R"doc(step(boxes, scores, categories, frame, time, ego_pose=None, image_boxes=None, velocities=None) -> FrameResult

Advances the tracker by one frame and returns a FrameResult.

boxes        (N, 7) [x, y, z, l, w, h, yaw]: ground frame (x, y on the ground, z up, z the
             box centre, yaw about +z from +x), metres and radians
scores       (N,) detector confidences
categories   (N,) class names ("Car", ...) or Category integers
frame        frame number (int); time: seconds, strictly increasing
ego_pose     None or [x, y, z, yaw] of the ego vehicle in the world (world <- ego);
             boxes are then in the ego frame, and so are the reported ones
image_boxes  None or (N, 4) [x1, y1, x2, y2] pixels, passed to the result files
velocities   None or (N, 2) ground velocities (m/s) from the detector

Raises ValueError for wrong shapes, dtypes, NaN or a time that does not increase,
TypeError for arguments that are not array-like.
)doc");
}

}  // namespace mot3d::python
