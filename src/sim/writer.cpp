#include "mot3d/sim/writer.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/kitti_detections.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace mot3d::sim {

namespace fs = std::filesystem;

namespace {

std::string matrix_line(const char* key, const double* v, int n) {
  std::string s = key;
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, " %.12e", v[i]);
    s += buf;
  }
  return s + "\n";
}

template <int R, int C>
std::string row_major(const char* key, const Eigen::Matrix<double, R, C>& m) {
  double v[R * C];
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) v[r * C + c] = m(r, c);
  return matrix_line(key, v, R * C);
}

std::string frame_name(int frame) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", frame);
  return buf;
}

void check_sequence(const std::string& s) {
  if (s.size() != 4 || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("sequence name must be four digits, got '" + s + "'");
}

}  // namespace

std::string format_ab3dmot_detection(int frame, const Detection& d) {
  return io::format_kitti_detection(frame, d);
}

std::string format_calib(const io::KittiCalib& k) {
  Eigen::Matrix<double, 3, 4> imu = Eigen::Matrix<double, 3, 4>::Zero();
  imu.leftCols<3>().setIdentity();
  // P0..P3 identical: one simulated camera; Tr_imu_velo = identity (no IMU offset).
  return row_major("P0:", k.P2) + row_major("P1:", k.P2) + row_major("P2:", k.P2) +
         row_major("P3:", k.P2) + row_major("R_rect", k.R_rect) +
         row_major("Tr_velo_cam", k.Tr_velo_cam) + row_major("Tr_imu_velo", imu);
}

SimulationSummary write_simulation(const Scenario& scenario, const SimulateOptions& opt) {
  check_sequence(opt.sequence);
  if (opt.output_dir.empty()) throw std::invalid_argument("no output folder given");
  const auto t0 = std::chrono::steady_clock::now();
  const Simulator sim(scenario, opt.seed);
  const fs::path out(opt.output_dir);
  const std::string seq = opt.sequence;
  for (const char* d : {"label_02", "calib", "poses", "detection/sim_Car", "detection/sim_Pedestrian",
                        "detection/sim_Cyclist"})
    fs::create_directories(out / d);
  const fs::path clouds = out / "velodyne" / seq;
  if (opt.write_clouds) fs::create_directories(clouds);

  SimulationSummary sum;
  sum.frames = sim.num_frames();
  std::vector<io::KittiObject> labels;
  std::array<std::ostringstream, kNumCategories> dets;
  std::ostringstream poses;
  for (int f = 0; f < sum.frames; ++f) {
    const SimFrame fr = sim.frame(f, opt.write_clouds);
    if (opt.write_clouds) {
      io::AtomicFile bin((clouds / (frame_name(f) + ".bin")).string(), true);
      // KITTI .bin: little-endian float32 x y z intensity (this host's float layout).
      bin.stream().write(reinterpret_cast<const char*>(fr.scan.points.data()),
                         static_cast<std::streamsize>(fr.scan.points.size() * sizeof(float)));
      bin.commit();
    }
    sum.points += fr.scan.num_points();
    labels.insert(labels.end(), fr.labels.begin(), fr.labels.end());
    for (const auto& d : fr.detections) {
      dets[static_cast<std::size_t>(d.detection.category)] << format_ab3dmot_detection(f, d.detection) << '\n';
      ++sum.detections[static_cast<std::size_t>(d.detection.category)];
      if (d.actor < 0) ++sum.false_positives;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%d %.6f %.6f %.6f %.6f %.9f\n", f, fr.time, fr.ego.x, fr.ego.y,
                  fr.ego.z, fr.ego.yaw);
    poses << buf;
  }
  sum.labels = labels.size();
  io::write_kitti_tracking((out / "label_02" / (seq + ".txt")).string(), labels);
  for (int k = 0; k < kNumCategories; ++k) {
    const std::string dir = std::string("detection/sim_") + to_string(static_cast<Category>(k));
    io::write_file_atomic((out / dir / (seq + ".txt")).string(), dets[static_cast<std::size_t>(k)].str());
  }
  io::write_file_atomic((out / "calib" / (seq + ".txt")).string(), format_calib(make_calib(scenario.camera)));
  io::write_file_atomic((out / "poses" / (seq + ".txt")).string(), poses.str());
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json m;
  m["generator"] = "mot3d simulate";
  m["scenario"] = {{"name", scenario.name}, {"source", opt.scenario_source},
                   {"description", scenario.description}};
  m["seed"] = opt.seed;
  m["frame_rate_hz"] = scenario.frame_rate;
  m["sequences"] = nlohmann::json::array({{{"name", seq}, {"frames", sum.frames}}});
  m["lidar"] = {{"beams", scenario.lidar.beams}, {"columns", scenario.lidar.columns()},
                {"max_range_m", scenario.lidar.max_range}, {"height_m", scenario.lidar.height},
                {"point_clouds", opt.write_clouds}};
  m["counts"] = {{"points", sum.points},
                 {"labels", sum.labels},
                 {"detections_car", sum.detections[0]},
                 {"detections_pedestrian", sum.detections[1]},
                 {"detections_cyclist", sum.detections[2]},
                 {"false_positives", sum.false_positives}};
  m["layout"] = {{"labels", "label_02/SSSS.txt"},
                 {"detections", "detection/sim_{Car,Pedestrian,Cyclist}/SSSS.txt"},
                 {"calib", "calib/SSSS.txt"},
                 {"point_clouds", "velodyne/SSSS/NNNNNN.bin (float32 x y z intensity)"},
                 {"poses", "poses/SSSS.txt (frame time_s x y z yaw, world <- LiDAR)"}};
  m["actors"] = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.actors.size(); ++i)
    m["actors"].push_back({{"track_id", i}, {"name", scenario.actors[i].name},
                           {"type", to_string(scenario.actors[i].type)}});
  m["simulation_seconds"] = sum.seconds;
  // Written last: a manifest means the folder is complete.
  io::write_file_atomic((out / "manifest.json").string(), m.dump(2) + "\n");
  return sum;
}

}  // namespace mot3d::sim
