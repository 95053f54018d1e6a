// A crowded frame for the label layout: `n` tracks at random places around the ego (fixed
// seed), of every class, mixed confidence and sizes, every one labelled.
#pragma once

#include "mot3d/scene/scene.hpp"
#include "mot3d/scene/style.hpp"

#include <random>

namespace mot3d::test {

inline viewer::FrameInput dense_frame(int n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-45, 45), yaw(-3.1, 3.1), conf(0, 1);
  viewer::FrameInput in;
  in.frame = 12;
  in.time = 1.2;
  for (int i = 0; i < n; ++i) {
    TrackReport t;
    t.id = 1 + i;
    t.category = static_cast<Category>(i % 3);
    const bool car = t.category == Category::Car;
    t.box = {pos(rng), pos(rng), car ? -0.9 : -0.8, car ? 4.3 : 0.8, car ? 1.8 : 0.7, car ? 1.5 : 1.7, yaw(rng)};
    t.confidence = conf(rng);
    t.high_confidence = t.confidence > 0.4;
    t.reported = true;
    t.predicted_xy = {t.box.x, t.box.y};
    t.predicted_cov_xy = Eigen::Matrix2d::Identity() * 0.2;
    in.tracks.push_back(t);
  }
  in.sequence_has_detections = in.sequence_has_ground_truth = false;
  return in;
}

inline viewer::Style dense_style() {
  viewer::Style s;
  s.tracks.labels = viewer::LabelSelection::All;
  s.ground_z_m = -1.65;
  s.points.show = false;
  return s;
}

}  // namespace mot3d::test
