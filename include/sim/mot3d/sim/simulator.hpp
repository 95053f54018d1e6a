// One frame of a scenario: ego pose, objects in the sensor frame, LiDAR scan, labels
// (KITTI camera frame, with 2D boxes, truncation and occlusion levels) and detections.
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/sim/detector.hpp"
#include "mot3d/sim/raycast.hpp"
#include "mot3d/sim/scenario.hpp"

#include <cstdint>
#include <vector>

namespace mot3d::sim {

/// P2 = [f 0 cx 0; 0 f cy 0; 0 0 1 0], R_rect = I, Tr_velo_cam = the axis permutation of
/// mot3d::io::ground_to_camera (camera at the LiDAR origin).
io::KittiCalib make_calib(const CameraConfig& camera);

struct ObjectTruth {
  int actor = -1;      ///< index into Scenario::actors (= KITTI track id)
  Box3D box;           ///< sensor frame
  double speed = 0;    ///< m/s
  int returned = 0, first_hits = 0, potential_hits = 0;
  bool in_view = false;  ///< gets a label (and may be detected)
};

struct SimFrame {
  int frame = 0;
  double time = 0;        ///< seconds
  EgoPose ego;            ///< world <- sensor (z = LiDAR height)
  Scan scan;
  std::vector<ObjectTruth> objects;         ///< every actor present at this time
  std::vector<Box3D> statics;               ///< Scenario::statics in the sensor frame (same order)
  std::vector<io::KittiObject> labels;      ///< objects in view, camera frame
  std::vector<SimDetection> detections;     ///< sensor frame, with image boxes
};

/// KITTI occlusion level from the share of an object's rays that reach it:
/// >= 0.75: 0, >= 0.35: 1, any visible ray: 2, none: 3 ("unknown", ignored by the evaluator).
int occlusion_level(int first_hits, int potential_hits);

class Simulator {
 public:
  Simulator(Scenario scenario, std::uint64_t seed);
  const Scenario& scenario() const { return scenario_; }
  int num_frames() const { return scenario_.num_frames(); }
  /// Deterministic for (scenario, seed, frame); frames are independent of each other.
  SimFrame frame(int index, bool with_points = true) const;

 private:
  Scenario scenario_;
  std::uint64_t seed_;
  io::KittiCalib calib_;
};

}  // namespace mot3d::sim
