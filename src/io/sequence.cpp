// The KITTI-style layout rules of one sequence (see sequence.hpp). Every source is in the
// ego frame of its frame (KITTI files after camera_to_ground; state exports: the tracker
// reports in the ego frame). With ego poses everything is moved into the world frame, so
// that the ego drives through a still scene and trails show real motion.
#include "mot3d/io/sequence.hpp"

#include "mot3d/ego_pose.hpp"
#include "mot3d/strings.hpp"

#include "mot3d/io/cloud_files.hpp"
#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/sensor_frames.hpp"
#include "mot3d/io/state_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

bool is_dir(const std::string& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

void require_exists(const std::string& p, const char* what) {
  std::error_code ec;
  if (!fs::exists(p, ec)) throw std::runtime_error(std::string(what) + " not found: " + p);
}

std::string stem_of(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  for (const char* x : {".pcd.bin", ".jsonl", ".txt", ".bin", ".pcd", ".ply"})
    if (ends_with(name, x)) return name.substr(0, name.size() - std::strlen(x));
  return name;
}

struct Loaded {
  std::map<std::int64_t, SequenceFrame> frames;
  std::map<std::int64_t, double> times;
  SequenceFrame& at(std::int64_t f) {
    auto& x = frames[f];
    x.frame = f;
    return x;
  }
};

// A tracks argument: the sequence's state export, else its KITTI result file.
std::string tracks_file(const std::string& src, const std::string& seq) {
  std::error_code ec;
  if (is_dir(src) && fs::is_regular_file(fs::path(src) / sequence_file_name(seq, SequenceFile::StateExport), ec))
    return sequence_file_for(src, seq, SequenceFile::StateExport, "--tracks");
  return sequence_file_for(src, seq, SequenceFile::Text, "--tracks");
}

}  // namespace

void move_to_scene_frame(SequenceFrame& f) {
  const EgoPose& p = f.ego;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(p.yaw).toRotationMatrix();
  for (auto& t : f.tracks) {
    t.box = to_world(t.box, p);
    t.predicted_xy = R * t.predicted_xy + Eigen::Vector2d(p.x, p.y);
    t.predicted_cov_xy = R * t.predicted_cov_xy * R.transpose();
  }
  for (auto& d : f.detections) d.box = to_world(d.box, p);
  for (auto& g : f.ground_truth) g.box = to_world(g.box, p);
}

double frame_rate_of(const std::map<std::int64_t, double>& times, double fallback) {
  std::vector<double> steps;
  for (auto it = times.begin(); it != times.end() && std::next(it) != times.end(); ++it) {
    const auto nx = std::next(it);
    if (nx->first > it->first && nx->second > it->second) steps.push_back((nx->second - it->second) / (nx->first - it->first));
  }
  if (steps.empty()) return fallback;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return 1.0 / steps[steps.size() / 2];
}

void parse_frame_range(const std::string& text, std::optional<std::int64_t>& first,
                       std::optional<std::int64_t>& last) {
  auto num = [&](const std::string& s) -> std::optional<std::int64_t> {
    if (s.empty()) return std::nullopt;
    if (!all_digits(s) || s.size() > 9 || std::stoll(s) > limits::kMaxFrame)
      throw std::invalid_argument("--frames: expected A:B with frame numbers in [0, " +
                                  std::to_string(limits::kMaxFrame) + "], got " + quoted_value(text));
    return std::stoll(s);
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    first = last = num(text);
    if (!first) throw std::invalid_argument("--frames: empty range");
  } else {
    first = num(text.substr(0, colon));
    last = num(text.substr(colon + 1));
  }
  if (first && last && *last < *first) throw std::invalid_argument("--frames: " + text + " ends before it starts");
}

Sequence open_sequence(const SequenceSources& src) {
  for (const auto& [p, what] : {std::pair{src.points, "--points"}, {src.tracks, "--tracks"},
                                {src.detections, "--detections"}, {src.ground_truth, "--gt"},
                                {src.calib, "--calib"}, {src.poses, "--poses"}})
    if (!p.empty()) require_exists(p, what);

  // Which sequence: given, else from the first source that names one.
  std::string seq = src.sequence;
  if (seq.empty() && !src.tracks.empty())
    seq = is_dir(src.tracks) ? [&] {
      auto s = sequences_with(src.tracks, SequenceFile::StateExport);
      if (s.empty()) s = sequences_with(src.tracks, SequenceFile::Text);
      return s.empty() ? std::string() : s.front();
    }() : stem_of(src.tracks);
  if (seq.empty() && !src.ground_truth.empty())
    seq = is_dir(src.ground_truth) ? [&] {
      auto s = list_sequences(src.ground_truth);
      return s.empty() ? std::string() : s.front();
    }() : stem_of(src.ground_truth);
  const std::vector<Category> all_classes = {Category::Car, Category::Pedestrian, Category::Cyclist};
  std::optional<DetectionSource> detections;
  if (!src.detections.empty()) detections.emplace(src.detections, all_classes);
  if (seq.empty() && detections) {
    const auto s = detections->sequences();
    if (!s.empty()) seq = s.front();
  }
  if (seq.empty() && !src.points.empty() && is_dir(src.points)) {
    std::vector<std::string> subs;
    for (const auto& e : fs::directory_iterator(src.points))
      if (e.is_directory()) subs.push_back(e.path().filename().string());
    std::sort(subs.begin(), subs.end());
    seq = subs.empty() ? fs::path(src.points).filename().string() : subs.front();
  }

  Sequence out;
  out.name = seq;
  Loaded L;
  bool export_has_dets = false;
  bool kitti_results = false;  // plain result files: no confidence, no covariance

  if (!src.tracks.empty()) {
    const std::string path = tracks_file(src.tracks, seq);
    out.has_tracks = true;
    if (ends_with(path, ".jsonl")) {
      const auto frames = read_state_export(path);
      std::string want = src.sequence;
      for (const auto& f : frames) {
        if (want.empty()) want = f.sequence;  // a file holding several sequences: the first
        if (f.sequence != want) continue;
        SequenceFrame& in = L.at(f.result.frame);
        in.tracks = f.result.tracks;
        in.detections = f.detections;
        L.times[f.result.frame] = f.result.time;
        export_has_dets = true;
      }
      if (L.frames.empty()) throw std::runtime_error(path + ": no frames of sequence " + quoted_value(want));
    } else {
      for (const auto& o : read_kitti_tracking(path)) {
        if (o.type == "DontCare") continue;
        TrackReport t;
        t.id = o.track_id;
        t.category = category_from_string(o.type);
        t.box = camera_to_ground(o.box);
        t.score = o.score.value_or(1.0);
        t.confidence = std::clamp(t.score, 0.0, 1.0);
        t.high_confidence = t.associated = t.reported = true;
        L.at(o.frame).tracks.push_back(t);
      }
      kitti_results = true;
    }
  }
  if (!src.detections.empty()) {
    for (auto& f : L.frames) f.second.detections.clear();  // explicit detections replace the export's
    for (const auto& d : detections->read(seq)) L.at(d.frame).detections.push_back(d.detection);
    out.has_detections = true;
  } else {
    out.has_detections = export_has_dets;
  }
  if (!src.ground_truth.empty()) {
    const std::string path = sequence_file_for(src.ground_truth, seq, SequenceFile::Text, "--gt");
    for (const auto& o : read_kitti_tracking(path)) {
      if (o.type == "DontCare") continue;
      L.at(o.frame).ground_truth.push_back({o.track_id, o.type, camera_to_ground(o.box)});
    }
    out.has_ground_truth = true;
  }
  if (!src.calib.empty()) out.calib = read_calib_for(src.calib, seq);
  std::map<int, StampedPose> poses;
  if (!src.poses.empty()) poses = read_poses_for(src.poses, seq);

  std::string one_cloud;  // --points names one cloud file: the cloud of the one frame drawn
  std::string cloud_dir;
  if (!src.points.empty()) {
    std::string dir = src.points;
    if (is_dir(dir + "/" + seq)) dir += "/" + seq;  // KITTI velodyne/SSSS/NNNNNN.bin
    if (is_dir(dir)) {
      out.cloud_files = list_point_cloud_frames(dir);
      cloud_dir = dir;
    } else if (is_point_cloud_file(dir)) {
      one_cloud = dir;
    } else {
      throw std::runtime_error("--points: " + dir + " is neither a folder of point clouds nor a cloud file "
                               "(.pcd .bin .pcd.bin .ply)");
    }
  }

  // Frame range: every frame any source knows, made contiguous (empty frames still show).
  std::set<std::int64_t> known;
  for (const auto& [f, _] : L.frames) known.insert(f);
  for (const auto& [f, _] : out.cloud_files) known.insert(f);
  for (const auto& [f, _] : poses) known.insert(f);
  if (known.empty() && !one_cloud.empty()) known.insert(src.first_frame.value_or(0));
  if (known.empty()) throw std::runtime_error("nothing to render: give --points, --tracks, --detections or --gt with data");
  std::int64_t lo = *known.begin(), hi = *known.rbegin();
  if (src.first_frame) lo = std::max(lo, *src.first_frame);
  if (src.last_frame) hi = std::min(hi, *src.last_frame);
  if (lo > hi) throw std::runtime_error("--frames selects no frame (the data has frames " +
                                        std::to_string(*known.begin()) + " to " + std::to_string(*known.rbegin()) + ")");
  // Clouds were asked for: frames drawn without any would be pictures of nothing.
  if (!one_cloud.empty()) {
    if (hi > lo)
      throw std::runtime_error("--points: one cloud file (" + one_cloud + ") for frames " + std::to_string(lo) + " to " +
                               std::to_string(hi) + ": give a folder of clouds, one a frame, or --frames with one frame");
    out.cloud_files[lo] = one_cloud;
  } else if (!cloud_dir.empty() && out.cloud_files.lower_bound(lo) == out.cloud_files.upper_bound(hi)) {
    throw std::runtime_error("--points: no cloud of " + cloud_dir + " is in frames " + std::to_string(lo) + " to " +
                             std::to_string(hi) + " (its clouds are frames " + std::to_string(out.cloud_files.begin()->first) +
                             " to " + std::to_string(out.cloud_files.rbegin()->first) + ")");
  }

  // Frame rate: from the timestamps (state export first, then poses).
  std::map<std::int64_t, double> pose_times;
  for (const auto& [f, p] : poses) pose_times[f] = p.time;
  out.fps = frame_rate_of(L.times, frame_rate_of(pose_times, out.fps));

  // Frames before the range are kept (not drawn) so that trails and framing are right.
  out.begin = static_cast<std::size_t>(lo - *known.begin());
  for (std::int64_t f = *known.begin(); f <= hi; ++f) {
    SequenceFrame in;
    if (auto it = L.frames.find(f); it != L.frames.end()) in = std::move(it->second);
    in.frame = f;
    if (auto t = L.times.find(f); t != L.times.end()) in.time = t->second;
    else if (auto p = poses.find(static_cast<int>(f)); p != poses.end()) in.time = p->second.time;
    else in.time = static_cast<double>(f) / out.fps;
    in.tracks_have_confidence = in.tracks_have_prediction = !kitti_results;
    in.sequence_has_tracks = out.has_tracks;
    in.sequence_has_detections = out.has_detections;
    in.sequence_has_ground_truth = out.has_ground_truth;
    if (!poses.empty()) {
      const auto p = poses.find(static_cast<int>(f));
      if (p == poses.end()) throw std::runtime_error("no ego pose for frame " + std::to_string(f) + " in " + src.poses);
      in.ego = p->second.pose;
      move_to_scene_frame(in);
    }
    out.frames.push_back(std::move(in));
  }
  return out;
}

namespace {

const char* extension_of(SequenceFile kind) {
  switch (kind) {
    case SequenceFile::Text: return ".txt";
    case SequenceFile::StateExport: return ".jsonl";
    case SequenceFile::Trace: return ".trace.jsonl";
  }
  return ".txt";
}

}  // namespace

std::string sequence_file_name(const std::string& sequence, SequenceFile kind) {
  return sequence + extension_of(kind);
}

std::string sequence_file_for(const std::string& file_or_dir, const std::string& sequence, SequenceFile kind,
                              const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(file_or_dir, ec)) {
    const std::string f = (fs::path(file_or_dir) / sequence_file_name(sequence, kind)).string();
    if (!fs::is_regular_file(f, ec))
      throw std::runtime_error(what + ": no " + sequence_file_name(sequence, kind) + " in " + file_or_dir);
    return f;
  }
  if (!fs::exists(file_or_dir, ec)) throw std::runtime_error(what + ": " + file_or_dir + " does not exist");
  return file_or_dir;
}

std::vector<std::string> sequences_with(const std::string& dir, SequenceFile kind) {
  std::vector<std::string> out;
  const std::string ext = extension_of(kind);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !ends_with(name, ext)) continue;
    const std::string stem = name.substr(0, name.size() - ext.size());
    // "0000.trace.jsonl" is not the state export of a sequence "0000.trace".
    if (kind == SequenceFile::StateExport && ends_with(stem, ".trace")) continue;
    out.push_back(stem);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string cloud_sequence_name(const std::string& points_dir) {
  fs::path p(points_dir);
  if (p.filename().empty()) p = p.parent_path();  // trailing slash
  const std::string name = p.filename().string();
  return name.size() == 4 && all_digits(name) ? name : "0000";
}

std::vector<std::string> cloud_sequences(const std::string& points_root) {
  if (!fs::is_directory(points_root)) throw std::runtime_error(points_root + ": not a folder of SSSS/ cloud folders");
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(points_root)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.size() == 4 && all_digits(name)) out.push_back(name);
  }
  if (out.empty()) throw std::runtime_error(points_root + ": no SSSS/ cloud folders (four-digit names) in it");
  std::sort(out.begin(), out.end());
  return out;
}

KittiCalib read_calib_for(const std::string& file_or_dir, const std::string& sequence) {
  return read_kitti_calib(sequence_file_for(file_or_dir, sequence, SequenceFile::Text, "--calib"));
}

std::map<int, StampedPose> read_poses_for(const std::string& file_or_dir, const std::string& sequence) {
  return read_poses(sequence_file_for(file_or_dir, sequence, SequenceFile::Text, "--poses"));
}

Eigen::Isometry3d scene_from_sensor(const Sequence& seq, const SequenceFrame& frame) {
  Eigen::Isometry3d ego_from_sensor = Eigen::Isometry3d::Identity();
  if (seq.calib) ego_from_sensor = ground_from_velodyne(seq.calib);
  else if (const auto s = seq.ego_from_sensor.find(frame.frame); s != seq.ego_from_sensor.end()) ego_from_sensor = s->second;
  const EgoPose& p = frame.ego;
  Eigen::Isometry3d scene_from_ego = Eigen::Isometry3d::Identity();
  scene_from_ego.linear().topLeftCorner<2, 2>() = Eigen::Rotation2Dd(p.yaw).toRotationMatrix();
  scene_from_ego.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return scene_from_ego * ego_from_sensor;
}

}  // namespace mot3d::io
