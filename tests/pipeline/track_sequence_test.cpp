// Tracking one KITTI sequence (pipeline::track_sequence): work follows the frames that
// hold data, and pose gaps are found before any frame is stepped.
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/pipeline/track_sequence.hpp"
#include "mot3d/trace.hpp"
#include "mot3d/tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace mot3d;

namespace {

const std::string kData = std::string(MOT3D_SOURCE_DIR) + "/tests/data/robustness/";

void expect_error(const std::function<void()>& fn, const std::string& prefix, const std::string& part) {
  std::string e;
  try {
    fn();
  } catch (const std::exception& x) {
    e = x.what();
  }
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << "message: '" << e << "', expected to start with '" << prefix << "'";
  EXPECT_NE(e.find(part), std::string::npos) << "message: '" << e << "', expected to contain '" << part << "'";
}

}  // namespace

TEST(TrackSequence, AFarFrameCostsNothingAndPoseGapsAreFoundBeforeTracking) {
  pipeline::SequenceInput in;
  in.name = "0000";
  in.detections = io::read_kitti_detections(kData + "frame_far/det/0000.txt");
  in.num_frames = in.detections.back().frame + 1;
  Tracker tracker;
  int traced = 0;  // frames stepped
  const auto out = pipeline::track_sequence(tracker, in, [&](const FrameResult&, const std::vector<Detection>&) { ++traced; });
  EXPECT_EQ(out.frames, 1000000);
  // Only frames with detections or live tracks are stepped (the track of frames 0-1
  // coasts a few seconds, then nothing happens until frame 999999).
  EXPECT_LT(traced, 200);
  EXPECT_GT(traced, 2);

  pipeline::SequenceInput gap;
  gap.name = "0001";
  gap.detections = io::read_kitti_detections(kData + "pose_gap/det/0001.txt");
  gap.poses_source = kData + "pose_gap/poses/0001.txt";
  gap.poses = io::read_poses(gap.poses_source);
  gap.num_frames = 5;
  expect_error([&] { pipeline::validate_sequence_input(gap); }, gap.poses_source + ":0: ", "no ego pose for frame 2");
}


// output.box: a car whose detections jitter sideways. With `detection` every written box is
// the associated detection's (in the camera frame); with `filter` (every preset) it is the
// smoothed estimate, which differs from the detections.
TEST(TrackSequence, OutputBoxIsTheFiltersOrTheAssociatedDetections) {
  pipeline::SequenceInput in;
  in.name = "0000";
  in.num_frames = 12;
  for (int f = 0; f < in.num_frames; ++f) {
    io::KittiDetection d;
    d.frame = f;
    d.detection.category = Category::Car;
    d.detection.score = 0.9;
    d.detection.box = {/*x*/ 10.0 + 1.0 * f, /*y*/ (f % 2 ? 0.3 : -0.3), /*z*/ 0, /*l*/ 4.2, /*w*/ 1.8, /*h*/ 1.5, /*yaw*/ 0};
    in.detections.push_back(d);
  }
  auto run = [&](ReportedBox box) {
    TrackerConfig cfg = kitti_preset();
    cfg.output.box = box;
    Tracker tracker(cfg);
    return pipeline::track_sequence(tracker, in).results;
  };
  const auto det = run(ReportedBox::Detection), filt = run(ReportedBox::Filter);
  ASSERT_GE(det.size(), 8u);
  ASSERT_EQ(det.size(), filt.size());
  double largest_filter_gap_m = 0;
  for (std::size_t i = 0; i < det.size(); ++i) {
    const io::CameraBox want = io::ground_to_camera(in.detections[static_cast<std::size_t>(det[i].frame)].detection.box);
    EXPECT_NEAR(det[i].box.x, want.x, 1e-9) << "frame " << det[i].frame;
    EXPECT_NEAR(det[i].box.z, want.z, 1e-9) << "frame " << det[i].frame;
    EXPECT_NEAR(det[i].box.l, want.l, 1e-9);
    largest_filter_gap_m = std::max(largest_filter_gap_m, std::abs(filt[i].box.x - want.x));
  }
  EXPECT_GT(largest_filter_gap_m, 0.05) << "the filter should smooth the 0.6 m side-to-side jitter";
}
