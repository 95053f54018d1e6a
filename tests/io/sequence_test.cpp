// The sequence model from the dataset layout, state exports, KITTI
// result files, clouds, calibration and poses.
#include "tiny_dataset.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/io/sequence.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

namespace fs = std::filesystem;

namespace mot3d::io {
namespace {

// A frame's cloud in the scene frame, as the renderer draws it.
pointcloud::PointCloud scene_cloud(const Sequence& seq, const SequenceFrame& f) {
  pointcloud::PointCloud c = pointcloud::read_point_cloud(seq.cloud_files.at(f.frame));
  pointcloud::transform(c, scene_from_sensor(seq, f));
  return c;
}

TEST(Sequence, FrameRangeSyntax) {
  std::optional<std::int64_t> a, b;
  parse_frame_range("3:7", a, b);
  EXPECT_EQ(*a, 3);
  EXPECT_EQ(*b, 7);
  parse_frame_range("5", a, b);
  EXPECT_EQ(*a, 5);
  EXPECT_EQ(*b, 5);
  parse_frame_range(":4", a, b);
  EXPECT_FALSE(a.has_value());
  EXPECT_EQ(*b, 4);
  parse_frame_range("2:", a, b);
  EXPECT_EQ(*a, 2);
  EXPECT_FALSE(b.has_value());
  EXPECT_THROW(parse_frame_range("a:b", a, b), std::invalid_argument);
  EXPECT_THROW(parse_frame_range("7:3", a, b), std::invalid_argument);
  EXPECT_THROW(parse_frame_range("", a, b), std::invalid_argument);
}

TEST(Sequence, StateExportDetectionsGroundTruthAndClouds) {
  const std::string d = test::write_tiny_dataset("seq_all");
  SequenceSources src;
  src.tracks = d + "/states";
  src.ground_truth = d + "/label_02";
  src.points = d + "/velodyne";
  src.calib = d + "/calib";
  const Sequence seq = open_sequence(src);
  EXPECT_EQ(seq.name, "0000");
  ASSERT_EQ(seq.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(seq.fps, 2.0) << "from the export's 0.5 s steps";
  const SequenceFrame& f1 = seq.frames[1];
  EXPECT_DOUBLE_EQ(f1.time, 0.5);
  ASSERT_EQ(f1.tracks.size(), 1u);
  EXPECT_TRUE(f1.tracks_have_confidence);
  EXPECT_DOUBLE_EQ(f1.tracks[0].confidence, 0.5);
  EXPECT_NEAR(f1.tracks[0].predicted_cov_xy(0, 1), 0.1, 1e-12);
  ASSERT_EQ(f1.detections.size(), 1u) << "the export's detections when none are given";
  ASSERT_EQ(f1.ground_truth.size(), 1u) << "DontCare is skipped";
  // Camera (x 0, y 1.65 bottom, z 11) -> ground (11, 0, 1.65 lower, centre lifted by h/2).
  EXPECT_NEAR(f1.ground_truth[0].box.x, 11.0, 1e-12);
  EXPECT_NEAR(f1.ground_truth[0].box.z, -1.65 + 0.75, 1e-12);
  ASSERT_EQ(seq.cloud_files.size(), 3u);
  const auto cloud = std::make_shared<pointcloud::PointCloud>(scene_cloud(seq, f1));
  ASSERT_TRUE(cloud);
  ASSERT_EQ(cloud->size(), 51u);
  EXPECT_NEAR(cloud->x[50], 11.0 - 0.27, 1e-5);  // velodyne (11, 0, -0.8) through the calibration
  EXPECT_NEAR(cloud->y[50], 0.0, 1e-5);
  EXPECT_NEAR(cloud->z[50], -0.8 - 0.08, 1e-5);
  fs::remove_all(d);
}

TEST(Sequence, DetectionFoldersPerClassAreMerged) {
  const std::string d = test::write_tiny_dataset("seq_dets");
  SequenceSources src;
  src.detections = d + "/detection";
  const Sequence seq = open_sequence(src);
  ASSERT_EQ(seq.frames.size(), 3u);
  EXPECT_EQ(seq.frames[0].detections.size(), 1u);
  EXPECT_EQ(seq.frames[1].detections.size(), 2u) << "car + pedestrian";
  EXPECT_FALSE(seq.has_tracks);
  EXPECT_FALSE(seq.frames[0].sequence_has_tracks);
  EXPECT_DOUBLE_EQ(seq.frames[2].time, 0.2) << "no timestamps: frame / 10 Hz";
  fs::remove_all(d);
}

TEST(Sequence, KittiResultsHaveNoConfidenceOrCovariance) {
  const std::string d = test::write_tiny_dataset("seq_res");
  std::ofstream(d + "/res.txt") << "0 7 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 10 0 0.8\n"
                                   "2 7 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 12 0 0.7\n";
  SequenceSources src;
  src.tracks = d + "/res.txt";
  const Sequence seq = open_sequence(src);
  ASSERT_EQ(seq.frames.size(), 3u) << "frame 1 exists, empty";
  EXPECT_TRUE(seq.frames[1].tracks.empty());
  EXPECT_FALSE(seq.frames[1].tracks_have_confidence) << "the same flags on empty frames";
  ASSERT_EQ(seq.frames[2].tracks.size(), 1u);
  EXPECT_FALSE(seq.frames[2].tracks_have_prediction);
  EXPECT_EQ(seq.frames[2].tracks[0].id, 7);
  EXPECT_NEAR(seq.frames[2].tracks[0].box.x, 12.0, 1e-12);
  fs::remove_all(d);
}

TEST(Sequence, PosesMoveEverythingIntoTheWorld) {
  const std::string d = test::write_tiny_dataset("seq_poses");
  SequenceSources src;
  src.ground_truth = d + "/label_02/0000.txt";
  src.poses = d + "/poses";
  src.points = d + "/velodyne/0000";
  const Sequence seq = open_sequence(src);
  ASSERT_EQ(seq.frames.size(), 3u);
  // The car is 10 + f m ahead of an ego that has moved f m: world x = 10 + 2f.
  EXPECT_NEAR(seq.frames[2].ground_truth[0].box.x, 14.0, 1e-12);
  EXPECT_DOUBLE_EQ(seq.frames[2].ego.x, 2.0);
  EXPECT_DOUBLE_EQ(seq.fps, 10.0);
  const auto cloud = std::make_shared<pointcloud::PointCloud>(scene_cloud(seq, seq.frames[2]));
  EXPECT_NEAR(cloud->x[50], 12.0 + 2.0, 1e-5) << "no calib: velodyne axes as the ground frame, then the pose";
  fs::remove_all(d);
}

TEST(Sequence, RangeKeepsEarlierFramesForTrails) {
  const std::string d = test::write_tiny_dataset("seq_range");
  SequenceSources src;
  src.ground_truth = d + "/label_02";
  src.first_frame = 1;
  src.last_frame = 1;
  const Sequence seq = open_sequence(src);
  EXPECT_EQ(seq.frames.size(), 2u);
  EXPECT_EQ(seq.begin, 1u);
  src.first_frame = 9;
  src.last_frame = 12;
  EXPECT_THROW(open_sequence(src), std::runtime_error);
  fs::remove_all(d);
}

TEST(Sequence, ErrorsNameThePath) {
  const std::string d = test::write_tiny_dataset("seq_err");
  SequenceSources missing;
  missing.tracks = d + "/nope";
  try {
    open_sequence(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(d + "/nope"), std::string::npos) << e.what();
  }
  std::ofstream(d + "/label_02/0000.txt", std::ios::app) << "3 1 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 nan 0\n";
  SequenceSources bad;
  bad.ground_truth = d + "/label_02";
  try {
    open_sequence(bad);
    FAIL();
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.line(), 7u) << e.what();
  }
  EXPECT_THROW(open_sequence(SequenceSources{}), std::runtime_error) << "nothing to render";
  SequenceSources wrong_seq;
  wrong_seq.ground_truth = d + "/label_02";
  wrong_seq.sequence = "0042";
  EXPECT_THROW(open_sequence(wrong_seq), std::runtime_error);
  fs::remove_all(d);
}

}  // namespace
}  // namespace mot3d::io
