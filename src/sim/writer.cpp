#include "mot3d/sim/writer.hpp"

#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/sequence.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/text_format.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mot3d::sim {

namespace fs = std::filesystem;

namespace {

std::string frame_name(int frame) { return io::format_text("%06d", frame); }

void check_sequence(const std::string& s) {
  if (s.size() != 4 || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("sequence name must be four digits, got " + quoted_value(s));
}

}  // namespace

SimulationSummary write_simulation(const Scenario& scenario, const SimulateOptions& opt) {
  check_sequence(opt.sequence);
  if (opt.output_dir.empty()) throw std::invalid_argument("no output folder given");
  const auto t0 = std::chrono::steady_clock::now();
  const Simulator sim(scenario, opt.seed);
  const io::DatasetTree tree{opt.output_dir};
  const std::string seq = opt.sequence;
  const std::string file = io::sequence_file_name(seq, io::SequenceFile::Text);
  for (const std::string& d : {tree.labels(), tree.calib(), tree.poses()}) fs::create_directories(d);
  for (int k = 0; k < kNumCategories; ++k) fs::create_directories(tree.detections("sim", static_cast<Category>(k)));
  const fs::path clouds = tree.velodyne(seq);
  if (opt.write_clouds) fs::create_directories(clouds);

  SimulationSummary sum;
  sum.frames = sim.num_frames();
  std::vector<io::KittiObject> labels;
  std::array<std::vector<io::KittiDetection>, kNumCategories> dets;
  std::map<int, io::StampedPose> poses;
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
      dets[static_cast<std::size_t>(d.detection.category)].push_back({f, d.detection, 0.0});
      ++sum.detections[static_cast<std::size_t>(d.detection.category)];
      if (d.actor < 0) ++sum.false_positives;
    }
    poses[f] = {fr.time, fr.ego};
  }
  sum.labels = labels.size();
  io::write_kitti_tracking(tree.labels() + "/" + file, labels);
  for (int k = 0; k < kNumCategories; ++k)
    io::write_kitti_detections(tree.detections("sim", static_cast<Category>(k)) + "/" + file, dets[static_cast<std::size_t>(k)]);
  io::write_kitti_calib(tree.calib() + "/" + file, make_calib(scenario.camera));
  io::write_poses(tree.poses() + "/" + file, poses);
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
  io::write_file_atomic(tree.root + "/manifest.json", m.dump(2) + "\n");
  return sum;
}

}  // namespace mot3d::sim
