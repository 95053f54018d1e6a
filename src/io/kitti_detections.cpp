#include "mot3d/io/kitti_detections.hpp"

#include "mot3d/io/atomic_file.hpp"

#include <cstdio>

namespace mot3d::io {

int kitti_type_id(Category c) {
  switch (c) {
    case Category::Pedestrian: return 1;
    case Category::Car: return 2;
    case Category::Cyclist: return 3;
    default: return 0;
  }
}

std::string format_kitti_detection(int frame, const Detection& d) {
  const CameraBox c = ground_to_camera(d.box);
  const Box2D ib = d.image_box.value_or(Box2D{});
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, "%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f",
                              frame, kitti_type_id(d.category), ib.x1, ib.y1, ib.x2, ib.y2, d.score, c.h, c.w, c.l, c.x,
                              c.y, c.z, c.ry, observation_angle(c));
  return std::string(buf, static_cast<std::size_t>(n > 0 ? n : 0));
}

void write_kitti_detections(const std::string& path, const std::vector<KittiDetection>& detections) {
  std::string text;
  for (const auto& d : detections) text += format_kitti_detection(d.frame, d.detection) + "\n";
  write_file_atomic(path, text);
}

}  // namespace mot3d::io
