#include "mot3d/io/kitti.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/text_format.hpp"
#include "text_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace mot3d::io {

using detail::to_double_in;
using detail::to_int_in;
namespace lim = limits;

Box3D camera_to_ground(const CameraBox& c) {
  Box3D g;
  g.x = c.z;
  g.y = -c.x;
  g.z = -c.y + 0.5 * c.h;  // bottom face centre -> geometric centre
  g.l = c.l;
  g.w = c.w;
  g.h = c.h;
  g.yaw = wrap_angle(-c.ry - 0.5 * kPi);
  return g;
}

CameraBox ground_to_camera(const Box3D& g) {
  CameraBox c;
  c.x = -g.y;
  c.y = -(g.z - 0.5 * g.h);
  c.z = g.x;
  c.l = g.l;
  c.w = g.w;
  c.h = g.h;
  c.ry = wrap_angle(-g.yaw - 0.5 * kPi);
  return c;
}

namespace {

// Fields h w l x y z ry at f[first..first+6]. DontCare lines (`placeholder`) carry the
// devkit's -1000 sizes and positions: only finiteness and magnitude are checked there.
CameraBox parse_camera_box(const std::vector<std::string_view>& f, std::size_t first, const std::string& path,
                           std::size_t ln, bool placeholder) {
  const double smin = placeholder ? -lim::kMaxSensorCoordinate_m : -lim::kMaxBoxSize_m;
  const double smax = placeholder ? lim::kMaxSensorCoordinate_m : lim::kMaxBoxSize_m;
  const double p = lim::kMaxSensorCoordinate_m;
  CameraBox c;
  c.h = to_double_in(f[first + 0], path, ln, "h", smin, smax);
  c.w = to_double_in(f[first + 1], path, ln, "w", smin, smax);
  c.l = to_double_in(f[first + 2], path, ln, "l", smin, smax);
  c.x = to_double_in(f[first + 3], path, ln, "x", -p, p);
  c.y = to_double_in(f[first + 4], path, ln, "y", -p, p);
  c.z = to_double_in(f[first + 5], path, ln, "z", -p, p);
  c.ry = to_double_in(f[first + 6], path, ln, "rotation_y", -lim::kMaxAngle_rad, lim::kMaxAngle_rad);
  if (!placeholder && (c.h < 0 || c.w < 0 || c.l < 0))
    throw ParseError(path, ln, "negative box size (h w l must be >= 0)");
  return c;
}

Box2D parse_image_box(const std::vector<std::string_view>& f, std::size_t first, const std::string& path,
                      std::size_t ln) {
  const double m = lim::kMaxPixel;
  return {to_double_in(f[first], path, ln, "x1", -m, m), to_double_in(f[first + 1], path, ln, "y1", -m, m),
          to_double_in(f[first + 2], path, ln, "x2", -m, m), to_double_in(f[first + 3], path, ln, "y2", -m, m)};
}

}  // namespace

std::vector<KittiObject> parse_kitti_tracking(const std::string& text, const std::string& name) {
  std::vector<KittiObject> out;
  int last_frame = -1;
  detail::for_each_line(text, [&](std::size_t ln, std::string_view line) {
    const auto f = detail::split_fields(line, ' ');
    if (f.size() != 17 && f.size() != 18)
      throw ParseError(name, ln, "expected 17 or 18 fields, got " + std::to_string(f.size()));
    KittiObject o;
    o.frame = detail::to_frame(f[0], name, ln);
    o.track_id = static_cast<int>(to_int_in(f[1], name, ln, "track_id", -lim::kMaxTrackId, lim::kMaxTrackId));
    o.type = std::string(f[2]);
    o.truncated = to_double_in(f[3], name, ln, "truncated", -1, 1e3);
    o.occluded = static_cast<int>(to_double_in(f[4], name, ln, "occluded", -1, 1e3));
    o.alpha = to_double_in(f[5], name, ln, "alpha", -lim::kMaxAngle_rad, lim::kMaxAngle_rad);
    o.image_box = parse_image_box(f, 6, name, ln);
    // DontCare lines carry the -1000 placeholder sizes of the KITTI devkit.
    o.box = parse_camera_box(f, 10, name, ln, o.type == "DontCare");
    if (f.size() == 18) o.score = to_double_in(f[17], name, ln, "score", -lim::kMaxScore, lim::kMaxScore);
    if (o.frame < last_frame)
      throw ParseError(name, ln, "frames not sorted: frame " + std::to_string(o.frame) +
                                     " after frame " + std::to_string(last_frame));
    last_frame = o.frame;
    out.push_back(std::move(o));
  });
  return out;
}

std::vector<KittiObject> read_kitti_tracking(const std::string& path) {
  return parse_kitti_tracking(detail::read_text_file(path), path);
}

std::string format_kitti_object(const KittiObject& o) {
  std::string s = format_text("%d %d %s %g %d %.6f %.4f %.4f %.4f %.4f %.6f %.6f %.6f %.6f %.6f %.6f %.6f",
                              o.frame, o.track_id, o.type.c_str(), o.truncated, o.occluded, o.alpha,
                              o.image_box.x1, o.image_box.y1, o.image_box.x2, o.image_box.y2, o.box.h,
                              o.box.w, o.box.l, o.box.x, o.box.y, o.box.z, o.box.ry);
  if (o.score) append_format(s, " %.6f", *o.score);
  return s;
}

void write_kitti_tracking(const std::string& path, const std::vector<KittiObject>& objects) {
  AtomicFile f(path);
  for (const auto& o : objects) f.stream() << format_kitti_object(o) << '\n';
  f.commit();
}

int kitti_type_id(Category c) {
  switch (c) {
    case Category::Pedestrian: return 1;
    case Category::Car: return 2;
    case Category::Cyclist: return 3;
    default: return 0;
  }
}

Category category_from_kitti_type_id(int id) {
  switch (id) {
    case 1: return Category::Pedestrian;
    case 2: return Category::Car;
    case 3: return Category::Cyclist;
    default: return Category::Unknown;
  }
}

std::vector<KittiDetection> parse_kitti_detections(const std::string& text, const std::string& name) {
  std::vector<KittiDetection> out;
  int last_frame = -1;
  detail::for_each_line(text, [&](std::size_t ln, std::string_view line) {
    const auto f = detail::split_fields(line, ',');
    if (f.size() != 15)
      throw ParseError(name, ln, "expected 15 comma-separated fields, got " + std::to_string(f.size()));
    KittiDetection d;
    d.frame = detail::to_frame(f[0], name, ln);
    const auto type_id = to_int_in(f[1], name, ln, "type_id", -1000, 1000);
    d.detection.category = category_from_kitti_type_id(static_cast<int>(type_id));
    if (d.detection.category == Category::Unknown)
      throw ParseError(name, ln, "unknown type_id " + std::to_string(type_id) + " (1 Pedestrian, 2 Car, 3 Cyclist)");
    d.detection.image_box = parse_image_box(f, 2, name, ln);
    d.detection.score = to_double_in(f[6], name, ln, "score", -lim::kMaxScore, lim::kMaxScore);
    // Fields 7..13 are h w l x y z ry, the order of the label files.
    const CameraBox c = parse_camera_box(f, 7, name, ln, false);
    d.alpha = to_double_in(f[14], name, ln, "alpha", -lim::kMaxAngle_rad, lim::kMaxAngle_rad);
    if (d.frame < last_frame)
      throw ParseError(name, ln, "frames not sorted: frame " + std::to_string(d.frame) +
                                     " after frame " + std::to_string(last_frame));
    last_frame = d.frame;
    d.detection.box = camera_to_ground(c);
    out.push_back(std::move(d));
  });
  return out;
}

std::vector<KittiDetection> read_kitti_detections(const std::string& path) {
  return parse_kitti_detections(detail::read_text_file(path), path);
}

KittiCalib read_kitti_calib(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  KittiCalib c;
  bool have_p2 = false;
  detail::for_each_line(text, [&](std::size_t ln, std::string_view line) {
    const auto f = detail::split_fields(line, ' ');
    if (f.empty()) return;
    std::string key(f[0]);
    if (!key.empty() && key.back() == ':') key.pop_back();
    auto values = [&](std::size_t n) {
      if (f.size() != n + 1)
        throw ParseError(path, ln, key + ": expected " + std::to_string(n) + " values, got " +
                                       std::to_string(f.size() - 1));
      std::vector<double> v;
      for (std::size_t i = 1; i <= n; ++i) v.push_back(to_double_in(f[i], path, ln, key.c_str(), -1e7, 1e7));
      return v;
    };
    if (key == "P2") {
      auto v = values(12);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k) c.P2(r, k) = v[static_cast<std::size_t>(r * 4 + k)];
      have_p2 = true;
    } else if (key == "R_rect" || key == "R0_rect") {
      auto v = values(9);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) c.R_rect(r, k) = v[static_cast<std::size_t>(r * 3 + k)];
    } else if (key == "Tr_velo_cam" || key == "Tr_velo_to_cam") {
      auto v = values(12);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k) c.Tr_velo_cam(r, k) = v[static_cast<std::size_t>(r * 4 + k)];
    }
  });
  if (!have_p2) throw ParseError(path, 0, "no P2 line");
  return c;
}

namespace {
// Corner i of a camera box (bit 0: +-l/2 along the heading, bit 1: +-w/2, bit 2: top).
Eigen::Vector4d box_corner(const CameraBox& b, int i) {
  const double c = std::cos(b.ry), s = std::sin(b.ry);
  const double u = ((i & 1) ? 0.5 : -0.5) * b.l;
  const double v = ((i & 2) ? 0.5 : -0.5) * b.w;
  const double yy = (i & 4) ? -b.h : 0.0;
  return {b.x + c * u + s * v, b.y + yy, b.z - s * u + c * v, 1.0};
}
}  // namespace

std::optional<Box2D> seed_code_image_box(const CameraBox& b, const KittiCalib& calib) {
  Eigen::Matrix4d R0 = Eigen::Matrix4d::Identity();
  R0.topLeftCorner<3, 3>() = calib.R_rect;
  const Eigen::Matrix<double, 3, 4> P = calib.P2 * R0;
  Box2D r{1e18, 1e18, -1e18, -1e18};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q = P * box_corner(b, i);
    if (q.z() == 0.0) return std::nullopt;
    r.x1 = std::min(r.x1, q.x() / q.z());
    r.x2 = std::max(r.x2, q.x() / q.z());
    r.y1 = std::min(r.y1, q.y() / q.z());
    r.y2 = std::max(r.y2, q.y() / q.z());
  }
  // A corner close to the camera plane projects arbitrarily far; the format (and its reader)
  // bound pixels to +-kMaxPixel, beyond which the evaluator's height and overlap rules cannot tell.
  const auto bound = [](double v) { return std::clamp(v, -lim::kMaxPixel, lim::kMaxPixel); };
  return Box2D{bound(r.x1), bound(r.y1), bound(r.x2), bound(r.y2)};
}

std::optional<Box2D> project_to_image(const CameraBox& b, const KittiCalib& calib, double width,
                                      double height) {
  double x1 = 1e18, y1 = 1e18, x2 = -1e18, y2 = -1e18;
  int in_front = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q = calib.P2 * box_corner(b, i);
    if (q.z() <= 0.1) continue;
    ++in_front;
    x1 = std::min(x1, q.x() / q.z());
    x2 = std::max(x2, q.x() / q.z());
    y1 = std::min(y1, q.y() / q.z());
    y2 = std::max(y2, q.y() / q.z());
  }
  if (in_front == 0) return std::nullopt;
  Box2D r{std::clamp(x1, 0.0, width - 1), std::clamp(y1, 0.0, height - 1),
          std::clamp(x2, 0.0, width - 1), std::clamp(y2, 0.0, height - 1)};
  return r;
}

std::string format_kitti_detection(const KittiDetection& d) {
  const CameraBox c = ground_to_camera(d.detection.box);
  const Box2D ib = d.detection.image_box.value_or(Box2D{});
  // A rotation within half the last digit of -pi prints as +pi: "-3.1416" reads back as a
  // heading just beyond -pi, which wraps and prints "3.1416", so a file written from what was
  // read would differ from the one read (`mot3d run` against its stages rerun one by one).
  const double ry = c.ry < -3.14155 ? c.ry + 2 * kPi : c.ry;
  return format_text("%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", d.frame,
                     kitti_type_id(d.detection.category), ib.x1, ib.y1, ib.x2, ib.y2, d.detection.score, c.h, c.w,
                     c.l, c.x, c.y, c.z, ry, observation_angle(c));
}

KittiDetection as_written(const KittiDetection& d) {
  const auto back = parse_kitti_detections(format_kitti_detection(d), "as_written");
  if (back.size() != 1) throw std::logic_error("as_written: detection not formatted as one line");
  return back.front();
}

void write_kitti_detections(const std::string& path, const std::vector<KittiDetection>& detections) {
  AtomicFile f(path);
  for (const auto& d : detections) f.stream() << format_kitti_detection(d) << '\n';
  f.commit();
}

namespace {

template <int R, int C>
std::string calib_row(const char* key, const Eigen::Matrix<double, R, C>& m) {
  std::string s = key;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) append_format(s, " %.12e", m(r, c));
  return s + "\n";
}

}  // namespace

std::string format_kitti_calib(const KittiCalib& k) {
  Eigen::Matrix<double, 3, 4> imu = Eigen::Matrix<double, 3, 4>::Zero();
  imu.leftCols<3>().setIdentity();
  return calib_row("P0:", k.P2) + calib_row("P1:", k.P2) + calib_row("P2:", k.P2) + calib_row("P3:", k.P2) +
         calib_row("R_rect", k.R_rect) + calib_row("Tr_velo_cam", k.Tr_velo_cam) + calib_row("Tr_imu_velo", imu);
}

void write_kitti_calib(const std::string& path, const KittiCalib& calib) {
  write_file_atomic(path, format_kitti_calib(calib));
}

double observation_angle(const CameraBox& b) { return wrap_angle(b.ry - std::atan2(b.x, b.z)); }

Eigen::Vector3d velo_to_camera(const Eigen::Vector3d& p, const KittiCalib& calib) {
  return calib.R_rect * (calib.Tr_velo_cam.leftCols<3>() * p + calib.Tr_velo_cam.col(3));
}

std::vector<std::string> list_sequences(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    const auto p = e.path();
    if (p.extension() == ".txt") out.push_back(p.stem().string());
  }
  if (ec) throw ParseError(dir, 0, "cannot list directory: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace mot3d::io
