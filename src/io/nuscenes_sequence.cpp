// A nuScenes scene -> Sequence (see nuscenes_sequence.hpp): boxes from the global frame into
// each sample's ego frame, clouds from the LIDAR_TOP sensor frame into the ego frame, then
// everything into the scene frame by the sample's planar ego pose relative to the first one.
#include "mot3d/io/nuscenes_sequence.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/io/nuscenes_frames.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

namespace fs = std::filesystem;
namespace ns = mot3d::io::nuscenes;

namespace mot3d::io {

namespace {

// String tracking ids -> per-scene integer track IDs (1, 2, ... in order of appearance,
// which also picks the ID colours) and the label each shows: "tracking_id class".
class TrackNames {
 public:
  std::int64_t id(const std::string& tracking_id, const std::string& cls) {
    const auto [it, fresh] = ids_.emplace(tracking_id, static_cast<std::int64_t>(ids_.size()) + 1);
    if (fresh) (*labels_)[it->second] = tracking_id + " " + cls;
    return it->second;
  }
  std::shared_ptr<const std::map<std::int64_t, std::string>> labels() const { return labels_; }

 private:
  std::map<std::string, std::int64_t> ids_;
  std::shared_ptr<std::map<std::int64_t, std::string>> labels_ = std::make_shared<std::map<std::int64_t, std::string>>();
};

// Planar pose `p` (world <- ego) relative to `origin` (world <- scene): scene <- ego.
EgoPose relative_to(const EgoPose& origin, const EgoPose& p) {
  const double c = std::cos(origin.yaw), s = std::sin(origin.yaw);
  const double dx = p.x - origin.x, dy = p.y - origin.y;
  EgoPose r;
  r.x = c * dx + s * dy;
  r.y = -s * dx + c * dy;
  r.z = p.z - origin.z;
  r.yaw = wrap_angle(p.yaw - origin.yaw);
  return r;
}

// An exported track (global frame) in the sample's ego frame: box, predicted position
// and the 2x2 covariance of the prediction (the parts the renderer draws).
TrackReport track_to_ego(TrackReport t, const ns::LidarKeyframe& kf) {
  const Eigen::Isometry3d ego_from_global = ns::global_from_ego(kf).inverse();
  const Eigen::Vector3d pred = ego_from_global * Eigen::Vector3d(t.predicted_xy.x(), t.predicted_xy.y(), t.box.z);
  const Eigen::Matrix2d R = ego_from_global.linear().topLeftCorner<2, 2>();
  t.box = ns::to_ego(t.box, kf);
  t.predicted_xy = pred.head<2>();
  t.predicted_cov_xy = R * t.predicted_cov_xy * R.transpose();
  return t;
}

bool is_tracking_class(const std::string& c) {
  const auto& all = ns::tracking_classes();
  return std::find(all.begin(), all.end(), c) != all.end();
}

// The export's frames of this scene (sequence "<scene>/<class>") added to `frames`.
void add_states(const NuScenesSceneSources& src, const ns::Scene& scene, TrackNames& names,
                std::vector<SequenceFrame>& frames) {
  const ns::Database& db = *src.db;
  const std::string prefix = scene.name + "/";
  for (const ExportedFrame& e : *src.states) {
    if (e.sequence.compare(0, prefix.size(), prefix) != 0)
      throw std::runtime_error(src.states_path + ": sequence " + quoted_value(e.sequence) + " is not of scene " + scene.name +
                               " (expected '" + prefix + "<class>')");
    const std::string cls = e.sequence.substr(prefix.size());
    if (!is_tracking_class(cls))
      throw std::runtime_error(src.states_path + ": sequence " + quoted_value(e.sequence) + ": " + quoted_value(cls) + " is not a tracking class");
    if (e.result.frame < 0 || e.result.frame >= static_cast<std::int64_t>(frames.size()))
      throw std::runtime_error(src.states_path + ": frame " + std::to_string(e.result.frame) + " of " + e.sequence +
                               " is beyond the scene's " + std::to_string(frames.size()) + " samples");
    SequenceFrame& in = frames[static_cast<std::size_t>(e.result.frame)];
    const ns::LidarKeyframe& kf = db.lidar_of(db.samples[static_cast<std::size_t>(scene.samples[static_cast<std::size_t>(e.result.frame)])]);
    for (const TrackReport& t : e.result.tracks) {
      TrackReport r = track_to_ego(t, kf);
      r.id = names.id(scene.name + "_" + cls + "_" + std::to_string(t.id), cls);  // the submission's tracking_id
      in.tracks.push_back(r);
    }
    for (Detection d : e.detections) {
      d.box = ns::to_ego(d.box, kf);
      in.detections.push_back(d);
    }
  }
}

}  // namespace

Sequence open_nuscenes_scene(const NuScenesSceneSources& src) {
  if (!src.db || !src.results) throw std::invalid_argument("open_nuscenes_scene needs a database and a submission");
  const ns::Database& db = *src.db;
  const ns::Scene& scene = db.scenes.at(static_cast<std::size_t>(src.scene));
  const std::size_t n = scene.samples.size();
  if (n == 0) throw std::runtime_error("scene " + scene.name + " has no samples");
  Sequence out;
  out.name = scene.name;
  TrackNames names;
  std::vector<SequenceFrame> frames(n);
  const ns::Sample& first = db.samples[static_cast<std::size_t>(scene.samples.front())];
  const EgoPose origin = ns::ego_pose_of(db.lidar_of(first));
  std::map<std::int64_t, double> times;
  for (std::size_t f = 0; f < n; ++f) {
    const ns::Sample& s = db.samples[static_cast<std::size_t>(scene.samples[f])];
    const ns::LidarKeyframe& kf = db.lidar_of(s);
    SequenceFrame& in = frames[f];
    in.frame = static_cast<std::int64_t>(f);
    in.time = static_cast<double>(s.timestamp_us - first.timestamp_us) * 1e-6;  // seconds
    times[in.frame] = in.time;
    in.ego = relative_to(origin, ns::ego_pose_of(kf));
    for (int ai : s.annotations) {
      const ns::Annotation& a = db.annotations[static_cast<std::size_t>(ai)];
      const ns::Category* cat = db.category_of(a);
      const std::string cls = cat ? ns::tracking_class_of_category(cat->name) : "";
      if (cls.empty()) continue;  // ground truth: the tracking classes only
      in.ground_truth.push_back({a.instance, cls, ns::to_ego(ns::to_box3d(a.translation, a.size, a.rotation), kf)});
    }
    const auto* boxes = src.results->find(s.token);
    if (!boxes)
      throw std::runtime_error(src.results_path + ": no entry for sample " + s.token.str() + " of scene " + scene.name +
                               " (render only the scenes that were tracked, with --scenes)");
    if (!src.states)
      for (const ns::SubmissionBox& b : *boxes) {
        TrackReport t;
        t.id = names.id(b.tracking_id, b.name);
        t.box = ns::to_ego(ns::to_box3d(b.translation, b.size, b.rotation), kf);
        t.score = b.score;
        t.confidence = std::clamp(b.score, 0.0, 1.0);
        t.high_confidence = t.associated = t.reported = true;
        t.predicted_xy = {t.box.x, t.box.y};
        in.tracks.push_back(t);
      }
    // The cloud when its file is there; a database without samples/ renders boxes only.
    std::error_code ec;
    const std::string cloud = (fs::path(db.dataroot) / kf.filename).string();
    if (!kf.filename.empty() && fs::is_regular_file(cloud, ec)) {
      out.cloud_files[in.frame] = cloud;
      out.ego_from_sensor[in.frame] = ns::ego_from_sensor(kf);
    }
  }
  if (src.states) add_states(src, scene, names, frames);

  std::int64_t lo = 0, hi = static_cast<std::int64_t>(n) - 1;
  if (src.first_frame) lo = std::max(lo, *src.first_frame);
  if (src.last_frame) hi = std::min(hi, *src.last_frame);
  if (lo > hi)
    throw std::runtime_error("--frames selects no sample of scene " + scene.name + " (it has samples 0 to " +
                             std::to_string(n - 1) + ")");
  out.begin = static_cast<std::size_t>(lo);  // earlier samples only feed trails and framing
  frames.resize(static_cast<std::size_t>(hi) + 1);
  out.fps = frame_rate_of(times, out.fps);
  out.has_tracks = out.has_ground_truth = true;
  out.has_detections = src.states != nullptr;  // the tracker's input, from the export
  const auto labels = names.labels();
  for (SequenceFrame& in : frames) {
    in.tracks_have_confidence = in.tracks_have_prediction = src.states != nullptr;
    in.sequence_has_tracks = out.has_tracks;
    in.sequence_has_detections = out.has_detections;
    in.sequence_has_ground_truth = out.has_ground_truth;
    in.track_names = labels;
    move_to_scene_frame(in);
  }
  out.frames = std::move(frames);
  return out;
}

}  // namespace mot3d::io
