// `mot3d detect` and the first stage of `mot3d run`: clouds -> detections (+ odometry).
#include "mot3d/detect/detector.hpp"
#include "mot3d/detect/odometry.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/pointcloud_sequence.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/pipeline/frames.hpp"
#include "mot3d/pipeline/lidar_run.hpp"

#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;

namespace mot3d::pipeline {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool four_digits(const std::string& s) {
  return s.size() == 4 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::string sequence_name_for(const std::string& points_dir) {
  fs::path p(points_dir);
  if (p.filename().empty()) p = p.parent_path();  // trailing slash
  const std::string name = p.filename().string();
  return four_digits(name) ? name : "0000";
}

io::KittiCalib read_calib_for(const std::string& file_or_dir, const std::string& sequence) {
  return io::read_kitti_calib(fs::is_directory(file_or_dir) ? file_or_dir + "/" + sequence + ".txt" : file_or_dir);
}

DetectResult detect_sequence(const DetectRequest& rq) {
  detect::validate(rq.detector);
  if (!(rq.frame_rate > 0)) throw std::invalid_argument("frame rate must be > 0");
  DetectResult res;
  res.sequence = rq.sequence.empty() ? sequence_name_for(rq.points) : rq.sequence;
  if (!four_digits(res.sequence)) throw std::invalid_argument("sequence name must be four digits, got '" + res.sequence + "'");
  const std::map<int, std::string> files = io::list_point_cloud_frames(rq.points);
  const Eigen::Isometry3d G = ground_from_velodyne(rq.calib);

  std::array<std::vector<io::KittiDetection>, kNumCategories> per_class;
  std::map<int, io::StampedPose> poses;
  std::optional<detect::LidarOdometry> odometry;
  if (rq.odometry) odometry.emplace(*rq.odometry);
  const int total = static_cast<int>(files.size());
  int done = 0;
  for (const auto& [frame, path] : files) {
    auto t0 = std::chrono::steady_clock::now();
    const io::PointCloud cloud = io::read_point_cloud(path);  // ParseError names the file
    res.read_ms.push_back(ms_since(t0));
    t0 = std::chrono::steady_clock::now();
    const auto dets = detect::detect(cloud, rq.detector);
    res.detect_ms.push_back(ms_since(t0));
    res.frame_detections[frame] = static_cast<int>(dets.size());
    for (const Detection& d : dets) {
      io::KittiDetection k;
      k.frame = frame;
      k.detection = to_tracking_frame(d, G, rq.calib);
      k.alpha = io::observation_angle(io::ground_to_camera(k.detection.box));
      per_class[static_cast<std::size_t>(d.category)].push_back(k);
    }
    if (odometry) {
      t0 = std::chrono::steady_clock::now();
      const Eigen::Isometry3d world_from_velo = odometry->add_scan(cloud);
      res.odometry_ms.push_back(ms_since(t0));
      poses[frame] = {frame / rq.frame_rate, detect::to_ego_pose(pose_in_tracking_frame(world_from_velo, G))};
    }
    ++res.frames;
    if (rq.progress) rq.progress("detect", ++done, total);
  }

  // Every frame read: now the files, each written atomically.
  for (int c = 0; c < kNumCategories; ++c) {
    const fs::path dir = fs::path(rq.output) / ("det_" + std::string(to_string(static_cast<Category>(c))));
    fs::create_directories(dir);
    io::write_kitti_detections((dir / (res.sequence + ".txt")).string(), per_class[static_cast<std::size_t>(c)]);
    res.detections[static_cast<std::size_t>(c)] = per_class[static_cast<std::size_t>(c)].size();
  }
  if (odometry) {
    fs::create_directories(rq.poses_output);
    io::write_poses((fs::path(rq.poses_output) / (res.sequence + ".txt")).string(), poses);
  }
  return res;
}

}  // namespace mot3d::pipeline
