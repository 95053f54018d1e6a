// `mot3d simulate` (its point clouds) -> `mot3d run` -> `mot3d eval` against the labels,
// and `mot3d detect` on bad input. Uses the built binary.
#include "mot3d/io/kitti.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/io/poses.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace mot3d::pipeline {
namespace {

namespace fs = std::filesystem;
using test::run_mot3d;
using test::slurp;

double metric(const std::string& dir, const std::string& cls, const char* name) {
  const std::string json = dir + "/metrics_" + cls + ".json";
  EXPECT_EQ(run_mot3d("eval --format kitti --gt '" + dir + "/data/label_02' --results '" + dir +
                          "/out/tracks' --category " + cls + " --iou 0.25 --quiet --json '" + json + "'",
                      dir + "/eval.log"),
            0)
      << slurp(dir + "/eval.log");
  const auto j = nlohmann::json::parse(slurp(json))["classes"][0];
  std::cout << "[ mot3d run on the intersection ] " << cls << " MOTA " << j["MOTA"] << " sAMOTA " << j["sAMOTA"]
            << " HOTA " << j["HOTA"] << "\n";
  return j[name].get<double>();
}

TEST(RunCli, SimulatedSceneTrackedFromItsPointCloudsOnly) {
  const std::string dir = test::temp_dir("run_sim");
  ASSERT_EQ(run_mot3d("simulate --output '" + dir + "/data' --quiet", dir + "/sim.log"), 0) << slurp(dir + "/sim.log");
  // Only the clouds and the calibration go in: not the simulator's detections, not its poses.
  ASSERT_EQ(run_mot3d("run --points '" + dir + "/data/velodyne/0000' --calib '" + dir + "/data/calib' --output '" + dir +
                          "/out' --no-render",
                      dir + "/run.log"),
            0)
      << slurp(dir + "/run.log");
  const std::string log = slurp(dir + "/run.log");
  std::cout << log;
  for (const char* f : {"detection/det_Car/0000.txt", "detection/det_Pedestrian/0000.txt",
                        "detection/det_Cyclist/0000.txt", "poses/0000.txt", "tracks/0000.txt", "states/0000.jsonl"})
    EXPECT_TRUE(fs::exists(dir + "/out/" + f)) << f;
  EXPECT_NE(log.find("whole run"), std::string::npos);

  // One estimated pose per frame (its accuracy: the braking-ego test below).
  const auto truth = io::read_poses(dir + "/data/poses/0000.txt"), est = io::read_poses(dir + "/out/poses/0000.txt");
  ASSERT_EQ(truth.size(), est.size());

  // Measured: Car MOTA 0.23 (docs/detect.md; recall-limited: the labels reach 80 m, the
  // detector 50 m). 0.15 fails when the boxes, their frame or the poses go wrong (each of
  // these drops MOTA to 0 or below).
  EXPECT_GT(metric(dir, "Car", "MOTA"), 0.15);
  fs::remove_all(dir);
}

// On the intersection the ego brakes from 4 m/s to a stop among moving cars. Measured end
// error: GICP with keyframes (the default) 0.7 cm, NDT with keyframes 3.6 cm; scan to scan
// NDT 2.1 m, GICP 0.57 m.
TEST(RunCli, OdometryFollowsABrakingEgoWithin30cm) {
  const std::string dir = test::temp_dir("run_sim_poses");
  ASSERT_EQ(run_mot3d("simulate --output '" + dir + "/data' --quiet", dir + "/sim.log"), 0) << slurp(dir + "/sim.log");
  ASSERT_EQ(run_mot3d("run --points '" + dir + "/data/velodyne/0000' --calib '" + dir + "/data/calib' --output '" + dir +
                          "/out' --no-render",
                      dir + "/run.log"),
            0)
      << slurp(dir + "/run.log");
  const auto truth = io::read_poses(dir + "/data/poses/0000.txt"), est = io::read_poses(dir + "/out/poses/0000.txt");
  ASSERT_EQ(truth.size(), est.size());
  const auto& t0 = truth.begin()->second.pose;
  const auto& tn = truth.rbegin()->second.pose;
  const auto& en = est.rbegin()->second.pose;
  EXPECT_NEAR(en.x, tn.x - t0.x, 0.3);  // the ego starts heading +x
  EXPECT_NEAR(en.y, tn.y - t0.y, 0.3);
  fs::remove_all(dir);
}

// `mot3d run` keeps its data in memory (each cloud read once, by the detector) and writes
// the files on the side: they, and the rendered frames, must be what the separate commands
// make from them. 25 frames: more than the 20 the renderer holds back for the ground height.
TEST(RunCli, SameFilesAsDetectThenTrackThenRender) {
  const std::string dir = test::temp_dir("run_same");
  ASSERT_EQ(run_mot3d("simulate --output '" + dir + "/data' --quiet", dir + "/sim.log"), 0) << slurp(dir + "/sim.log");
  const std::string clouds = dir + "/clouds/0000", calib = dir + "/data/calib";
  fs::create_directories(clouds);
  for (int f = 0; f < 25; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.bin", f);
    fs::copy_file(dir + "/data/velodyne/0000/" + name, clouds + "/" + name);
  }
  const std::string run = dir + "/run", sep = dir + "/sep";
  ASSERT_EQ(run_mot3d("run --points '" + clouds + "' --calib '" + calib + "' --output '" + run + "' --quiet", dir + "/run.log"), 0)
      << slurp(dir + "/run.log");
  ASSERT_EQ(run_mot3d("detect --points '" + clouds + "' --calib '" + calib + "' --output '" + sep + "/detection' --quiet",
                      dir + "/detect.log"),
            0)
      << slurp(dir + "/detect.log");
  ASSERT_EQ(run_mot3d("track --detections '" + sep + "/detection' --calib '" + calib + "' --poses '" + run +
                          "/poses' --preset lidar --output '" + sep + "/tracks' --export-states '" + sep + "/states' --quiet",
                      dir + "/track.log"),
            0)
      << slurp(dir + "/track.log");
  ASSERT_EQ(run_mot3d("render --points '" + clouds + "' --tracks '" + sep + "/states' --detections '" + sep +
                          "/detection' --calib '" + calib + "' --poses '" + run + "/poses' --output '" + sep +
                          "/render' --quiet",
                      dir + "/render.log"),
            0)
      << slurp(dir + "/render.log");
  for (const char* f : {"detection/det_Car/0000.txt", "detection/det_Pedestrian/0000.txt", "detection/det_Cyclist/0000.txt",
                        "tracks/0000.txt", "states/0000.jsonl"}) {
    ASSERT_TRUE(fs::exists(run + "/" + f)) << f;
    EXPECT_EQ(slurp(run + "/" + f), slurp(sep + "/" + f)) << f;
  }
  EXPECT_FALSE(slurp(run + "/tracks/0000.txt").empty()) << "something was tracked";
  EXPECT_TRUE(fs::exists(run + "/video.mp4"));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(sep + "/render/frames")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(slurp(run + "/render/frames/" + name), slurp(e.path().string())) << name;
    ++frames;
  }
  EXPECT_EQ(frames, 25);
  fs::remove_all(dir);
}

TEST(RunCli, BadCloudMidRunLeavesNothingUnderAFinalName) {
  const std::string dir = test::temp_dir("run_bad");
  fs::create_directories(dir + "/clouds");
  pointcloud::PointCloud c;
  for (int i = 0; i < 1000; ++i) c.push_back(5.0f + 0.01f * i, 1, -1, 0);
  for (int f = 0; f < 3; ++f)
    pointcloud::write_pcd(dir + "/clouds/00000" + std::to_string(f) + ".pcd", c, pointcloud::PcdEncoding::Binary);
  const std::string bytes = slurp(dir + "/clouds/000002.pcd");
  std::ofstream(dir + "/clouds/000002.pcd", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 100);
  EXPECT_EQ(run_mot3d("run --points '" + dir + "/clouds' --output '" + dir + "/out'", dir + "/log"), 1);
  const std::string log = slurp(dir + "/log");
  EXPECT_NE(log.find(dir + "/clouds/000002.pcd:"), std::string::npos) << log;
  int left = 0;
  if (fs::exists(dir + "/out"))
    for (const auto& e : fs::recursive_directory_iterator(dir + "/out")) left += e.is_regular_file();
  EXPECT_EQ(left, 0) << "frames 0-1 were tracked and drawn, but nothing may be left";
  fs::remove_all(dir);
}

TEST(RunCli, TruncatedCloudStopsWithItsNameAndWritesNothing) {
  const std::string dir = test::temp_dir("detect_bad");
  fs::create_directories(dir + "/clouds");
  pointcloud::PointCloud c;
  for (int i = 0; i < 1000; ++i) c.push_back(5.0f + 0.01f * i, 1, -1, 0);
  pointcloud::write_pcd(dir + "/clouds/000000.pcd", c, pointcloud::PcdEncoding::Binary);
  pointcloud::write_pcd(dir + "/clouds/000001.pcd", c, pointcloud::PcdEncoding::Binary);
  const std::string bytes = slurp(dir + "/clouds/000001.pcd");
  std::ofstream(dir + "/clouds/000001.pcd", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 100);
  EXPECT_EQ(run_mot3d("detect --points '" + dir + "/clouds' --output '" + dir + "/det'", dir + "/log"), 1);
  const std::string log = slurp(dir + "/log");
  EXPECT_NE(log.find(dir + "/clouds/000001.pcd:"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir + "/det/det_Car/0000.txt")) << "partial output";
  fs::remove_all(dir);
}

TEST(RunCli, EmptyAndAllGroundCloudsGiveEmptyFramesAndGoOn) {
  const std::string dir = test::temp_dir("detect_empty");
  fs::create_directories(dir + "/0007");
  pointcloud::PointCloud ground, car;
  for (float x = -30; x <= 30; x += 0.25f)
    for (float y = -30; y <= 30; y += 0.25f) ground.push_back(x, y, -1.73f, 0.1f);
  car = ground;
  for (float s = 0; s <= 4.2f; s += 0.05f) {  // the rear and the right side of a car
    const float top = s >= 1.0f && s <= 3.2f ? -0.2f : -0.8f;  // cabin above the boot and bonnet
    for (float z = -1.73f; z <= top; z += 0.05f) {
      car.push_back(10.0f + s, 3.0f, z, 0.5f);
      if (s <= 1.8f) car.push_back(10.0f, 3.0f + s, z, 0.5f);
    }
  }
  pointcloud::write_pcd(dir + "/0007/000000.pcd", pointcloud::PointCloud{}, pointcloud::PcdEncoding::Binary);  // a cloud with no point
  pointcloud::write_kitti_bin(dir + "/0007/000001.bin", ground);
  pointcloud::write_kitti_bin(dir + "/0007/000002.bin", car);
  ASSERT_EQ(run_mot3d("detect --points '" + dir + "/0007' --output '" + dir + "/det'", dir + "/log"), 0) << slurp(dir + "/log");
  const auto dets = io::read_kitti_detections(dir + "/det/det_Car/0007.txt");  // sequence from the folder name
  ASSERT_EQ(dets.size(), 1u) << slurp(dir + "/log");
  EXPECT_EQ(dets[0].frame, 2);
  EXPECT_TRUE(io::read_kitti_detections(dir + "/det/det_Pedestrian/0007.txt").empty());
  fs::remove_all(dir);
}

TEST(RunCli, UdacityRealSequence) {
  MOT3D_REQUIRE_SHARED("data/lidar_pcd/udacity_data_1");
  const std::string dir = test::temp_dir("run_udacity");
  ASSERT_EQ(run_mot3d("run --points '" + test::shared_path("data/lidar_pcd/udacity_data_1") + "' --output '" + dir +
                          "/out' --no-render",
                      dir + "/run.log"),
            0)
      << slurp(dir + "/run.log");
  std::cout << slurp(dir + "/run.log");
  const auto tracks = io::read_kitti_tracking(dir + "/out/tracks/0000.txt");
  EXPECT_FALSE(tracks.empty());  // parked cars and pedestrians are in the points
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::pipeline
