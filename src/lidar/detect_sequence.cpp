// `mot3d detect` and the first stage of `mot3d run`: clouds -> detections (+ odometry).
#include "mot3d/detect/detector.hpp"
#include "mot3d/detect/odometry.hpp"
#include "mot3d/io/cloud_files.hpp"
#include "mot3d/strings.hpp"
#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/sensor_frames.hpp"
#include "mot3d/lidar/run.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;

namespace mot3d::lidar {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

DetectResult detect_frames(const DetectRequest& rq, const std::function<void(DetectedFrame&&)>& on_frame) {
  detect::validate(rq.detector);
  if (!(rq.frame_rate > 0)) throw std::invalid_argument("frame rate must be > 0");
  DetectResult res;
  res.sequence = rq.sequence.empty() ? io::cloud_sequence_name(rq.points) : rq.sequence;
  if (!(res.sequence.size() == 4 && all_digits(res.sequence))) throw std::invalid_argument("sequence name must be four digits, got " + quoted_value(res.sequence));
  const std::map<std::int64_t, std::string> files = io::list_point_cloud_frames(rq.points);
  const Eigen::Isometry3d G = io::ground_from_velodyne(rq.calib);

  std::optional<detect::LidarOdometry> odometry;
  if (rq.odometry) odometry.emplace(*rq.odometry);
  const int total = static_cast<int>(files.size());
  int done = 0;
  for (const auto& [frame_number, path] : files) {
    const int frame = static_cast<int>(frame_number);  // list_point_cloud_frames caps it
    DetectedFrame out;
    out.frame = frame;
    auto t0 = std::chrono::steady_clock::now();
    auto cloud = std::make_shared<const pointcloud::PointCloud>(pointcloud::read_point_cloud(path));
    res.read_ms.push_back(ms_since(t0));
    t0 = std::chrono::steady_clock::now();
    const auto dets = detect::detect(*cloud, rq.detector);
    res.detect_ms.push_back(ms_since(t0));
    res.frame_detections[frame] = static_cast<int>(dets.size());
    for (const Detection& d : dets) {
      io::KittiDetection k;
      k.frame = frame;
      k.detection = io::to_tracking_frame(d, G, rq.calib);
      k.alpha = io::observation_angle(io::ground_to_camera(k.detection.box));
      out.detections.push_back(io::as_written(k));
      ++res.detections[static_cast<std::size_t>(d.category)];
    }
    // The files hold one class each: a frame's detections are read back class by class.
    std::stable_sort(out.detections.begin(), out.detections.end(), [](const auto& a, const auto& b) {
      return a.detection.category < b.detection.category;
    });
    if (odometry) {
      t0 = std::chrono::steady_clock::now();
      std::vector<Box3D> objects;
      for (const Detection& d : dets) objects.push_back(d.box);
      const Eigen::Isometry3d world_from_velo = odometry->add_scan(*cloud, objects);
      res.odometry_ms.push_back(ms_since(t0));
      out.pose = io::as_written(
          io::StampedPose{frame / rq.frame_rate, detect::to_ego_pose(io::pose_in_tracking_frame(world_from_velo, G))});
    }
    out.cloud = std::move(cloud);
    ++res.frames;
    on_frame(std::move(out));
    if (rq.progress) rq.progress("detect", ++done, total);
  }
  return res;
}

DetectResult detect_sequence(const DetectRequest& rq, const std::string& output, const std::string& poses_output) {
  std::array<std::vector<io::KittiDetection>, kNumCategories> per_class;
  std::map<int, io::StampedPose> poses;
  // Every cloud is read before anything is written; the files are staged and moved into
  // place together (io::OutputRun), so a bad cloud leaves nothing under a final name.
  const DetectResult res = detect_frames(rq, [&](DetectedFrame&& f) {
    for (auto& d : f.detections) per_class[static_cast<std::size_t>(d.detection.category)].push_back(std::move(d));
    if (f.pose) poses[f.frame] = *f.pose;
  });
  io::OutputRuns runs;
  io::OutputRun* det_run = runs.for_folder(output);
  for (int c = 0; c < kNumCategories; ++c) {
    const std::string rel = io::class_folder_name("det", static_cast<Category>(c)) + "/" + io::sequence_file_name(res.sequence, io::SequenceFile::Text);
    fs::create_directories(fs::path(det_run->path(rel)).parent_path());
    io::write_kitti_detections(det_run->path(rel), per_class[static_cast<std::size_t>(c)]);
  }
  if (rq.odometry && !poses_output.empty()) io::write_poses(runs.for_folder(poses_output)->path(io::sequence_file_name(res.sequence, io::SequenceFile::Text)), poses);
  runs.commit_all();
  return res;
}

}  // namespace mot3d::lidar
