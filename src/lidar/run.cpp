// `mot3d run`: clouds -> detect -> odometry -> track -> state export -> sink, one frame at
// a time and in memory; the files are side outputs, staged for the whole run.
#include "mot3d/lidar/run.hpp"

#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/pipeline/track_sequence.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace mot3d::lidar {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A staged file's path, its folder created.
std::string staged(const io::OutputRun& run, const std::string& relative) {
  const std::string p = run.path(relative);
  fs::create_directories(fs::path(p).parent_path());
  return p;
}

}  // namespace

RunSummary run_sequence(const RunRequest& rq) {
  if (rq.points.empty() || rq.output.empty()) throw std::invalid_argument("run needs a point cloud folder and an output folder");
  validate(rq.tracker);
  const auto t_start = std::chrono::steady_clock::now();
  RunSummary sum;
  sum.sequence = rq.sequence.empty() ? io::cloud_sequence_name(rq.points) : rq.sequence;
  std::optional<io::KittiCalib> calib;
  if (!rq.calib.empty()) calib = io::read_calib_for(rq.calib, sum.sequence);
  std::map<int, io::StampedPose> given_poses;
  if (!rq.poses.empty()) given_poses = io::read_poses_for(rq.poses, sum.sequence);

  io::OutputRun run(rq.output);
  const std::string seq = sum.sequence;
  Tracker tracker(resolved_for_frame_rate(rq.tracker, rq.frame_rate));
  pipeline::SequenceStepper stepper(tracker, calib);
  io::StateExportWriter states(staged(run, "states/" + io::sequence_file_name(seq, io::SequenceFile::StateExport)));
  std::array<std::vector<io::KittiDetection>, kNumCategories> per_class;
  std::map<int, io::StampedPose> odometry_poses;

  if (rq.sink) {
    io::Sequence meta;
    meta.name = seq;
    meta.calib = calib;
    meta.fps = rq.frame_rate;
    meta.has_tracks = meta.has_detections = true;
    rq.sink->begin(meta, run.staging());
  }

  DetectRequest dq;
  dq.points = rq.points;
  dq.sequence = seq;
  dq.calib = calib;
  dq.detector = rq.detector;
  if (rq.poses.empty()) dq.odometry = rq.odometry;
  dq.frame_rate = rq.frame_rate;
  dq.progress = rq.progress;
  int next_frame = 0;  // frames without a cloud are stepped empty, as `mot3d track` steps them
  auto step = [&](int frame, const std::vector<io::KittiDetection>& dets, const std::optional<io::StampedPose>& pose) {
    const double time = pose ? pose->time : frame / rq.frame_rate;
    const FrameResult* r =
        stepper.step(frame, time, dets, pose ? std::optional<EgoPose>(pose->pose) : std::nullopt, nullptr);
    if (r) states.write(seq, *r, stepper.detections());
    return r;
  };
  auto pose_of = [&](int frame) -> std::optional<io::StampedPose> {
    const auto& poses = rq.poses.empty() ? odometry_poses : given_poses;
    const auto it = poses.find(frame);
    if (it != poses.end()) return it->second;
    if (tracker.size() == 0) return std::nullopt;  // not stepped
    throw std::runtime_error((rq.poses.empty() ? rq.points : rq.poses) + ": no ego pose for frame " + std::to_string(frame));
  };
  const DetectResult det = detect_frames(dq, [&](DetectedFrame&& f) {
    if (f.pose) odometry_poses[f.frame] = *f.pose;
    for (int g = next_frame; g < f.frame; ++g) step(g, {}, pose_of(g));
    next_frame = f.frame + 1;
    const std::optional<io::StampedPose> pose = pose_of(f.frame);
    const FrameResult* r = step(f.frame, f.detections, pose);
    if (rq.sink) {
      RunFrame out;
      out.frame.frame = f.frame;
      out.frame.time = pose ? pose->time : f.frame / rq.frame_rate;
      if (r) out.frame.tracks = r->tracks;
      for (const auto& d : f.detections) out.frame.detections.push_back(d.detection);
      out.frame.sequence_has_ground_truth = false;
      if (pose) {
        out.frame.ego = pose->pose;
        io::move_to_scene_frame(out.frame);
      }
      out.cloud = std::move(f.cloud);
      rq.sink->frame(std::move(out));
    }
    for (auto& d : f.detections) per_class[static_cast<std::size_t>(d.detection.category)].push_back(std::move(d));
  });
  // Given poses beyond the last cloud are stepped too (as `mot3d track --poses` does).
  if (!given_poses.empty())
    for (int g = next_frame; g <= given_poses.rbegin()->first; ++g) step(g, {}, pose_of(g));

  for (int c = 0; c < kNumCategories; ++c)
    io::write_kitti_detections(staged(run, io::DatasetTree{"."}.detections("det", static_cast<Category>(c)) + "/" + io::sequence_file_name(seq, io::SequenceFile::Text)),
                               per_class[static_cast<std::size_t>(c)]);
  if (rq.poses.empty()) io::write_poses(staged(run, io::DatasetTree{"."}.poses() + "/" + io::sequence_file_name(seq, io::SequenceFile::Text)), odometry_poses);
  const pipeline::SequenceOutput& result = stepper.output();
  io::write_kitti_tracking(staged(run, "tracks/" + io::sequence_file_name(seq, io::SequenceFile::Text)), result.results);
  states.commit();
  if (rq.sink) rq.sink->finish();
  run.commit();

  sum.frames = det.frames;
  sum.detections = det.detections;
  sum.median_detect_ms = median(det.detect_ms);
  sum.median_odometry_ms = median(det.odometry_ms);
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
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sum;
}

}  // namespace mot3d::lidar
