// `mot3d run`: the stages chained, each one's files on disk before the next starts.
#include "mot3d/pipeline/lidar_run.hpp"

#include "mot3d/pipeline/track_sequence.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/state_export.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace mot3d::pipeline {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

class StageClock {
 public:
  explicit StageClock(std::vector<StageTime>& out) : out_(out) {}
  void start() { t0_ = std::chrono::steady_clock::now(); }
  void stop(const std::string& stage) {
    out_.push_back({stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count()});
  }

 private:
  std::vector<StageTime>& out_;
  std::chrono::steady_clock::time_point t0_;
};

std::vector<io::KittiDetection> read_detections(const fs::path& dir, const std::string& seq) {
  std::vector<io::KittiDetection> all;
  for (int c = 0; c < kNumCategories; ++c) {
    const fs::path p = dir / ("det_" + std::string(to_string(static_cast<Category>(c)))) / (seq + ".txt");
    for (auto& d : io::read_kitti_detections(p.string())) all.push_back(std::move(d));
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  return all;
}

}  // namespace

RunSummary run_lidar_sequence(const RunRequest& rq) {
  if (rq.points.empty() || rq.output.empty()) throw std::invalid_argument("run needs a point cloud folder and an output folder");
  validate(rq.tracker);
  RunSummary sum;
  StageClock clock(sum.stages);
  const fs::path out(rq.output);
  sum.sequence = rq.sequence.empty() ? sequence_name_for(rq.points) : rq.sequence;
  std::optional<io::KittiCalib> calib;
  if (!rq.calib.empty()) calib = read_calib_for(rq.calib, sum.sequence);
  std::map<int, io::StampedPose> given_poses;
  if (!rq.poses.empty())
    given_poses = io::read_poses(fs::is_directory(rq.poses) ? rq.poses + "/" + sum.sequence + ".txt" : rq.poses);

  // 1-2. Detection and odometry, one read per cloud.
  clock.start();
  DetectRequest dq;
  dq.points = rq.points;
  dq.output = (out / "detection").string();
  dq.sequence = sum.sequence;
  dq.calib = calib;
  dq.detector = rq.detector;
  if (rq.poses.empty()) dq.odometry = rq.odometry;
  dq.poses_output = (out / "poses").string();
  dq.frame_rate = rq.frame_rate;
  dq.progress = rq.progress;
  const DetectResult det = detect_sequence(dq);
  clock.stop(rq.poses.empty() ? "detect+odometry" : "detect");
  sum.frames = det.frames;
  sum.detections = det.detections;
  sum.median_detect_ms = median(det.detect_ms);
  sum.median_odometry_ms = median(det.odometry_ms);

  // 3-4. Tracking and state export, from the files just written.
  clock.start();
  SequenceInput in;
  in.name = sum.sequence;
  in.detections = read_detections(out / "detection", sum.sequence);
  in.num_frames = det.frame_detections.empty() ? 0 : det.frame_detections.rbegin()->first + 1;
  in.calib = calib;
  in.frame_rate = rq.frame_rate;
  const std::string poses_dir = rq.poses.empty() ? (out / "poses").string() : rq.poses;
  in.poses = rq.poses.empty() ? io::read_poses((out / "poses" / (sum.sequence + ".txt")).string()) : given_poses;
  if (!in.poses.empty()) in.num_frames = std::max(in.num_frames, in.poses.rbegin()->first + 1);
  Tracker tracker(resolved_for_frame_rate(rq.tracker, rq.frame_rate));
  fs::create_directories(out / "tracks");
  fs::create_directories(out / "states");
  io::StateExportWriter states((out / "states" / (sum.sequence + ".jsonl")).string());
  int stepped = 0;
  const auto result = track_sequence(tracker, in, [&](const FrameResult& r, const std::vector<Detection>& d) {
    states.write(sum.sequence, r, d);
    if (rq.progress) rq.progress("track", ++stepped, in.num_frames);
  });
  io::write_kitti_tracking((out / "tracks" / (sum.sequence + ".txt")).string(), result.results);
  states.commit();
  clock.stop("track+export");
  sum.tracks = result.tracks;
  std::set<int> frames_with;
  std::map<int, std::pair<int, int>> span;  // id -> first, last frame
  for (const auto& o : result.results) {
    frames_with.insert(o.frame);
    auto [it, fresh] = span.emplace(o.track_id, std::make_pair(o.frame, o.frame));
    if (!fresh) it->second.first = std::min(it->second.first, o.frame), it->second.second = std::max(it->second.second, o.frame);
  }
  sum.frames_with_tracks = static_cast<int>(frames_with.size());
  for (const auto& [id, s] : span)
    if ((s.second - s.first) / rq.frame_rate > 1.0) ++sum.tracks_longer_than_1s;

  // 5. Render.
  if (rq.render) {
    clock.start();
    RenderInputs ri;
    ri.points = rq.points;
    ri.states = (out / "states").string();
    ri.detections = (out / "detection").string();
    ri.calib = rq.calib;
    ri.poses = poses_dir;
    ri.sequence = sum.sequence;
    ri.output_dir = (out / "render").string();
    ri.video = rq.video.empty() ? (out / "video.mp4").string() : rq.video;
    rq.render(ri);
    sum.video = ri.video;
    clock.stop("render");
  }
  return sum;
}

}  // namespace mot3d::pipeline
