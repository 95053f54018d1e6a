// Builders for tiny hand-made KITTI sequences used by the evaluator tests.
#pragma once

#include "mot3d/eval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

namespace mot3d::test {

/// evaluate.py prints fractions with 4 decimals: ours agrees when within half a unit of the
/// last digit, or equal once rounded to 4 decimals.
inline void expect_fraction(const std::string& what, double mine, double ref) {
  const bool close = std::fabs(mine - ref) <= 0.00005 + 1e-12;
  const bool rounded = std::fabs(std::round(mine * 1e4) / 1e4 - ref) < 1e-9;
  EXPECT_TRUE(close || rounded) << what << ": ours " << mine << ", evaluate.py " << ref;
}

/// A KITTI object: box l x w x h (metres) with bottom centre (x, y, z), ry radians.
/// The image box is 100 px tall (above the 25 px minimum) unless changed.
inline io::KittiObject kobj(int frame, int id, const std::string& type, double x, double z,
                            std::optional<double> score = std::nullopt, double l = 4, double w = 2,
                            double h = 1.5, double ry = 0, double y = 1.5) {
  io::KittiObject o;
  o.frame = frame;
  o.track_id = id;
  o.type = type;
  o.image_box = {100, 100, 200, 200};
  o.box = {h, w, l, x, y, z, ry};
  o.score = score;
  return o;
}

inline eval::SequenceData make_sequence(const std::string& name, int num_frames) {
  eval::SequenceData s;
  s.name = name;
  s.first_frame = 0;
  s.last_frame = num_frames;  // the reference's N: frames 0..N
  s.results_source = name + ".txt";
  return s;
}

inline eval::EvalOptions options(Category c = Category::Car, double iou = 0.5) {
  eval::EvalOptions o;
  o.category = c;
  o.iou_threshold = iou;
  return o;
}

}  // namespace mot3d::test
