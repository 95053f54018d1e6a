// The 3D box written per tracklet (output.box): filter, detection, or the two blended by the
// tracklet's confidence, checked against values worked out by hand.
#include "mot3d/angles.hpp"
#include "mot3d/pipeline/track_sequence.hpp"

#include <gtest/gtest.h>

using namespace mot3d;

namespace {

TrackReport tracklet(double confidence) {
  TrackReport t;
  t.box = {10, 2, 0.8, 4, 2, 1.6, 0.1};
  t.confidence = confidence;
  return t;
}

TEST(WrittenBox, FilterDetectionAndBlend) {
  Detection det;
  det.box = {12, 0, 1.0, 5, 1.8, 1.4, 0.3};
  const TrackReport t = tracklet(0.75);
  EXPECT_EQ(pipeline::written_box(t, &det, ReportedBox::Filter).x, 10);
  EXPECT_EQ(pipeline::written_box(t, &det, ReportedBox::Detection).x, 12);
  // Coasting (no detection): the filter's box whatever the choice.
  EXPECT_EQ(pipeline::written_box(t, nullptr, ReportedBox::Detection).x, 10);
  EXPECT_EQ(pipeline::written_box(t, nullptr, ReportedBox::Blend).x, 10);
  // 0.75 filter + 0.25 detection.
  const Box3D b = pipeline::written_box(t, &det, ReportedBox::Blend);
  EXPECT_DOUBLE_EQ(b.x, 10.5);
  EXPECT_DOUBLE_EQ(b.y, 1.5);
  EXPECT_DOUBLE_EQ(b.z, 0.85);
  EXPECT_DOUBLE_EQ(b.l, 4.25);
  EXPECT_DOUBLE_EQ(b.w, 1.95);
  EXPECT_DOUBLE_EQ(b.h, 1.55);
  EXPECT_NEAR(b.yaw, 0.15, 1e-12);
}

// A detection heading reversed (yaw + pi) is the same box: the blend turns the filter's yaw
// towards the nearer of the two headings, across the +-pi seam too.
TEST(WrittenBox, BlendTakesTheDetectionHeadingModuloPi) {
  Detection det;
  det.box = tracklet(0).box;
  det.box.yaw = 0.3 + kPi - 2 * kPi;  // 0.3 reversed, wrapped into (-pi, pi]
  TrackReport t = tracklet(0.5);
  EXPECT_NEAR(pipeline::written_box(t, &det, ReportedBox::Blend).yaw, 0.2, 1e-12);
  t.box.yaw = kPi - 0.05;
  det.box.yaw = -kPi + 0.05;  // 0.1 rad further on, across the seam
  EXPECT_NEAR(wrap_angle(pipeline::written_box(t, &det, ReportedBox::Blend).yaw - kPi), 0.0, 1e-12);
  // Confidence outside [0, 1] is clamped: 1 is the filter's box.
  t.confidence = 3;
  EXPECT_DOUBLE_EQ(pipeline::written_box(t, &det, ReportedBox::Blend).yaw, t.box.yaw);
}

}  // namespace
