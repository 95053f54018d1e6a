// A three-frame KITTI-layout dataset written by hand for the sequence and CLI tests.
// Ground truth: one car 10 m ahead (camera z = 10), moving 1 m forward per frame.
// Velodyne -> camera calibration: the axis swap plus a 0.27 m / 0.08 m offset, so a
// velodyne point (x, y, z) lands at ground-plane (x - 0.27, y, z - 0.08).
#pragma once

#include "shared_data.hpp"

#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/io/state_export.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace mot3d::test {

inline std::string write_tiny_dataset(const std::string& name) {
  namespace fs = std::filesystem;
  const std::string d = temp_dir(name);
  for (const char* sub : {"label_02", "detection/sim_Car", "detection/sim_Pedestrian", "calib", "velodyne/0000",
                          "poses", "states"})
    fs::create_directories(d + "/" + sub);
  {
    std::ofstream gt(d + "/label_02/0000.txt");
    for (int f = 0; f < 3; ++f)
      gt << f << " 1 Car 0 0 0 100 100 200 200 1.5 1.8 4.0 0 1.65 " << 10 + f << " 0\n"
         << f << " -1 DontCare -1 -1 -10 0 0 10 10 -1 -1 -1 -1000 -1000 -1000 -10\n";
  }
  {
    std::ofstream car(d + "/detection/sim_Car/0000.txt");
    for (int f = 0; f < 3; ++f) car << f << ",2,100,100,200,200,0.9,1.5,1.8,4.0,0.1,1.65," << 10 + f << ",0,0\n";
    std::ofstream ped(d + "/detection/sim_Pedestrian/0000.txt");
    ped << "1,1,10,10,20,20,0.5,1.7,0.6,0.8,3,1.65,6,0,0\n";
  }
  std::ofstream(d + "/calib/0000.txt")
      << "P2: 700 0 600 0 0 700 180 0 0 0 1 0\nR_rect: 1 0 0 0 1 0 0 0 1\n"
         "Tr_velo_cam: 0 -1 0 0 0 0 -1 0.08 1 0 0 -0.27\n";
  std::ofstream(d + "/poses/0000.txt") << "0 0.0 0 0 0 0\n1 0.1 1 0 0 0\n2 0.2 2 0 0 0\n";
  for (int f = 0; f < 3; ++f) {
    pointcloud::PointCloud c;
    c.has_intensity = true;
    for (int i = 0; i < 50; ++i) c.push_back(5.0f + 0.2f * i, -2.0f + 0.1f * f, -1.65f, 0.5f);
    c.push_back(10.0f + f, 0.0f, -0.8f, 0.9f);  // a return on the car
    char name[64];
    std::snprintf(name, sizeof name, "/velodyne/0000/%06d.bin", f);
    pointcloud::write_kitti_bin(d + name, c);
  }
  {
    io::StateExportWriter w(d + "/states/0000.jsonl");
    for (int f = 0; f < 3; ++f) {
      FrameResult r;
      r.frame = f;
      r.time = 0.5 * f;  // 2 Hz
      TrackReport t;
      t.id = 4;
      t.category = Category::Car;
      t.box = {10.0 + f, 0.0, -0.9, 4.0, 1.8, 1.5, 0.0};
      t.confidence = 0.2 + 0.3 * f;
      t.high_confidence = f > 0;
      t.reported = true;
      t.state = Eigen::VectorXd::Zero(7);
      t.covariance = Eigen::MatrixXd::Identity(7, 7);
      t.predicted_xy = {10.5 + f, 0.0};
      t.predicted_cov_xy << 0.5, 0.1, 0.1, 0.25;
      r.tracks.push_back(t);
      Detection det;
      det.box = t.box;
      det.category = Category::Car;
      det.score = 0.9;
      w.write("0000", r, {det});
    }
    w.commit();
  }
  return d;
}

}  // namespace mot3d::test
